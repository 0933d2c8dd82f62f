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
    target_compile_definitions(sljit_interp_tests PRIVATE SLJIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(sljit_interp_tests DISCOVERY_TIMEOUT 60)
endif()

# The JIT backends. jit/common: IR → arch-neutral vector ops, the block driver and the C++
# helpers generated code calls (no arch code, so it builds everywhere).
file(GLOB SLJIT_JIT_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp)
list(FILTER SLJIT_JIT_COMMON_SOURCES EXCLUDE REGEX "_test\\.cpp$")
add_library(sljit_jit_common STATIC ${SLJIT_JIT_COMMON_SOURCES})
target_link_libraries(sljit_jit_common PUBLIC sljit_interp sljit_runtime_simd)

# jit/x86: AVX2 and AVX-512, recorded in asmjit's x86::Builder, our own register allocator.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    # tools/build_asmjit's optimised build of Debian's asmjit source comes first: Debian's
    # own libasmjit.a keeps asmjit's debug checks, 2.6x the time to compile a group.
    set(SLJIT_ASMJIT_PREFIX ${PROJECT_SOURCE_DIR}/build/_deps/asmjit CACHE PATH
        "Where tools/build_asmjit installs asmjit; Debian's libasmjit-dev is the fallback")
    find_package(asmjit CONFIG REQUIRED HINTS ${SLJIT_ASMJIT_PREFIX} NO_CMAKE_PACKAGE_REGISTRY)
    message(STATUS "asmjit: ${asmjit_DIR}")
    file(GLOB SLJIT_X86_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/x86/*.cpp)
    list(FILTER SLJIT_X86_SOURCES EXCLUDE REGEX "_test\\.cpp$")
    add_library(sljit_x86 STATIC ${SLJIT_X86_SOURCES})
    target_link_libraries(sljit_x86 PUBLIC sljit_jit_common asmjit::asmjit)
    if(SLJIT_BUILD_TESTS)
        file(GLOB SLJIT_X86_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/x86/*_test.cpp)
        # The standard grid without the rest of the CLI (which links this backend).
        add_executable(sljit_x86_tests ${SLJIT_X86_TESTS} ${PROJECT_SOURCE_DIR}/tools/grid.cpp)
        target_link_libraries(sljit_x86_tests PRIVATE sljit_x86 GTest::gtest_main)
        target_compile_definitions(sljit_x86_tests PRIVATE SLJIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
        gtest_discover_tests(sljit_x86_tests DISCOVERY_TIMEOUT 60)
    endif()
endif()
