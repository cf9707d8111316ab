add_executable(roadcast-loadtest main.cc load_case_runner.cc floor_probe.cc stalled_consumer.cc)
target_link_libraries(roadcast-loadtest PRIVATE roadcast_loadtest roadcast_dds roadcast_core CLI11::CLI11 spdlog::spdlog)
target_compile_definitions(roadcast-loadtest PRIVATE
  ROADCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ROADCAST_SERVICE_DIR="$<TARGET_FILE_DIR:roadcast-graph>"
  ROADCAST_REPLAY_TOOL="$<TARGET_FILE:roadcast-replay>"
  ROADCAST_BENCH_DIR="${PROJECT_BINARY_DIR}/tests/bench")
add_dependencies(roadcast-loadtest roadcast-graph roadcast-trajectory roadcast-spectral roadcast-behavior roadcast-replay)
