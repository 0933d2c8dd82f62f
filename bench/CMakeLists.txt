# Benchmarks (never timed tests): compile-time of the frontend for now.
find_package(benchmark CONFIG REQUIRED)
add_executable(sljit_bench_frontend frontend_bench.cpp)
target_link_libraries(sljit_bench_frontend PRIVATE sljit_frontend benchmark::benchmark)
target_compile_definitions(sljit_bench_frontend PRIVATE SLJIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The runtime report: error and time of the SIMD kernels (bench/runtime).
add_subdirectory(runtime)
