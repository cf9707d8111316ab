add_executable(roadcast-record main.cc)
target_link_libraries(roadcast-record PRIVATE roadcast_dds roadcast_mcap roadcast_schemas roadcast_runtime)
