# The gpu-vs-cpu frame-time benchmark (bench_gpu.cpp), included from the top-level CMakeLists.txt
# (so bench/CMakeLists.txt stays the CPU benchmark's); the binary goes to the build's bench/.
find_package(benchmark REQUIRED)
add_executable(raster_bench_gpu ${CMAKE_CURRENT_LIST_DIR}/bench_gpu.cpp)
target_link_libraries(raster_bench_gpu PRIVATE raster_gpu benchmark::benchmark)
target_compile_definitions(raster_bench_gpu PRIVATE RASTER_SHARED_ASSET_DIR="${RASTER_SHARED_ASSET_DIR}")
set_target_properties(raster_bench_gpu PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
