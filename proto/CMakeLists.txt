# Protobuf schemas of the configs (text format) and reports. Generated code lives in the build tree.
add_library(roadcast_proto
  field_bounds.proto
  topic_naming.proto
  source_limits.proto
  graph_config.proto
  behavior_config.proto
  synthetic_config.proto
  inspect_config.proto
  inspect_report.proto
  validation_config.proto
  graph_service_config.proto
  forecast_service_config.proto
  autoware_adapter_config.proto
  tracker_source.proto
  map_config.proto
  map_based_config.proto
  autoware_input_config.proto
  model.proto
  dataset_selection.proto
  train_config.proto
  eval_config.proto
  eval_report.proto
  loadtest_config.proto
  loadtest_report.proto)
protobuf_generate(TARGET roadcast_proto LANGUAGE cpp
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(roadcast_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(roadcast_proto PUBLIC protobuf::libprotobuf)
# Generated code is not ours to lint.
target_compile_options(roadcast_proto PRIVATE -w)
set_target_properties(roadcast_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)
