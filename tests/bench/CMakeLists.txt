# Google Benchmark programs: built with the project, run by hand (not part of ctest). Each runs
# with the services' heap (bench_main.cc). In build/bin beside the programs, where roadcast-loadtest
# looks for them; not installed.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${ROADCAST_BUILD_BINDIR})
find_package(benchmark REQUIRED)
add_library(roadcast_bench_main STATIC bench_main.cc)
target_link_libraries(roadcast_bench_main PUBLIC roadcast_runtime benchmark::benchmark)
add_executable(bench_graph bench_graph.cc)
target_link_libraries(bench_graph PRIVATE roadcast_graph roadcast_data roadcast_loadtest roadcast_bench_main)
target_compile_definitions(bench_graph PRIVATE ROADCAST_SHARED_DATA="${ROADCAST_SHARED_DATA}")
add_executable(bench_forecast bench_forecast.cc)
target_link_libraries(bench_forecast PRIVATE roadcast_inference roadcast_data roadcast_bench_main)
target_compile_definitions(bench_forecast PRIVATE ROADCAST_SHARED_DATA="${ROADCAST_SHARED_DATA}")
add_executable(bench_training bench_training.cc)
target_link_libraries(bench_training PRIVATE roadcast_nn roadcast_bench_main)
add_executable(bench_messages bench_messages.cc)
target_link_libraries(bench_messages PRIVATE roadcast_dds roadcast_steps_trajectory roadcast_steps_autoware roadcast_view roadcast_bench_main)
