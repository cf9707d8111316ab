add_executable(roadcast-keystore main.cc)
target_link_libraries(roadcast-keystore PRIVATE roadcast_security roadcast_runtime CLI11::CLI11 spdlog::spdlog fmt::fmt)
