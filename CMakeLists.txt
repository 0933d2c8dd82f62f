# sljit: a JIT compiler for the RenderMan Shading Language (see README.md).
cmake_minimum_required(VERSION 3.25)
project(sljit VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SLJIT_WERROR "Treat compiler warnings as errors" OFF)
option(SLJIT_BUILD_TESTS "Build the unit tests and filetests" ON)
option(SLJIT_BUILD_BENCH "Build the benchmarks under bench/" ON)
option(SLJIT_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(SLJIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The core: frontend, IR, passes, interpreter, runtime, the CLI and their tests; no
# OpenImageIO, benchmarks or fuzz targets. On when cross-compiling: there is no arm64 OIIO.
if(CMAKE_CROSSCOMPILING)
    option(SLJIT_CORE_ONLY "Build only the core (what the AArch64 build has)" ON)
else()
    option(SLJIT_CORE_ONLY "Build only the core (what the AArch64 build has)" OFF)
endif()
if(SLJIT_CORE_ONLY)
    # Optional parts (ri/, texture in the CLI) look for OIIO and leave themselves out.
    set(CMAKE_DISABLE_FIND_PACKAGE_OpenImageIO ON)
    if(SLJIT_BUILD_FUZZ)
        message(FATAL_ERROR "SLJIT_BUILD_FUZZ needs the full build: set SLJIT_CORE_ONLY=OFF")
    endif()
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# One FMA policy for the whole project: the compiler never fuses on its own, so the
# interpreter and the JIT agree wherever the IR does not say otherwise.
add_compile_options(-ffp-contract=off)
add_compile_options(-Wall -Wextra)
if(SLJIT_WERROR)
    add_compile_options(-Werror)
endif()
if(SLJIT_BUILD_FUZZ)
    # Coverage instrumentation for every library, so libFuzzer sees into the compiler.
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(SLJIT_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
    add_link_options(-fsanitize=address,undefined)
endif()

include_directories(${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR})

if(SLJIT_BUILD_TESTS)
    enable_testing() # before the subdirectories: runtime/ registers tests of its own
endif()

add_subdirectory(frontend)
add_subdirectory(shadeops)
add_subdirectory(runtime)
add_subdirectory(jit)
add_subdirectory(ri) # skips itself without OpenImageIO
add_subdirectory(tools)

if(SLJIT_BUILD_TESTS)
    add_subdirectory(tests)
    include(cmake/same_as_host_tests.cmake) # a cross build's results against the host's
endif()
if(SLJIT_BUILD_BENCH AND NOT SLJIT_CORE_ONLY)
    add_subdirectory(bench)
endif()
