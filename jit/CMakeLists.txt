# jit/: the backends' common ground; for now the reference interpreter (jit/interp), which
# runs the IR in float or double and is the oracle every backend is tested against.
file(GLOB SLJIT_INTERP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/interp/*.cpp)
list(FILTER SLJIT_INTERP_SOURCES EXCLUDE REGEX "_test\\.cpp$")
add_library(sljit_interp STATIC ${SLJIT_INTERP_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/group.cpp)
target_link_libraries(sljit_interp PUBLIC sljit_frontend sljit_runtime_ref)
target_include_directories(sljit_interp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include ${CMAKE_CURRENT_SOURCE_DIR}/..)

if(SLJIT_BUILD_TESTS)
    find_package(GTest CONFIG REQUIRED)
    include(GoogleTest)
    file(GLOB SLJIT_INTERP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/interp/*_test.cpp)
    add_executable(sljit_interp_tests ${SLJIT_INTERP_TESTS})
    target_link_libraries(sljit_interp_tests PRIVATE sljit_interp GTest::gtest_main)
    gtest_discover_tests(sljit_interp_tests DISCOVERY_TIMEOUT 60)
endif()
