include(GoogleTest)

# Tests that read real recordings look for them here and skip when the folder is absent.
set(ROADCAST_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data")

function(roadcast_test name)
  add_executable(${name} unit/${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ROADCAST_SHARED_DATA="${ROADCAST_SHARED_DATA}"
                                             ROADCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

roadcast_test(core_test roadcast_core)
roadcast_test(source_table_test roadcast_core)
roadcast_test(stage_result_test roadcast_core)
roadcast_test(frame_join_test roadcast_forecast)
roadcast_test(runtime_test roadcast_runtime)
roadcast_test(resident_heap_test roadcast_runtime)
roadcast_test(config_check_test roadcast_runtime)
roadcast_test(util_test roadcast_util)
roadcast_test(traffic_graph_test roadcast_graph)
roadcast_test(spectrum_test roadcast_graph)
roadcast_test(accumulated_degree_test roadcast_graph)
roadcast_test(behavior_test roadcast_behavior)
roadcast_test(behavior_classifier_test roadcast_inference)
roadcast_test(learned_behavior_stage_test roadcast_inference roadcast_offline)
roadcast_test(cluster_test roadcast_cluster)
roadcast_test(security_test roadcast_security)
roadcast_test(mcap_test roadcast_mcap roadcast_schemas)
roadcast_test(autoware_adapter_test roadcast_autoware)
roadcast_test(tracked_frame_test roadcast_autoware)
roadcast_test(lanelet_map_test roadcast_map roadcast_data)
roadcast_test(map_based_test roadcast_lanes roadcast_inference roadcast_train)
roadcast_test(view_scene_test roadcast_view)
roadcast_test(view_map_scene_test roadcast_view)
roadcast_test(view_assembly_test roadcast_view)
roadcast_test(json_writer_test roadcast_view)
roadcast_test(foxglove_protocol_test roadcast_websocket)
roadcast_test(keystore_test roadcast_security)
roadcast_test(readers_test roadcast_data)
roadcast_test(synthetic_test roadcast_data)
roadcast_test(synthetic_road_map_test roadcast_data roadcast_map)
roadcast_test(windows_test roadcast_data)
roadcast_test(replay_schedule_test roadcast_data)
roadcast_test(inspect_test roadcast_inspect roadcast_runtime)
roadcast_test(graph_stage_test roadcast_graph)
roadcast_test(nn_test roadcast_nn)
roadcast_test(model_file_test roadcast_nn)
roadcast_test(encoder_decoder_test roadcast_nn roadcast_forecast roadcast_data)
roadcast_test(agent_frame_test roadcast_forecast)
roadcast_test(forecast_stages_test roadcast_forecast roadcast_behavior)
roadcast_test(stream1_test roadcast_train)
roadcast_test(stream2_test roadcast_train)
roadcast_test(eval_test roadcast_eval)
roadcast_test(train_test roadcast_train)
roadcast_test(loadtest_test roadcast_loadtest)
roadcast_test(dds_transport_test roadcast_dds)
roadcast_test(dds_conversion_test roadcast_steps_spectral roadcast_steps_trajectory roadcast_steps_autoware roadcast_steps_autoware_input)
roadcast_test(view_step_test roadcast_steps_view)
roadcast_test(ros2_messages_test)

# PyTorch's stream 1 (tools/train/stream1_yardstick.py) against RoadCast's: no DDS, one Python child.
add_executable(yardstick_test integration/yardstick_test.cc)
target_link_libraries(yardstick_test PRIVATE roadcast_train roadcast_util GTest::gtest_main)
target_compile_definitions(yardstick_test PRIVATE ROADCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(yardstick_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration TIMEOUT 180)

# Multi-process tests: the built services and tools driven over DDS on loopback. Each gets the
# profiles' paths and every program's (ROADCAST_SERVICE_DIR for the four services), links the
# transport, the agent frames' conversion, the data module and ARGN, and is discovered with the test properties given after it.
set(roadcast_programs roadcast-graph roadcast-trajectory roadcast-spectral roadcast-behavior roadcast-replay roadcast-echo roadcast-loadtest roadcast-record roadcast-view)
function(roadcast_process_test name libraries)
  add_executable(${name} integration/${name}.cc)
  target_link_libraries(${name} PRIVATE roadcast_dds roadcast_steps_frames roadcast_data ${libraries} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    ROADCAST_DEFAULT_DDS_PROFILE="${ROADCAST_DEFAULT_DDS_PROFILE}"
    ROADCAST_SECURE_DDS_PROFILE="${ROADCAST_SECURE_DDS_PROFILE}"
    ROADCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ROADCAST_SERVICE_DIR="$<TARGET_FILE_DIR:roadcast-graph>"
    ROADCAST_GRAPH_SERVICE="$<TARGET_FILE:roadcast-graph>"
    ROADCAST_REPLAY_TOOL="$<TARGET_FILE:roadcast-replay>"
    ROADCAST_ECHO_TOOL="$<TARGET_FILE:roadcast-echo>"
    ROADCAST_LOADTEST_TOOL="$<TARGET_FILE:roadcast-loadtest>"
    ROADCAST_VIEW_TOOL="$<TARGET_FILE:roadcast-view>")
  add_dependencies(${name} ${roadcast_programs})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration ${ARGN})
endfunction()

roadcast_process_test(graph_service_test roadcast_graph TIMEOUT 120)
roadcast_process_test(pipeline_test "roadcast_train;roadcast_steps_graph;roadcast_steps_spectral" TIMEOUT 120)
roadcast_process_test(secured_test "" TIMEOUT 180)
roadcast_process_test(health_test "" TIMEOUT 120)
roadcast_process_test(qos_profiles_test roadcast_loadtest TIMEOUT 120)
# Alone: they compare latencies and gaps, which the other tests beside them on 2 cores would decide.
roadcast_process_test(faults_test roadcast_loadtest TIMEOUT 180 RUN_SERIAL TRUE)

set(guard ${CMAKE_CURRENT_SOURCE_DIR}/integration/outside_loopback_guard.sh)
add_test(NAME LoopbackOnly.NoPacketLeavesLoopback
         COMMAND ${guard} 66 ${CMAKE_CURRENT_SOURCE_DIR}/integration/loopback_only.sh $<TARGET_FILE:roadcast-graph>
                 $<TARGET_FILE:roadcast-replay> $<TARGET_FILE:roadcast-echo> 66)
set_tests_properties(LoopbackOnly.NoPacketLeavesLoopback PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# Every C++ source follows .clang-format (tools/format.sh applies it).
add_test(NAME Format.EverySourceFileFollowsClangFormat COMMAND ${PROJECT_SOURCE_DIR}/tools/format.sh --check)

# lib/'s layers: each module includes only those lib/CMakeLists.txt defines before it, only
# lib/dds includes Fast DDS, and the README's layout lists them in that order.
add_test(NAME Build.SetupInstallsOnlyWhatIsMissingAndNothingWhenTold COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/setup_deps_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME Layout.EveryModuleIncludesOnlyWhatItLinksBelowIt COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/layering_test.py ${PROJECT_SOURCE_DIR})

# Every relative link of the README and the guides leads somewhere in the repository (none leaves
# it), and every lib/ file named in them or in a comment exists.
add_test(NAME Docs.EveryLinkAndNamedFileResolves COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/integration/doc_references_test.py ${PROJECT_SOURCE_DIR})

# Every shipped profile is well-formed XML: Fast DDS's parser forgives what other XML tools refuse
# (a double hyphen inside a comment, as three of them had).
add_test(NAME Profiles.EveryShippedXmlFileIsWellFormed COMMAND xmllint --noout ${ROADCAST_DATA_PROFILES})

# Two hosts (network namespaces over a veth pair): through a Discovery Server and its restart, and
# by static peers (the vehicle-network profile filled in); nothing on the link but the pair's
# unicast and, under the guard, nothing on this machine's own interfaces.
add_test(NAME TwoHosts.ForecastsCrossTheLinkAndOutliveTheDiscoveryServersRestart
         COMMAND ${guard} 57 ${CMAKE_CURRENT_SOURCE_DIR}/integration/two_hosts_test.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE_DIR:roadcast-graph> 57 discovery-server)
add_test(NAME TwoHosts.ForecastsCrossTheLinkWithStaticPeers
         COMMAND ${guard} 56 ${CMAKE_CURRENT_SOURCE_DIR}/integration/two_hosts_test.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE_DIR:roadcast-graph> 56 static-peers)
set_tests_properties(TwoHosts.ForecastsCrossTheLinkAndOutliveTheDiscoveryServersRestart TwoHosts.ForecastsCrossTheLinkWithStaticPeers
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)

add_test(NAME Secured.NoPlainTextOnTheWire
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/plaintext_capture.sh $<TARGET_FILE:roadcast-graph>
                 $<TARGET_FILE:roadcast-replay> $<TARGET_FILE:roadcast-echo> $<TARGET_FILE:roadcast-keystore> 97)
set_tests_properties(Secured.NoPlainTextOnTheWire PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

if(ROADCAST_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

add_test(NAME Demo.LivePipelineAndCleanStop
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/demo_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} 71)
# Secured, with the live view too (its own identity in the keystore).
add_test(NAME Demo.SecuredLivePipelineWithViewAndCleanStop
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/demo_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} 98 --secure --view)
set_tests_properties(Demo.LivePipelineAndCleanStop Demo.SecuredLivePipelineWithViewAndCleanStop PROPERTIES TIMEOUT 120)

# The installed tree alone runs the pipeline: cmake --install into a throwaway prefix, the source
# and build trees hidden (a mount namespace: root, which CI has; skipped without it).
add_test(NAME Install.ThePipelineRunsFromTheInstalledFilesAlone
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/install_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} 81)
set_tests_properties(Install.ThePipelineRunsFromTheInstalledFilesAlone PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)

# A portable build's programs use nothing beyond their target (skipped for native and other targets).
add_test(NAME Build.TheProgramsUseNoInstructionBeyondTheirTarget
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/instruction_set_test.sh "${ROADCAST_TARGET_ARCH}"
                 $<TARGET_FILE:roadcast-graph> $<TARGET_FILE:roadcast-trajectory> $<TARGET_FILE:roadcast-spectral>
                 $<TARGET_FILE:roadcast-behavior> $<TARGET_FILE:roadcast-autoware> $<TARGET_FILE:roadcast-replay>)
set_tests_properties(Build.TheProgramsUseNoInstructionBeyondTheirTarget PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)

# The services link inference only (roadcast_inference): not the training code, the readers and
# the simulator, the evaluation, the reports or k-means, by their link lines and their symbols.
add_test(NAME Build.TheServicesLinkOnlyWhatTheyRun
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/link_closure_test.sh ${PROJECT_BINARY_DIR}/services/link_closure.txt
                 $<TARGET_FILE:roadcast-train>
                 $<TARGET_FILE:roadcast-graph> $<TARGET_FILE:roadcast-trajectory> $<TARGET_FILE:roadcast-spectral>
                 $<TARGET_FILE:roadcast-behavior> $<TARGET_FILE:roadcast-autoware> $<TARGET_FILE:roadcast-autoware-input>)

# The Debian package: lintian, then installed, started, fed, stopped and purged in a clean root
# booted by systemd-nspawn (root, which CI has; skipped without it).
add_test(NAME Package.TheDebInstallsRunsAndPurgesCleanInABootedDebianRoot
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/package_test.sh ${PROJECT_BINARY_DIR})
# Alone: debootstrap, lintian and a booted root beside the latency tests would decide their figures.
set_tests_properties(Package.TheDebInstallsRunsAndPurgesCleanInABootedDebianRoot PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

add_test(NAME Tools.TrainResumeEvaluate
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/train_eval_test.sh $<TARGET_FILE:roadcast-train> $<TARGET_FILE:roadcast-eval>)
set_tests_properties(Tools.TrainResumeEvaluate PROPERTIES TIMEOUT 120)
add_test(NAME Tools.EvalScoresRoadUsersApartAndEachPlaceWithItsMap
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/eval_places_test.sh $<TARGET_FILE:roadcast-eval>
                 ${PROJECT_SOURCE_DIR}/tests/maps/two_lanes_local.osm)
set_tests_properties(Tools.EvalScoresRoadUsersApartAndEachPlaceWithItsMap PROPERTIES TIMEOUT 120)
add_test(NAME Tools.LeaveOnePlaceOutTrainsAndScoresEachPlace
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/leave_one_place_out_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(Tools.LeaveOnePlaceOutTrainsAndScoresEachPlace PROPERTIES TIMEOUT 180)
add_test(NAME Tools.LoadTestRunsOneCaseAndStopsEverything
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/loadtest_run_test.sh $<TARGET_FILE:roadcast-loadtest> 79)
set_tests_properties(Tools.LoadTestRunsOneCaseAndStopsEverything PROPERTIES TIMEOUT 180)

# ROS 2's decoders (npm, installed by tools/setup-deps.sh) read every topic type as RoadCast's
# writers serialize it, by the message package's .msg files.
add_executable(ros2_cdr_samples interop/ros2_cdr_samples.cc)
target_link_libraries(ros2_cdr_samples PRIVATE roadcast_dds roadcast_steps_autoware)
add_test(NAME Interop.Ros2DecodersReadEveryTopicTypeByTheMessagePackage
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interop/ros2_decode_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:ros2_cdr_samples>)
set_tests_properties(Interop.Ros2DecodersReadEveryTopicTypeByTheMessagePackage PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77)

# MCAP recordings of the live pipeline, read by Foxglove's reader and ROS 2's decoders (npm).
add_test(NAME Interop.McapRecordingsReadByFoxgloveAndReplayedAsFixtures
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interop/mcap_record_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:roadcast-graph>
                 $<TARGET_FILE:roadcast-replay> $<TARGET_FILE:roadcast-record> $<TARGET_FILE:roadcast-echo>)
set_tests_properties(Interop.McapRecordingsReadByFoxgloveAndReplayedAsFixtures PROPERTIES TIMEOUT 240 SKIP_RETURN_CODE 77)

# roadcast-autoware's PredictedObjects, recorded from a live pipeline and read by ROS 2's decoders
# (npm) by Autoware's definitions, checked against the recorded frames and forecasts.
add_test(NAME Interop.AutowarePredictedObjectsDecodedAndCheckedAgainstTheirInputs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interop/autoware_adapter_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:roadcast-graph>
                 $<TARGET_FILE:roadcast-replay> $<TARGET_FILE:roadcast-record> $<TARGET_FILE:roadcast-echo>)
set_tests_properties(Interop.AutowarePredictedObjectsDecodedAndCheckedAgainstTheirInputs PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)

# RoadCast in place of Autoware's prediction: a synthetic recording played as Autoware's tracker,
# through roadcast-autoware-input, the trajectory service and roadcast-autoware, recorded and read
# by ROS 2's decoders (npm); every PredictedObject is the tracker's object.
add_test(NAME Interop.TrackerToPredictedObjectsKeepsTheTrackersObjects
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interop/tracker_chain_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:roadcast-graph>
                 $<TARGET_FILE:roadcast-replay> $<TARGET_FILE:roadcast-record>)
set_tests_properties(Interop.TrackerToPredictedObjectsKeepsTheTrackersObjects PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)
# The same chain as RoadCast in place of Autoware's map_based_prediction: the worker on MAP_BASED.
add_test(NAME Interop.TrackerToMapBasedPredictedObjectsWithinTheLanelets
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interop/tracker_chain_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:roadcast-graph>
                 $<TARGET_FILE:roadcast-replay> $<TARGET_FILE:roadcast-record>
                 ${PROJECT_SOURCE_DIR}/tests/maps/two_lanes_local.osm 12)
set_tests_properties(Interop.TrackerToMapBasedPredictedObjectsWithinTheLanelets PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)
# The same on a real recording with its own map: INTERACTION's FT roundabout, from the shared data
# (skipped without it).
add_test(NAME Interop.InteractionRoundaboutThroughTheTrackerChainOnItsMap
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interop/tracker_chain_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:roadcast-graph>
                 $<TARGET_FILE:roadcast-replay> $<TARGET_FILE:roadcast-record>
                 ${ROADCAST_SHARED_DATA}/interaction/maps/DR_USA_Roundabout_FT.osm 13
                 ${ROADCAST_SHARED_DATA}/interaction/recorded_trackfiles/DR_USA_Roundabout_FT/vehicle_tracks_000.csv)
set_tests_properties(Interop.InteractionRoundaboutThroughTheTrackerChainOnItsMap PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77)

# roadcast-view through Foxglove's WebSocket client and headless Chromium on a live pipeline; the
# page's screenshot is kept in the build's tests/view-output.
add_test(NAME Interop.ViewSeenByFoxglovesClientAndHeadlessChromium
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interop/view_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:roadcast-graph>
                 $<TARGET_FILE:roadcast-replay> $<TARGET_FILE:roadcast-view> $<TARGET_FILE:roadcast-echo>
                 ${CMAKE_CURRENT_BINARY_DIR}/view-output)
set_tests_properties(Interop.ViewSeenByFoxglovesClientAndHeadlessChromium PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)

# roadcast-view against web pages and hostile clients, with the ws package's WebSocket client.
add_test(NAME Interop.ViewRefusesOtherSitesAndBoundsWhatAClientCanMakeItHold
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interop/view_guard_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:roadcast-view>)
set_tests_properties(Interop.ViewRefusesOtherSitesAndBoundsWhatAClientCanMakeItHold PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)

# Interop with another vendor: a Cyclone DDS consumer built, by docs/topics.md's commands, from the
# IDL RoadCast installs for other vendors.
find_package(CycloneDDS QUIET)
if(CycloneDDS_FOUND)
  # Under the packet guard: Cyclone's loopback config must keep it on loopback too.
  add_test(NAME Interop.CycloneConsumerReadsRoadCastTopics
           COMMAND ${guard} 72 ${CMAKE_CURRENT_SOURCE_DIR}/interop/cyclone_interop.sh ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE_DIR:roadcast-graph> $<TARGET_FILE:roadcast-replay> ${ROADCAST_VENDOR_IDL}
                   $<TARGET_FILE:roadcast-echo> $<TARGET_FILE:roadcast-keystore>)
  set_tests_properties(Interop.CycloneConsumerReadsRoadCastTopics PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77)
else()
  message(WARNING "Cyclone DDS not found: the interop test is not built (tools/setup-deps.sh installs it)")
endif()

# Labels, so that a part runs alone: unit (the libraries, in seconds), integration (the programs
# over DDS), system (scripts: the demo, install, two hosts, interop, checks of the tree), package
# (the Debian package in a booted root, minutes); fuzz (fuzz/CMakeLists.txt): the fuzz targets on
# their regressions and seeds.
get_property(roadcast_system_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${roadcast_system_tests} PROPERTIES LABELS system)
set_tests_properties(Package.TheDebInstallsRunsAndPurgesCleanInABootedDebianRoot PROPERTIES LABELS package)
