# The DDS services: each a thin shell (flags, config, endpoints) around a processor from lib/.
# Every RoadCast library a target links, directly or through another: what a service's link line
# holds (static libraries pass theirs on).
function(roadcast_link_closure target out)
  set(closure "")
  set(todo ${target})
  while(todo)
    list(POP_FRONT todo t)
    get_target_property(libraries ${t} LINK_LIBRARIES)
    foreach(library IN LISTS libraries)
      if(library MATCHES "^roadcast_" AND NOT library IN_LIST closure)
        list(APPEND closure ${library})
        list(APPEND todo ${library})
      endif()
    endforeach()
  endwhile()
  list(SORT closure)
  set(${out} ${closure} PARENT_SCOPE)
endfunction()

# Each service links the transport, its own step and, where it runs a learned model, inference:
# no stage of another service, nothing of the tools (Build.TheServicesLinkOnlyWhatTheyRun).
set(graph_links roadcast_steps_graph)
set(trajectory_links roadcast_steps_trajectory roadcast_inference)
set(spectral_links roadcast_steps_spectral roadcast_inference)
set(behavior_links roadcast_steps_behavior roadcast_inference)
set(autoware_links roadcast_steps_autoware)
set(autoware-input_links roadcast_steps_autoware_input)
set(closures "")
foreach(service graph trajectory spectral behavior autoware autoware-input)
  add_executable(roadcast-${service} ${service}/main.cc)
  target_link_libraries(roadcast-${service} PRIVATE roadcast_dds ${${service}_links})
  roadcast_link_closure(roadcast-${service} closure)
  list(JOIN closure " " closure)
  string(APPEND closures "roadcast-${service}: ${closure}\n")
endforeach()
# Build.TheServicesLinkOnlyWhatTheyRun reads it.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/link_closure.txt "${closures}")
