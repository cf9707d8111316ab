# The DDS services: each a thin shell (flags, config, endpoints) around a processor from lib/.
foreach(service graph trajectory spectral behavior autoware)
  add_executable(roadcast-${service} ${service}/main.cc)
  target_link_libraries(roadcast-${service} PRIVATE roadcast_dds roadcast_learned)
endforeach()
