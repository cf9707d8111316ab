add_executable(roadcast-loadtest main.cc load_case_runner.cc floor_probe.cc stalled_consumer.cc)
target_link_libraries(roadcast-loadtest PRIVATE roadcast_loadtest roadcast_dds roadcast_runtime CLI11::CLI11 spdlog::spdlog)
add_dependencies(roadcast-loadtest roadcast-graph roadcast-trajectory roadcast-spectral roadcast-behavior roadcast-replay)
