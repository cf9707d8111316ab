find_package(nlohmann_json REQUIRED)
add_executable(roadcast-echo main.cc)
target_link_libraries(roadcast-echo PRIVATE roadcast_dds roadcast_runtime nlohmann_json::nlohmann_json)
