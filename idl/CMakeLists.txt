# Protobuf schemas of the configs (text format) and reports. Generated code lives in the build tree.
add_library(roadcast_proto
  graph_config.proto
  behavior_config.proto
  synthetic_config.proto
  inspect_config.proto
  inspect_report.proto)
protobuf_generate(TARGET roadcast_proto LANGUAGE cpp
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(roadcast_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(roadcast_proto PUBLIC protobuf::libprotobuf)
# Generated code is not ours to lint.
target_compile_options(roadcast_proto PRIVATE -w)
set_target_properties(roadcast_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)
