# Unit tests (*_test.cpp beside the code they test) and compiler filetests.
find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE SLJIT_UNIT_TESTS CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/frontend/*_test.cpp
    ${PROJECT_SOURCE_DIR}/shadeops/*_test.cpp
    ${PROJECT_SOURCE_DIR}/tools/*_test.cpp)
add_executable(sljit_unit_tests ${SLJIT_UNIT_TESTS})
target_link_libraries(sljit_unit_tests PRIVATE sljit_cli GTest::gtest_main)
target_compile_definitions(sljit_unit_tests PRIVATE SLJIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(sljit_unit_tests DISCOVERY_TIMEOUT 60)

add_subdirectory(filetests)
add_subdirectory(randgen)
add_subdirectory(golden)
add_subdirectory(stability)
if(SLJIT_BUILD_FUZZ)
    add_subdirectory(fuzz)
endif()

# The command line as a user meets it: exit status and what is printed.
set(SHADERS ${PROJECT_SOURCE_DIR}/shadeops/shaders)
add_test(NAME cli/check_clean COMMAND sljit check ${SHADERS}/plastic.sl ${SHADERS}/spotlight.sl)
add_test(NAME cli/check_seed_warning
         COMMAND sljit check -q ${PROJECT_SOURCE_DIR}/tests/shaders/seed/foo_readonly.sl)
set_tests_properties(cli/check_seed_warning PROPERTIES PASS_REGULAR_EXPRESSION
    "line 2: shader \"foo\" - warning: \"bar\" readonly but modified")
add_test(NAME cli/check_missing_file COMMAND sljit check /nonexistent/none.sl)
set_tests_properties(cli/check_missing_file PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli/check_usage COMMAND sljit check)
set_tests_properties(cli/check_usage PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli/ir_unknown_pass COMMAND sljit ir --dump-ir=after:nopass ${SHADERS}/matte.sl)
set_tests_properties(cli/ir_unknown_pass PROPERTIES PASS_REGULAR_EXPRESSION "unknown pass 'nopass'")
add_test(NAME cli/run_constant COMMAND sljit run ${SHADERS}/constant.sl --grid 2x2 --vars Ci,Oi)
set_tests_properties(cli/run_constant PROPERTIES PASS_REGULAR_EXPRESSION
    "x,y,Ci\\[0\\],Ci\\[1\\],Ci\\[2\\],Oi\\[0\\],Oi\\[1\\],Oi\\[2\\]\n0,0,1,1,1,1,1,1\n")
# A global output whose only write the link step folds away is written as its starting value.
add_test(NAME cli/run_folded_output COMMAND sljit run ${PROJECT_SOURCE_DIR}/tests/shaders/lights/switchedlight.sl
         --grid 2x1 --target auto --vars Cl)
set_tests_properties(cli/run_folded_output PROPERTIES PASS_REGULAR_EXPRESSION "\n1,0,0,0,0\n")
add_test(NAME cli/run_folded_output_on COMMAND sljit run ${PROJECT_SOURCE_DIR}/tests/shaders/lights/switchedlight.sl
         --grid 2x1 --target auto --vars Cl --set on=1 --set intensity=0.5)
set_tests_properties(cli/run_folded_output_on PROPERTIES PASS_REGULAR_EXPRESSION "\n1,0,0.5,0.5,0.5\n")
add_test(NAME cli/run_unknown_parameter COMMAND sljit run ${SHADERS}/matte.sl --set Kx=1)
set_tests_properties(cli/run_unknown_parameter PROPERTIES PASS_REGULAR_EXPRESSION
    "shader \"matte\" has no parameter \"Kx\" \\(it has: Ka, Kd\\)")
add_test(NAME cli/run_bad_grid COMMAND sljit run ${SHADERS}/matte.sl --grid 0x4)
set_tests_properties(cli/run_bad_grid PROPERTIES WILL_FAIL TRUE)
# --target auto picks the widest JIT target the CPU runs (or the interpreter): plastic under a
# light gives the interpreter's numbers whichever it is.
add_test(NAME cli/run_target_auto COMMAND sljit run ${SHADERS}/plastic.sl --grid 3x1 --target auto
         --light ${SHADERS}/pointlight.sl:intensity=2 --vars Ci)
set_tests_properties(cli/run_target_auto PROPERTIES PASS_REGULAR_EXPRESSION "\n1,0,2,2,2\n")
add_test(NAME cli/run_target_unknown COMMAND sljit run ${SHADERS}/matte.sl --target avx3)
set_tests_properties(cli/run_target_unknown PROPERTIES PASS_REGULAR_EXPRESSION "unknown backend 'avx3'")

# Shader groups in `sljit run`: a surface with --light, --displacement, --atmosphere.
set(LIGHTS ${PROJECT_SOURCE_DIR}/tests/shaders/lights)
add_test(NAME cli/run_light_pointlight COMMAND sljit run ${SHADERS}/plastic.sl --grid 3x1
         --light ${SHADERS}/pointlight.sl:intensity=2 --vars Ci)
set_tests_properties(cli/run_light_pointlight PROPERTIES PASS_REGULAR_EXPRESSION "\n1,0,2,2,2\n")
add_test(NAME cli/run_light_settings COMMAND sljit run ${SHADERS}/matte.sl --grid 3x1
         --light ${SHADERS}/pointlight.sl:intensity=2,lightcolor=1,0.5,0
         --light ${SHADERS}/ambientlight.sl:intensity=0.25)
set_tests_properties(cli/run_light_settings PROPERTIES PASS_REGULAR_EXPRESSION "\n1,0,2.25,1.25,0.25\n")
add_test(NAME cli/run_group_messages COMMAND sljit run ${LIGHTS}/messagesurface.sl --grid 2x1
         --light ${LIGHTS}/surfacereader.sl --displacement ${PROJECT_SOURCE_DIR}/tests/shaders/seed/wavy.sl:height=0.5
         --atmosphere ${LIGHTS}/messagefog.sl --vars Ci,Oi)
set_tests_properties(cli/run_group_messages PROPERTIES PASS_REGULAR_EXPRESSION
    "\n0,0,0.850000024,1,3.70710683,1,0,0\n1,0,0.850000024,1,4.58113861,1,0,0\n")
# The same on the JIT, which answers the messages between the stages when the group compiles.
if(TARGET sljit_x86)
    foreach(target avx2 avx512)
        add_test(NAME cli/run_group_messages_${target} COMMAND sljit run ${LIGHTS}/messagesurface.sl --grid 2x1
                 --light ${LIGHTS}/surfacereader.sl --displacement ${PROJECT_SOURCE_DIR}/tests/shaders/seed/wavy.sl:height=0.5
                 --atmosphere ${LIGHTS}/messagefog.sl --vars Ci,Oi --backend ${target})
        set_tests_properties(cli/run_group_messages_${target} PROPERTIES PASS_REGULAR_EXPRESSION
            "\n0,0,0.850000024,1,3.70710683,1,0,0\n1,0,0.850000024,1,4.58113861,1,0,0\n"
            SKIP_REGULAR_EXPRESSION "this CPU has no ${target}")
    endforeach()
endif()
add_test(NAME cli/run_light_missing_file COMMAND sljit run ${SHADERS}/matte.sl --light /nonexistent/none.sl)
set_tests_properties(cli/run_light_missing_file PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli/run_light_unknown_parameter COMMAND sljit run ${SHADERS}/matte.sl
         --light ${SHADERS}/pointlight.sl:intensty=2)
set_tests_properties(cli/run_light_unknown_parameter PROPERTIES PASS_REGULAR_EXPRESSION
    "pointlight.sl: shader \"pointlight\" has no parameter \"intensty\" \\(it has: intensity, lightcolor, from\\)")
add_test(NAME cli/run_light_bad_value COMMAND sljit run ${SHADERS}/matte.sl --light ${SHADERS}/pointlight.sl:intensity=abc)
set_tests_properties(cli/run_light_bad_value PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli/run_light_not_a_light COMMAND sljit run ${SHADERS}/matte.sl --light ${SHADERS}/matte.sl)
set_tests_properties(cli/run_light_not_a_light PROPERTIES PASS_REGULAR_EXPRESSION
    "the file defines no light shader \\(it defines surface matte\\)")
add_test(NAME cli/run_light_not_a_light_status COMMAND sljit run ${SHADERS}/matte.sl --light ${SHADERS}/matte.sl)
set_tests_properties(cli/run_light_not_a_light_status PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli/run_group_needs_surface COMMAND sljit run ${SHADERS}/pointlight.sl --light ${SHADERS}/pointlight.sl)
set_tests_properties(cli/run_group_needs_surface PROPERTIES WILL_FAIL TRUE)

add_test(NAME cli/ir_after_link COMMAND sljit ir --after link --set Kd=0.25 --vars Ci ${SHADERS}/matte.sl)
set_tests_properties(cli/ir_after_link PROPERTIES PASS_REGULAR_EXPRESSION
    "# link @matte: folded Ka, Kd; dropped Oi;")
add_test(NAME cli/ir_after_link_bad_value COMMAND sljit ir --after link --set Kd=1,2 ${SHADERS}/matte.sl)
set_tests_properties(cli/ir_after_link_bad_value PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli/bench_json COMMAND sljit --bench ${SHADERS}/matte.sl --grid 9x5 --repeat 2 --runs 1
         --backend interp --json)
set_tests_properties(cli/bench_json PROPERTIES PASS_REGULAR_EXPRESSION
    "\"name\": \"interp\", \"ir_to_code_us\": .*\"points_per_s\": [0-9]")
# The calls each JIT backend hands to the interpreter's built-ins, listed by callee.
if(TARGET sljit_x86)
    add_test(NAME cli/bench_lists_fallback_calls COMMAND sljit --bench
             ${PROJECT_SOURCE_DIR}/tests/filetests/builtins/random_forms.sl --grid 9x5 --repeat 1 --runs 1 --backend avx2)
    set_tests_properties(cli/bench_lists_fallback_calls PROPERTIES PASS_REGULAR_EXPRESSION
        "\navx2 calls through the interpreter: random\\.c\\., random\\.f\\., random\\.p\\.\n"
        SKIP_REGULAR_EXPRESSION "this CPU has no avx2")
    add_test(NAME cli/bench_json_fallback_calls COMMAND sljit --bench
             ${PROJECT_SOURCE_DIR}/tests/filetests/builtins/random_forms.sl --grid 9x5 --repeat 1 --runs 1 --backend avx2 --json)
    set_tests_properties(cli/bench_json_fallback_calls PROPERTIES PASS_REGULAR_EXPRESSION
        "\"fallback_calls\": {\"random\\.c\\.\": 1, \"random\\.f\\.\": 1, \"random\\.p\\.\": 1}"
        SKIP_REGULAR_EXPRESSION "this CPU has no avx2")
endif()
add_test(NAME cli/bench_unknown_backend COMMAND sljit --bench ${SHADERS}/matte.sl --backend nosuch)
set_tests_properties(cli/bench_unknown_backend PROPERTIES WILL_FAIL TRUE)
