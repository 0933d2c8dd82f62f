# The random SL program generator and its differential harness (interpreter float/double and
# every JIT target this build has, through tools/backends.h), as a gtest and a long-running
# executable.
add_library(sljit_randgen STATIC generator.cpp gen_expr.cpp gen_calls.cpp gen_stmt.cpp
    differential.cpp minimize.cpp)
target_link_libraries(sljit_randgen PUBLIC sljit_cli)

add_executable(sljit_randgen_main randgen_main.cpp)
set_target_properties(sljit_randgen_main PROPERTIES OUTPUT_NAME sljit_randgen)
target_link_libraries(sljit_randgen_main PRIVATE sljit_randgen)

add_executable(sljit_randgen_tests randgen_test.cpp)
target_link_libraries(sljit_randgen_tests PRIVATE sljit_randgen GTest::gtest_main)
gtest_discover_tests(sljit_randgen_tests DISCOVERY_TIMEOUT 60)
