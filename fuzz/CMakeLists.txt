# The fuzz targets. With ROADCAST_FUZZ (clang; tools/fuzz.sh) each is a libFuzzer program built
# with ASan and UBSan; otherwise each is built with replay_main.cc and ctest runs it on the
# crashes once found (regressions/<target>) and on the seeds (roadcast-fuzz-seeds).
add_library(roadcast_fuzz_pipeline STATIC fuzz_pipeline.cc)
target_include_directories(roadcast_fuzz_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(roadcast_fuzz_pipeline PUBLIC roadcast_dds roadcast_steps_graph roadcast_steps_trajectory roadcast_steps_spectral
                      roadcast_steps_behavior roadcast_steps_autoware roadcast_steps_autoware_input roadcast_steps_view roadcast_steps_recording roadcast_inference roadcast_data roadcast_map)

add_executable(roadcast-fuzz-seeds make_seeds.cc)
target_link_libraries(roadcast-fuzz-seeds PRIVATE roadcast_fuzz_pipeline CLI11::CLI11)

set(seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds)
if(NOT ROADCAST_FUZZ AND ROADCAST_BUILD_TESTS)
  add_test(NAME Fuzz.Seeds COMMAND roadcast-fuzz-seeds ${seeds} --source ${PROJECT_SOURCE_DIR})
  set_tests_properties(Fuzz.Seeds PROPERTIES FIXTURES_SETUP fuzz_seeds LABELS fuzz)
endif()

# name: the target (fuzz_<name>); the rest: its sources and compile definitions.
function(roadcast_fuzz_target name)
  cmake_parse_arguments(arg "" "" "SOURCES;DEFINITIONS" ${ARGN})
  add_executable(fuzz_${name} ${arg_SOURCES})
  target_compile_definitions(fuzz_${name} PRIVATE ${arg_DEFINITIONS})
  target_link_libraries(fuzz_${name} PRIVATE roadcast_fuzz_pipeline)
  if(ROADCAST_FUZZ)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(fuzz_${name} PRIVATE replay_main.cc)
    if(ROADCAST_BUILD_TESTS)
      add_test(NAME Fuzz.${name}.RegressionsAndSeeds
               COMMAND fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name} ${seeds}/${name})
      set_tests_properties(Fuzz.${name}.RegressionsAndSeeds PROPERTIES FIXTURES_REQUIRED fuzz_seeds TIMEOUT 300 LABELS fuzz)
    endif()
  endif()
endfunction()

roadcast_fuzz_target(dataset_reader SOURCES fuzz_dataset_reader.cc)
roadcast_fuzz_target(text_config SOURCES fuzz_text_config.cc)
roadcast_fuzz_target(model_file SOURCES fuzz_model_file.cc)
roadcast_fuzz_target(dds_profile SOURCES fuzz_dds_profile.cc)
roadcast_fuzz_target(mcap_recording SOURCES fuzz_mcap_recording.cc)
roadcast_fuzz_target(map_file SOURCES fuzz_map_file.cc)
roadcast_fuzz_target(projector_info SOURCES fuzz_projector_info.cc)
roadcast_fuzz_target(agent_frame SOURCES fuzz_samples.cc DEFINITIONS ROADCAST_FUZZ_SAMPLE=AgentFrame ROADCAST_FUZZ_ENTRY=agents)
roadcast_fuzz_target(traffic_graph SOURCES fuzz_samples.cc DEFINITIONS ROADCAST_FUZZ_SAMPLE=TrafficGraph ROADCAST_FUZZ_ENTRY=graph)
roadcast_fuzz_target(trajectory_forecast SOURCES fuzz_samples.cc
                     DEFINITIONS ROADCAST_FUZZ_SAMPLE=TrajectoryForecast ROADCAST_FUZZ_ENTRY=trajectory_forecast)
roadcast_fuzz_target(spectrum_forecast SOURCES fuzz_samples.cc
                     DEFINITIONS ROADCAST_FUZZ_SAMPLE=SpectrumForecast ROADCAST_FUZZ_ENTRY=spectrum)
roadcast_fuzz_target(tracked_objects SOURCES fuzz_samples.cc
                     DEFINITIONS ROADCAST_FUZZ_SAMPLE=TrackedObjects ROADCAST_FUZZ_PACKAGE=autoware_perception_msgs ROADCAST_FUZZ_ENTRY=tracked)
