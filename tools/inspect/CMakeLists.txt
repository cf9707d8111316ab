add_executable(roadcast-inspect main.cc)
target_link_libraries(roadcast-inspect PRIVATE roadcast_inspect roadcast_core CLI11::CLI11 spdlog::spdlog)
