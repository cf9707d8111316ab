# DDS topic types: fastddsgen writes the C++ at build time, with -typeros2 so that each type is
# registered under its ROS 2 name (roadcast_msgs::msg::dds_::AgentFrame_). Without -typeobject, on
# purpose: type information breaks matching with other vendors (docs/topics.md).
# roadcast.idl: RoadCast's topics; autoware_perception.idl: the ROS 2 and Autoware types
# roadcast-autoware publishes.
set(dds_out ${CMAKE_CURRENT_BINARY_DIR}/roadcast_dds)
set(dds_sources)
foreach(idl roadcast autoware_perception)
  set(generated ${dds_out}/${idl}.cxx ${dds_out}/${idl}.h ${dds_out}/${idl}PubSubTypes.cxx ${dds_out}/${idl}PubSubTypes.h)
  add_custom_command(
    OUTPUT ${generated}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${dds_out}
    COMMAND ${FASTDDSGEN} -replace -typeros2 -d ${dds_out} ${CMAKE_CURRENT_SOURCE_DIR}/${idl}.idl > ${dds_out}/fastddsgen-${idl}.log
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${idl}.idl
    COMMENT "fastddsgen ${idl}.idl")
  list(APPEND dds_sources ${dds_out}/${idl}.cxx ${dds_out}/${idl}PubSubTypes.cxx)
endforeach()
add_library(roadcast_idl STATIC ${dds_sources})
target_include_directories(roadcast_idl PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(roadcast_idl PUBLIC fastrtps fastcdr)
target_compile_options(roadcast_idl PRIVATE -w)

# roadcast.idl in ROS 2's DDS layout for other vendors' IDL compilers (vendor_idl.cmake), staged
# where the build tree keeps the installed data (share/roadcast/idl/) and installed from there.
set(ROADCAST_VENDOR_IDL ${ROADCAST_BUILD_DATADIR}/idl/roadcast.idl PARENT_SCOPE)
add_custom_command(
  OUTPUT ${ROADCAST_BUILD_DATADIR}/idl/roadcast.idl
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/roadcast.idl -DOUT=${ROADCAST_BUILD_DATADIR}/idl/roadcast.idl
          -P ${CMAKE_CURRENT_SOURCE_DIR}/vendor_idl.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/roadcast.idl ${CMAKE_CURRENT_SOURCE_DIR}/vendor_idl.cmake
  COMMENT "roadcast.idl in ROS 2's DDS layout"
  VERBATIM)
add_custom_target(roadcast_vendor_idl ALL DEPENDS ${ROADCAST_BUILD_DATADIR}/idl/roadcast.idl)

# The .msg files (ros2/roadcast_msgs and the packages of ros2/interfaces) and the IDL files as
# text in the binaries, for the schemas of MCAP recordings.
file(GLOB msg_dirs LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/ros2/roadcast_msgs/msg ${PROJECT_SOURCE_DIR}/ros2/interfaces/*/msg)
set(msgs)
foreach(dir ${msg_dirs})
  file(GLOB dir_msgs CONFIGURE_DEPENDS ${dir}/*.msg)
  list(APPEND msgs ${dir_msgs})
endforeach()
string(REPLACE ";" "|" msg_dir_list "${msg_dirs}")
set(schema_texts ${CMAKE_CURRENT_BINARY_DIR}/roadcast_schemas/schema_texts.cc)
add_custom_command(
  OUTPUT ${schema_texts}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/roadcast_schemas
  COMMAND ${CMAKE_COMMAND} "-DMSG_DIRS=${msg_dir_list}" -DIDL_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -DOUT=${schema_texts} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_schemas.cmake
  DEPENDS ${msgs} ${CMAKE_CURRENT_SOURCE_DIR}/roadcast.idl ${CMAKE_CURRENT_SOURCE_DIR}/autoware_perception.idl
          ${CMAKE_CURRENT_SOURCE_DIR}/embed_schemas.cmake
  COMMENT "schema texts of the topic types"
  VERBATIM)
add_library(roadcast_schemas STATIC ${schema_texts})
target_include_directories(roadcast_schemas PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
