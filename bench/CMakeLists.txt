find_package(benchmark REQUIRED)
add_executable(bench_cpu bench_cpu.cpp)
target_link_libraries(bench_cpu PRIVATE raster_cpu benchmark::benchmark)

# GPU backend on the device (lavapipe in CI) beside the CPU backend, in the same run.
add_executable(bench_gpu bench_gpu.cpp)
target_link_libraries(bench_gpu PRIVATE raster_gpu raster_vk_raster raster_cpu benchmark::benchmark)

# Each mode with the whole pipeline and with the frame plan (docs/benchmarks.md, "Leaving out").
add_executable(bench_leave_out bench_leave_out.cpp)
target_link_libraries(bench_leave_out PRIVATE raster_gpu raster_cpu benchmark::benchmark)

# The study's fixed-point variants on the cpu, one renderer (docs/study.md, "What the times compare").
add_executable(bench_numeric bench_numeric.cpp)
target_link_libraries(bench_numeric PRIVATE raster_cpu benchmark::benchmark)
