# The runtime: for now the scalar reference built-ins (runtime/ref), which define the results
# the interpreter and every backend must reproduce.
file(GLOB SLJIT_RUNTIME_REF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ref/*.cpp)
list(FILTER SLJIT_RUNTIME_REF_SOURCES EXCLUDE REGEX "_test\\.cpp$")
add_library(sljit_runtime_ref STATIC ${SLJIT_RUNTIME_REF_SOURCES})
# Headers are included as "runtime/ref/…", from the repository root.
target_include_directories(sljit_runtime_ref PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_features(sljit_runtime_ref PUBLIC cxx_std_20)

if(SLJIT_BUILD_TESTS)
    find_package(GTest CONFIG REQUIRED)
    include(GoogleTest)
    file(GLOB SLJIT_RUNTIME_REF_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ref/*_test.cpp)
    add_executable(sljit_runtime_ref_tests ${SLJIT_RUNTIME_REF_TESTS})
    target_link_libraries(sljit_runtime_ref_tests PRIVATE sljit_runtime_ref GTest::gtest_main)
    gtest_discover_tests(sljit_runtime_ref_tests DISCOVERY_TIMEOUT 60)
endif()

# The vectorised kernels the JIT calls (runtime/simd, runtime/ABI.md).
add_subdirectory(simd)
