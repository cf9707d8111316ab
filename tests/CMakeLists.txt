include(GoogleTest)

# Tests that read real recordings look for them here and skip when the folder is absent.
set(ROADCAST_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data")

function(roadcast_test name)
  add_executable(${name} unit/${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ROADCAST_SHARED_DATA="${ROADCAST_SHARED_DATA}"
                                             ROADCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

roadcast_test(core_test roadcast_core)
roadcast_test(traffic_graph_test roadcast_graph)
roadcast_test(spectrum_test roadcast_graph)
roadcast_test(accumulated_degree_test roadcast_graph)
roadcast_test(behavior_test roadcast_behavior)
roadcast_test(cluster_test roadcast_cluster)
roadcast_test(readers_test roadcast_data)
roadcast_test(synthetic_test roadcast_data)
roadcast_test(windows_test roadcast_data)
roadcast_test(inspect_test roadcast_inspect)

if(ROADCAST_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
