
include(${CMAKE_CURRENT_SOURCE_DIR}/bench_gpu.cmake)
