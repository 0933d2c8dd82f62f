# The runtime report: error and time of every runtime/simd kernel beside runtime/ref. A
# library (for `sljit --bench --runtime`) and the standalone sljit_runtime_report; no image
# library needed (the PNG writer is our own), so it builds on AArch64 too.
file(GLOB SLJIT_RUNTIME_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER SLJIT_RUNTIME_REPORT_SOURCES EXCLUDE REGEX "(_test|main)\\.cpp$")
add_library(sljit_runtime_report_lib STATIC ${SLJIT_RUNTIME_REPORT_SOURCES})
target_link_libraries(sljit_runtime_report_lib PUBLIC sljit_runtime_simd sljit_runtime_ref)
target_include_directories(sljit_runtime_report_lib PUBLIC ${PROJECT_SOURCE_DIR})

add_executable(sljit_runtime_report ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(sljit_runtime_report PRIVATE sljit_runtime_report_lib)

if(SLJIT_BUILD_TESTS)
    find_package(GTest CONFIG REQUIRED)
    include(GoogleTest)
    file(GLOB SLJIT_RUNTIME_REPORT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
    add_executable(sljit_runtime_report_tests ${SLJIT_RUNTIME_REPORT_TESTS})
    target_link_libraries(sljit_runtime_report_tests PRIVATE sljit_runtime_report_lib GTest::gtest_main)
    gtest_discover_tests(sljit_runtime_report_tests DISCOVERY_TIMEOUT 60)
endif()
