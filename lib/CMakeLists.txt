# One static library per module; a module's sources are the .cc files of its folder. The modules
# are defined bottom up: each file includes only modules defined before its own, and only what its
# library links (ctest Layout.EveryModuleIncludesOnlyWhatItLinksBelowIt), and the README's layout
# lists them so.
function(roadcast_module name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cc)
  add_library(roadcast_${name} STATIC ${sources})
  target_include_directories(roadcast_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(roadcast_${name} PUBLIC ${ARGN})
endfunction()
# A module built as several libraries, roadcast_<module>_<part>, one per call, of the SOURCES of
# its folder named (each .cc in one part): a program links the parts it runs, none of the others.
function(roadcast_module_part module part)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "SOURCES;LINKS")
  list(TRANSFORM arg_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/${module}/)
  add_library(roadcast_${module}_${part} STATIC ${arg_SOURCES})
  target_include_directories(roadcast_${module}_${part} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(roadcast_${module}_${part} PUBLIC ${arg_LINKS})
endfunction()

find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
find_package(nlohmann_json REQUIRED)
find_package(ZLIB REQUIRED)
find_package(pugixml REQUIRED)
find_package(yaml-cpp REQUIRED)
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)
find_package(Boost REQUIRED)
pkg_check_modules(ZSTD IMPORTED_TARGET libzstd)
find_path(WEBSOCKETPP_INCLUDE_DIR websocketpp/server.hpp REQUIRED)
find_path(ASIO_INCLUDE_DIR asio.hpp REQUIRED)
find_package(Threads REQUIRED)

# What the programs share that knows nothing of traffic: text files, child processes, progress
# bars, JSON reports, percentiles, UTF-8 and received strings made printable.
roadcast_module(util protobuf::libprotobuf fmt::fmt)
# The domain and its validation: agents, frames, scenes and tracks, stamps and clocks, frames
# checked and sources admitted, the bounded state kept per source, what reading input found, the
# topics' names.
roadcast_module(core roadcast_proto Eigen3::Eigen)
# The service runtime: logging and exit codes, text-proto configs read and checked whole, stop
# signals, systemd's readiness and watchdog, a service's counters, the installed layout, the
# resident heap, the instruction set built for.
roadcast_module(runtime roadcast_core roadcast_util roadcast_proto CLI11::CLI11 spdlog::spdlog PkgConfig::SYSTEMD)
target_compile_definitions(roadcast_runtime PRIVATE ROADCAST_BIN_TO_DATA="${ROADCAST_BIN_TO_DATA}")
set_source_files_properties(runtime/build_target.cc PROPERTIES COMPILE_DEFINITIONS ROADCAST_TARGET_ARCH_NAME="${ROADCAST_TARGET_ARCH}")
roadcast_module(nn Eigen3::Eigen roadcast_proto)
if(ROADCAST_FUZZ)
  # The networks' arithmetic reads no input: comparisons traced in its loops only slow the fuzzers.
  target_compile_options(roadcast_nn PRIVATE -fno-sanitize-coverage=trace-cmp)
endif()

# The stages the services run.
roadcast_module(graph roadcast_core Eigen3::Eigen Spectra::Spectra)
# The lanelet2 map: the OSM file (pugixml), its projection (GeographicLib), the lane graph, the
# spatial index (Boost.Geometry).
roadcast_module(map roadcast_core roadcast_proto pugixml::pugixml PkgConfig::GEOGRAPHICLIB Boost::headers yaml-cpp fmt::fmt)
roadcast_module(forecast roadcast_core Eigen3::Eigen fmt::fmt)
# Autoware's map-based prediction, as built by RoadCast: reference paths along the lane graph and
# each agent's modes on them.
roadcast_module(lanes roadcast_map roadcast_forecast)
roadcast_module(behavior roadcast_core roadcast_forecast roadcast_proto Eigen3::Eigen)
# Inference: the learned models read from their files (both streams' and the behavior classifier)
# and the predictors and the learned behavior stage the services run. What
# trains them (samples, tasks, the trainer, calibration, cluster targets) is roadcast_train, and the
# dataset readers and the simulator roadcast_data: neither is linked into a service.
roadcast_module(inference roadcast_nn roadcast_forecast roadcast_lanes roadcast_behavior roadcast_runtime fmt::fmt)
# roadcast-autoware's join of frames and forecasts and their form as Autoware's PredictedObjects;
# Autoware's tracked objects as frames.
roadcast_module(autoware roadcast_core roadcast_forecast roadcast_proto fmt::fmt)
# roadcast-view's frames, scenes and map (Foxglove's SceneUpdate as JSON).
roadcast_module(view roadcast_core roadcast_util roadcast_forecast roadcast_behavior roadcast_map nlohmann_json::nlohmann_json fmt::fmt)

# Formats and transports.
# MCAP files, written and read from the specification (mcap.dev/spec); zstd chunks when Debian's
# libzstd is there (optional), CRC32 from zlib.
roadcast_module(mcap roadcast_core ZLIB::ZLIB fmt::fmt spdlog::spdlog)
if(ZSTD_FOUND)
  target_link_libraries(roadcast_mcap PUBLIC PkgConfig::ZSTD)
  target_compile_definitions(roadcast_mcap PRIVATE ROADCAST_HAVE_ZSTD)
else()
  message(STATUS "libzstd not found: MCAP recordings can only be uncompressed")
endif()
# A Foxglove WebSocket server on Debian's websocketpp and standalone asio, which build as C++17
# only (websocketpp 0.8's templates are not C++20); its header keeps them out of its users.
roadcast_module(websocket roadcast_util nlohmann_json::nlohmann_json Threads::Threads)
set_target_properties(roadcast_websocket PROPERTIES CXX_STANDARD 17)
target_include_directories(roadcast_websocket SYSTEM PRIVATE ${WEBSOCKETPP_INCLUDE_DIR} ${ASIO_INCLUDE_DIR})
target_compile_definitions(roadcast_websocket PRIVATE ASIO_STANDALONE)
# DDS Security's documents and keystore, free of DDS: the plugins read what it writes.
roadcast_module(security roadcast_runtime roadcast_util fmt::fmt)
# The transport, the only module that includes Fast DDS: profiles, QoS, participants, typed
# readers and writers, the guarded type support, rc/status and the service loop.
roadcast_module(dds roadcast_runtime roadcast_security roadcast_idl CLI11::CLI11 spdlog::spdlog)
# The programs' glue above the transport, free of Fast DDS but for the types fastddsgen makes:
# each service's step (its samples converted, admitted into its stage, the output built, every
# refusal and event counted), roadcast-view's, the samples as JSON, recorded rc/agents frames.
roadcast_module_part(steps frames SOURCES agent_frame_conversion.cc LINKS roadcast_core roadcast_idl)
roadcast_module_part(steps graph SOURCES graph_conversion.cc graph_step.cc LINKS roadcast_steps_frames roadcast_graph roadcast_runtime)
roadcast_module_part(steps trajectory SOURCES trajectory_conversion.cc trajectory_step.cc
                     LINKS roadcast_steps_frames roadcast_forecast roadcast_runtime)
roadcast_module_part(steps spectral SOURCES spectrum_conversion.cc spectral_step.cc LINKS roadcast_forecast roadcast_runtime roadcast_idl)
roadcast_module_part(steps behavior SOURCES behavior_conversion.cc theta_rule_step.cc learned_behavior_step.cc
                     LINKS roadcast_steps_frames roadcast_steps_spectral roadcast_inference roadcast_runtime)
roadcast_module_part(steps autoware_messages SOURCES autoware_message_fields.cc tracked_objects_message.cc LINKS roadcast_autoware roadcast_idl)
roadcast_module_part(steps autoware SOURCES predicted_objects_message.cc autoware_step.cc
                     LINKS roadcast_steps_frames roadcast_steps_trajectory roadcast_steps_autoware_messages roadcast_autoware roadcast_runtime)
roadcast_module_part(steps autoware_input SOURCES tracker_input_step.cc
                     LINKS roadcast_steps_frames roadcast_steps_autoware_messages roadcast_autoware roadcast_runtime)
roadcast_module_part(steps view SOURCES view_conversion.cc view_step.cc
                     LINKS roadcast_steps_frames roadcast_steps_trajectory roadcast_view roadcast_behavior roadcast_runtime)
roadcast_module_part(steps json SOURCES sample_json.cc LINKS roadcast_idl nlohmann_json::nlohmann_json fmt::fmt)
roadcast_module_part(steps recording SOURCES recorded_agent_frames.cc LINKS roadcast_steps_frames roadcast_dds roadcast_mcap)

# What only the tools link: the readers and the simulator, training, evaluation, the reports.
roadcast_module(data roadcast_core Eigen3::Eigen pugixml::pugixml)
roadcast_module(cluster Eigen3::Eigen)
# The graph stage run over a whole scene and the behavior labels' accuracy against true styles,
# offline: what roadcast-inspect's and roadcast-eval's reports share.
roadcast_module(offline roadcast_data roadcast_graph roadcast_behavior)
roadcast_module(inspect roadcast_offline roadcast_data roadcast_graph roadcast_behavior roadcast_util)
roadcast_module(eval roadcast_inference roadcast_data roadcast_offline fmt::fmt)
roadcast_module(train roadcast_eval roadcast_inference roadcast_data roadcast_graph roadcast_cluster roadcast_offline fmt::fmt)
roadcast_module(loadtest roadcast_eval roadcast_util roadcast_proto fmt::fmt nlohmann_json::nlohmann_json)
