find_package(nlohmann_json REQUIRED)
add_executable(roadcast-echo main.cc)
target_link_libraries(roadcast-echo PRIVATE roadcast_dds roadcast_steps_json roadcast_runtime)
