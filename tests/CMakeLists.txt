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
roadcast_test(source_table_test roadcast_core)
roadcast_test(config_check_test roadcast_core)
roadcast_test(traffic_graph_test roadcast_graph)
roadcast_test(spectrum_test roadcast_graph)
roadcast_test(accumulated_degree_test roadcast_graph)
roadcast_test(behavior_test roadcast_behavior)
roadcast_test(behavior_classifier_test roadcast_behavior)
roadcast_test(learned_behavior_stage_test roadcast_learned roadcast_inspect)
roadcast_test(cluster_test roadcast_cluster)
roadcast_test(security_test roadcast_security)
roadcast_test(keystore_test roadcast_security)
roadcast_test(readers_test roadcast_data)
roadcast_test(synthetic_test roadcast_data)
roadcast_test(windows_test roadcast_data)
roadcast_test(inspect_test roadcast_inspect)
roadcast_test(graph_stage_test roadcast_graph)
roadcast_test(nn_test roadcast_nn)
roadcast_test(model_file_test roadcast_nn)
roadcast_test(encoder_decoder_test roadcast_nn roadcast_forecast roadcast_data)
roadcast_test(agent_frame_test roadcast_forecast)
roadcast_test(forecast_stages_test roadcast_forecast roadcast_behavior)
roadcast_test(stream1_test roadcast_learned roadcast_eval)
roadcast_test(stream2_test roadcast_learned)
roadcast_test(eval_test roadcast_eval)
roadcast_test(train_test roadcast_train)
roadcast_test(loadtest_test roadcast_loadtest)
roadcast_test(dds_conversion_test roadcast_dds)

# Multi-process tests: the built services and tools driven over DDS on loopback.
add_executable(graph_service_test integration/graph_service_test.cc)
target_link_libraries(graph_service_test PRIVATE roadcast_dds roadcast_data GTest::gtest_main)
target_compile_definitions(graph_service_test PRIVATE
  ROADCAST_DEFAULT_DDS_PROFILE="${ROADCAST_DEFAULT_DDS_PROFILE}"
  ROADCAST_GRAPH_SERVICE="$<TARGET_FILE:roadcast-graph>"
  ROADCAST_REPLAY_TOOL="$<TARGET_FILE:roadcast-replay>"
  ROADCAST_ECHO_TOOL="$<TARGET_FILE:roadcast-echo>")
add_dependencies(graph_service_test roadcast-graph roadcast-replay roadcast-echo)
gtest_discover_tests(graph_service_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

add_executable(pipeline_test integration/pipeline_test.cc)
target_link_libraries(pipeline_test PRIVATE roadcast_dds roadcast_learned roadcast_data GTest::gtest_main)
target_compile_definitions(pipeline_test PRIVATE
  ROADCAST_DEFAULT_DDS_PROFILE="${ROADCAST_DEFAULT_DDS_PROFILE}"
  ROADCAST_SERVICE_DIR="$<TARGET_FILE_DIR:roadcast-graph>")
add_dependencies(pipeline_test roadcast-graph roadcast-trajectory roadcast-spectral roadcast-behavior)
gtest_discover_tests(pipeline_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

add_executable(health_test integration/health_test.cc)
target_link_libraries(health_test PRIVATE roadcast_dds roadcast_data GTest::gtest_main)
target_compile_definitions(health_test PRIVATE
  ROADCAST_DEFAULT_DDS_PROFILE="${ROADCAST_DEFAULT_DDS_PROFILE}"
  ROADCAST_SERVICE_DIR="$<TARGET_FILE_DIR:roadcast-graph>"
  ROADCAST_REPLAY_TOOL="$<TARGET_FILE:roadcast-replay>")
add_dependencies(health_test roadcast-graph roadcast-trajectory roadcast-spectral roadcast-behavior roadcast-replay)
gtest_discover_tests(health_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

add_executable(faults_test integration/faults_test.cc)
target_link_libraries(faults_test PRIVATE roadcast_dds roadcast_data roadcast_loadtest GTest::gtest_main)
target_compile_definitions(faults_test PRIVATE
  ROADCAST_DEFAULT_DDS_PROFILE="${ROADCAST_DEFAULT_DDS_PROFILE}"
  ROADCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ROADCAST_SERVICE_DIR="$<TARGET_FILE_DIR:roadcast-graph>"
  ROADCAST_REPLAY_TOOL="$<TARGET_FILE:roadcast-replay>"
  ROADCAST_LOADTEST_TOOL="$<TARGET_FILE:roadcast-loadtest>")
add_dependencies(faults_test roadcast-graph roadcast-trajectory roadcast-spectral roadcast-behavior roadcast-replay roadcast-loadtest)
# Alone: they compare latencies and gaps, which the other tests beside them on 2 cores would decide.
gtest_discover_tests(faults_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)

set(guard ${CMAKE_CURRENT_SOURCE_DIR}/integration/outside_loopback_guard.sh)
add_test(NAME LoopbackOnly.NoPacketLeavesLoopback
         COMMAND ${guard} 66 ${CMAKE_CURRENT_SOURCE_DIR}/integration/loopback_only.sh $<TARGET_FILE:roadcast-graph>
                 $<TARGET_FILE:roadcast-replay> $<TARGET_FILE:roadcast-echo> 66)
set_tests_properties(LoopbackOnly.NoPacketLeavesLoopback PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

if(ROADCAST_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

add_test(NAME Demo.LivePipelineAndCleanStop
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/demo_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(Demo.LivePipelineAndCleanStop PROPERTIES TIMEOUT 120)

add_test(NAME Tools.TrainResumeEvaluate
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/train_eval_test.sh $<TARGET_FILE:roadcast-train> $<TARGET_FILE:roadcast-eval>)
set_tests_properties(Tools.TrainResumeEvaluate PROPERTIES TIMEOUT 120)
add_test(NAME Tools.LoadTestRunsOneCaseAndStopsEverything
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/loadtest_run_test.sh $<TARGET_FILE:roadcast-loadtest> 79)
set_tests_properties(Tools.LoadTestRunsOneCaseAndStopsEverything PROPERTIES TIMEOUT 180)

# Interop with another vendor: a Cyclone DDS consumer built from the same IDL.
find_package(CycloneDDS QUIET)
if(CycloneDDS_FOUND)
  idlc_generate(TARGET roadcast_cyclone_types FILES ${PROJECT_SOURCE_DIR}/idl/roadcast.idl WARNINGS no-implicit-extensibility)
  add_executable(cyclone_subscriber interop/cyclone_subscriber.c)
  target_link_libraries(cyclone_subscriber PRIVATE roadcast_cyclone_types CycloneDDS::ddsc)
  # Under the packet guard: Cyclone's loopback config must keep it on loopback too.
  add_test(NAME Interop.CycloneConsumerReadsRoadCastTopics
           COMMAND ${guard} 72 ${CMAKE_CURRENT_SOURCE_DIR}/interop/cyclone_interop.sh ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE_DIR:roadcast-graph> $<TARGET_FILE:roadcast-replay> $<TARGET_FILE:cyclone_subscriber>)
  set_tests_properties(Interop.CycloneConsumerReadsRoadCastTopics PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)
else()
  message(WARNING "Cyclone DDS not found: the interop test is not built (tools/setup-deps.sh installs it)")
endif()
