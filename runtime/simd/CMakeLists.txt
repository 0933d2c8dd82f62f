# runtime/simd: the vectorised kernels the JIT calls (runtime/ABI.md). Each kernel family is
# one source compiled once per SIMD target with that target's flags (Highway picks its static
# target from them); the lookup in kernels.cpp is compiled for the baseline only.
find_path(SLEEF_INCLUDE_DIR sleef.h REQUIRED)
find_library(SLEEF_LIB sleef REQUIRED)
find_path(HWY_INCLUDE_DIR hwy/highway.h REQUIRED)
find_library(HWY_LIB hwy REQUIRED)

set(SLJIT_SIMD_FAMILY_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/noise.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/cellnoise.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/math.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/spline.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/filterstep.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/transform.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/color.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/target_table.cpp)

# One object library per target; SLJIT_SIMD_TARGET_<NAME> tells kernels.cpp it is compiled in.
# AVX2 also needs what Highway's AVX2 target assumes (BMI2, F16C, PCLMUL/AES); every x86-64
# CPU with AVX2 has them.
set(SLJIT_SIMD_TARGETS)
function(sljit_simd_target name)
    add_library(sljit_runtime_simd_${name} OBJECT ${SLJIT_SIMD_FAMILY_SOURCES})
    # Kernels are optimised even in Debug builds: Highway's ops are inline functions that are
    # tens of times slower unoptimised, and the JIT calls the kernels in its lane loop.
    target_compile_options(sljit_runtime_simd_${name} PRIVATE $<$<CONFIG:Debug>:-O2> ${ARGN})
    target_compile_definitions(sljit_runtime_simd_${name} PRIVATE HWY_COMPILE_ONLY_STATIC=1)
    target_include_directories(sljit_runtime_simd_${name} PRIVATE
        ${PROJECT_SOURCE_DIR} ${SLEEF_INCLUDE_DIR} ${HWY_INCLUDE_DIR})
    set_target_properties(sljit_runtime_simd_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    list(APPEND SLJIT_SIMD_TARGETS ${name})
    set(SLJIT_SIMD_TARGETS ${SLJIT_SIMD_TARGETS} PARENT_SCOPE)
endfunction()

if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
    set(SLJIT_AVX2_FLAGS -mavx2 -mfma -mbmi -mbmi2 -mlzcnt -mf16c -mpclmul -maes)
    sljit_simd_target(avx2 ${SLJIT_AVX2_FLAGS})
    sljit_simd_target(avx512 ${SLJIT_AVX2_FLAGS} -mavx512f -mavx512vl -mavx512dq -mavx512bw)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
    # Advanced SIMD is baseline on AArch64; Highway's NEON target also assumes the crypto
    # extension (its ops are declared with target "+crypto"), which the kernels never use.
    sljit_simd_target(neon -march=armv8-a+crypto)
endif()

add_library(sljit_runtime_simd STATIC
    ${CMAKE_CURRENT_SOURCE_DIR}/kernels.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/periodic_lattice.cpp)
foreach(name IN LISTS SLJIT_SIMD_TARGETS)
    target_sources(sljit_runtime_simd PRIVATE $<TARGET_OBJECTS:sljit_runtime_simd_${name}>)
    string(TOUPPER ${name} upper)
    target_compile_definitions(sljit_runtime_simd PRIVATE SLJIT_SIMD_TARGET_${upper}=1)
endforeach()
target_include_directories(sljit_runtime_simd PUBLIC ${PROJECT_SOURCE_DIR}
    PRIVATE ${HWY_INCLUDE_DIR})
target_link_libraries(sljit_runtime_simd PUBLIC sljit_runtime_ref PRIVATE ${SLEEF_LIB} ${HWY_LIB})
target_compile_features(sljit_runtime_simd PUBLIC cxx_std_20)

if(SLJIT_BUILD_TESTS)
    find_package(GTest CONFIG REQUIRED)
    include(GoogleTest)
    file(GLOB SLJIT_RUNTIME_SIMD_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
    add_executable(sljit_runtime_simd_tests ${SLJIT_RUNTIME_SIMD_TESTS})
    target_link_libraries(sljit_runtime_simd_tests PRIVATE sljit_runtime_simd GTest::gtest_main)
    gtest_discover_tests(sljit_runtime_simd_tests DISCOVERY_TIMEOUT 60)
endif()
