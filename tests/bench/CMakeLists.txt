# Google Benchmark programs: built with the project, run by hand (not part of ctest).
find_package(benchmark REQUIRED)
add_executable(bench_graph bench_graph.cc)
target_link_libraries(bench_graph PRIVATE roadcast_graph roadcast_data benchmark::benchmark)
target_compile_definitions(bench_graph PRIVATE ROADCAST_SHARED_DATA="${ROADCAST_SHARED_DATA}")
add_executable(bench_forecast bench_forecast.cc)
target_link_libraries(bench_forecast PRIVATE roadcast_learned benchmark::benchmark)
add_executable(bench_training bench_training.cc)
target_link_libraries(bench_training PRIVATE roadcast_nn benchmark::benchmark)
