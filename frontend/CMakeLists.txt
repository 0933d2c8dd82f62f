# The frontend: preprocessor, lexer, parser, checker, IR and its passes.
# One folder per stage: syntax/ (lexer, parser, AST), check/ (types, symbols, checker),
# lower/ (AST to IR), ir/, passes/, preprocess/, link/ (specialization for an instance);
# sources, diagnostics and the pipeline at the top.
file(GLOB_RECURSE SLJIT_FRONTEND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER SLJIT_FRONTEND_SOURCES EXCLUDE REGEX "_test\\.cpp$")
add_library(sljit_frontend STATIC ${SLJIT_FRONTEND_SOURCES})
target_link_libraries(sljit_frontend PUBLIC sljit_shadeops)
