add_executable(roadcast-graph main.cc)
target_link_libraries(roadcast-graph PRIVATE roadcast_dds roadcast_graph roadcast_core)
