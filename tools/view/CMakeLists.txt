set(view_files page/index.html page/view.js page/view.css schemas/scene_update.schema.json schemas/service_status.schema.json)
set(view_files_cc ${CMAKE_CURRENT_BINARY_DIR}/view_files.cc)
list(TRANSFORM view_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE view_file_paths)
string(REPLACE ";" "|" view_file_list "${view_files}")
add_custom_command(
  OUTPUT ${view_files_cc}
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR} "-DFILES=${view_file_list}" -DOUT=${view_files_cc}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_view_files.cmake
  DEPENDS ${view_file_paths} ${CMAKE_CURRENT_SOURCE_DIR}/embed_view_files.cmake
  COMMENT "roadcast-view's page and schemas"
  VERBATIM)
add_executable(roadcast-view main.cc ${view_files_cc})
target_include_directories(roadcast-view PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(roadcast-view PRIVATE roadcast_dds roadcast_steps_view roadcast_steps_json roadcast_websocket roadcast_runtime)
