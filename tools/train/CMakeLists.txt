add_executable(roadcast-train main.cc)
target_link_libraries(roadcast-train PRIVATE roadcast_train roadcast_eval roadcast_inference roadcast_runtime CLI11::CLI11 spdlog::spdlog)
target_include_directories(roadcast-train PRIVATE ${PROJECT_SOURCE_DIR}/tools)
