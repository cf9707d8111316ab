# Protobuf schemas of the configs (text format) and reports. Generated code lives in the build tree.
add_library(roadcast_proto
  field_bounds.proto
  topic_naming.proto
  source_limits.proto
  health_config.proto
  graph_config.proto
  behavior_config.proto
  synthetic_config.proto
  inspect_config.proto
  inspect_report.proto
  validation_config.proto
  graph_service_config.proto
  forecast_service_config.proto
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

# DDS topic types: fastddsgen writes the C++ at build time, with -typeros2 so that each type is
# registered under its ROS 2 name (roadcast_msgs::msg::dds_::AgentFrame_). Without -typeobject, on
# purpose: type information breaks matching with other vendors (../shared/DDS-NOTES.md).
set(dds_out ${CMAKE_CURRENT_BINARY_DIR}/roadcast_dds)
set(dds_generated ${dds_out}/roadcast.cxx ${dds_out}/roadcast.h ${dds_out}/roadcastPubSubTypes.cxx
                  ${dds_out}/roadcastPubSubTypes.h)
add_custom_command(
  OUTPUT ${dds_generated}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${dds_out}
  COMMAND ${FASTDDSGEN} -replace -typeros2 -d ${dds_out} ${CMAKE_CURRENT_SOURCE_DIR}/roadcast.idl > ${dds_out}/fastddsgen.log
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/roadcast.idl
  COMMENT "fastddsgen roadcast.idl")
add_library(roadcast_idl STATIC ${dds_out}/roadcast.cxx ${dds_out}/roadcastPubSubTypes.cxx)
target_include_directories(roadcast_idl PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(roadcast_idl PUBLIC fastrtps fastcdr)
target_compile_options(roadcast_idl PRIVATE -w)

# The .msg files and the IDL as text in the binaries, for the schemas of MCAP recordings.
file(GLOB ros2_msgs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/ros2/roadcast_msgs/msg/*.msg)
set(schema_texts ${CMAKE_CURRENT_BINARY_DIR}/roadcast_schemas/schema_texts.cc)
add_custom_command(
  OUTPUT ${schema_texts}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/roadcast_schemas
  COMMAND ${CMAKE_COMMAND} -DMSG_DIR=${PROJECT_SOURCE_DIR}/ros2/roadcast_msgs/msg -DIDL=${CMAKE_CURRENT_SOURCE_DIR}/roadcast.idl
          -DOUT=${schema_texts} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_schemas.cmake
  DEPENDS ${ros2_msgs} ${CMAKE_CURRENT_SOURCE_DIR}/roadcast.idl ${CMAKE_CURRENT_SOURCE_DIR}/embed_schemas.cmake
  COMMENT "schema texts of the topic types")
add_library(roadcast_schemas STATIC ${schema_texts})
target_include_directories(roadcast_schemas PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
