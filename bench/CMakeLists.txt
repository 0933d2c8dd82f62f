# Benchmarks (never timed tests): compile-time of the frontend for now.
find_package(benchmark CONFIG REQUIRED)
add_executable(sljit_bench_frontend frontend_bench.cpp)
target_link_libraries(sljit_bench_frontend PRIVATE sljit_frontend benchmark::benchmark)
target_compile_definitions(sljit_bench_frontend PRIVATE SLJIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The x86 JIT: compile time and points/s against the interpreter.
if(TARGET sljit_x86)
    add_executable(sljit_bench_jit jit_bench.cpp ${PROJECT_SOURCE_DIR}/tools/grid.cpp)
    target_link_libraries(sljit_bench_jit PRIVATE sljit_x86 benchmark::benchmark_main)
    target_compile_definitions(sljit_bench_jit PRIVATE SLJIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The runtime report: error and time of the SIMD kernels (bench/runtime).
add_subdirectory(runtime)
