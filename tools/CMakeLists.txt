# The sljit command-line tool.
find_package(Threads REQUIRED)
add_library(sljit_cli STATIC cli_options.cpp cmd_check.cpp cmd_ir.cpp cmd_run.cpp cmd_bench.cpp
    backends.cpp grid.cpp group_options.cpp link_options.cpp run_output.cpp)
target_link_libraries(sljit_cli PUBLIC sljit_frontend sljit_interp Threads::Threads)
# The x86 JIT backends, when this build has them (jit/ is configured before tools/).
if(TARGET sljit_x86)
    target_link_libraries(sljit_cli PUBLIC sljit_x86)
    target_compile_definitions(sljit_cli PRIVATE SLJIT_HAVE_X86_JIT=1)
endif()
# Texture lookups and -o images through OpenImageIO, when ri/ could build sljit_texture: in
# a module the tool loads only when a shader or -o needs it (oiio_plugin.h says why).
if(TARGET sljit_texture)
    add_library(sljit_oiio MODULE oiio_plugin.cpp image_output.cpp)
    target_link_libraries(sljit_oiio PRIVATE sljit_texture)
    set_target_properties(sljit_oiio PROPERTIES PREFIX "" POSITION_INDEPENDENT_CODE ON)
    target_sources(sljit_cli PRIVATE oiio_loader.cpp)
    target_compile_definitions(sljit_cli PRIVATE SLJIT_OIIO_MODULE="$<TARGET_FILE:sljit_oiio>")
    target_link_libraries(sljit_cli PUBLIC ${CMAKE_DL_LIBS})
else()
    target_sources(sljit_cli PRIVATE oiio_absent.cpp)
endif()
# `sljit --bench --runtime`: the runtime report of bench/runtime (configured after tools/).
if(SLJIT_BUILD_BENCH AND NOT SLJIT_CORE_ONLY)
    target_link_libraries(sljit_cli PUBLIC sljit_runtime_report_lib)
    target_compile_definitions(sljit_cli PRIVATE SLJIT_HAVE_RUNTIME_REPORT=1)
endif()
add_executable(sljit sljit_main.cpp)
target_link_libraries(sljit PRIVATE sljit_cli)
if(TARGET sljit_oiio)
    add_dependencies(sljit sljit_oiio)
endif()
