# Compiler filetests: every .sl under tests/filetests/, the standard shaders and the test
# shaders, one ctest each, run by sljit_filetest (see README.md in this folder).
add_executable(sljit_filetest runner.cpp filetest.cpp filetest_run.cpp)
target_link_libraries(sljit_filetest PRIVATE sljit_cli)

file(GLOB_RECURSE SLJIT_FILETESTS CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/tests/filetests/*.sl
    ${PROJECT_SOURCE_DIR}/tests/shaders/*.sl
    ${PROJECT_SOURCE_DIR}/shadeops/shaders/*.sl)
# Headers included by test shaders are not tests of their own.
list(FILTER SLJIT_FILETESTS EXCLUDE REGEX "/include/")
foreach(test ${SLJIT_FILETESTS})
    file(RELATIVE_PATH name ${PROJECT_SOURCE_DIR} ${test})
    add_test(NAME ${name} COMMAND sljit_filetest ${test})
endforeach()
