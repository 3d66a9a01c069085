find_package(benchmark REQUIRED)
add_executable(bench_sdr sdr_bench.cpp)
target_link_libraries(bench_sdr PRIVATE modjscc::modjscc benchmark::benchmark OpenMP::OpenMP_CXX)
