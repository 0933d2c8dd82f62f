# The numerical-stability table (cases.h) and its runs through runtime/ref and the
# interpreter. The table is a library so the JIT and SIMD-kernel tests can link the same cases.
add_library(sljit_stability_cases STATIC cases.cpp case_shader.cpp check.cpp ref_eval.cpp)
target_link_libraries(sljit_stability_cases PUBLIC sljit_runtime_ref)

add_executable(sljit_stability_tests stability_test.cpp)
target_link_libraries(sljit_stability_tests PRIVATE sljit_stability_cases sljit_interp GTest::gtest_main)
gtest_discover_tests(sljit_stability_tests DISCOVERY_TIMEOUT 60)

# The same cases through the SIMD kernels, on every target the CPU runs (runtime/simd).
if(TARGET sljit_runtime_simd)
    add_executable(sljit_kernel_stability_tests kernel_stability_test.cpp)
    target_link_libraries(sljit_kernel_stability_tests PRIVATE sljit_stability_cases sljit_runtime_simd
                          GTest::gtest_main)
    gtest_discover_tests(sljit_kernel_stability_tests DISCOVERY_TIMEOUT 60)
endif()

# The same cases through every x86 JIT target the CPU runs, against the float interpreter's
# bits (through tools/backends.h, as sljit run picks a backend).
if(TARGET sljit_x86 AND TARGET sljit_cli)
    add_executable(sljit_jit_stability_tests jit_stability_test.cpp)
    target_link_libraries(sljit_jit_stability_tests PRIVATE sljit_stability_cases sljit_cli GTest::gtest_main)
    gtest_discover_tests(sljit_jit_stability_tests DISCOVERY_TIMEOUT 60)
endif()
