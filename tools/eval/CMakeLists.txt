add_executable(roadcast-eval main.cc)
target_link_libraries(roadcast-eval PRIVATE roadcast_eval roadcast_inference roadcast_runtime CLI11::CLI11 spdlog::spdlog)
target_include_directories(roadcast-eval PRIVATE ${PROJECT_SOURCE_DIR}/tools)
