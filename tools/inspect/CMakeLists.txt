add_executable(roadcast-inspect main.cc)
target_link_libraries(roadcast-inspect PRIVATE roadcast_inspect roadcast_runtime CLI11::CLI11 spdlog::spdlog)
