find_package(benchmark REQUIRED)
add_executable(bench_cpu bench_cpu.cpp)
target_link_libraries(bench_cpu PRIVATE raster_cpu benchmark::benchmark)

# GPU backend on the device (lavapipe in CI) beside the CPU backend, in the same run.
add_executable(bench_gpu bench_gpu.cpp)
target_link_libraries(bench_gpu PRIVATE raster_gpu raster_cpu benchmark::benchmark)
