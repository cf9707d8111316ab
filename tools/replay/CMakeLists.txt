add_executable(roadcast-replay main.cc)
target_link_libraries(roadcast-replay PRIVATE roadcast_dds roadcast_data roadcast_runtime)
