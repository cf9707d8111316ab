# What `cmake --install` puts where (GNU's layout under the prefix): the programs in bin/; the
# services' configs in etc/roadcast/ (/etc/roadcast for the prefix /usr); the DDS profiles,
# models, the topic types' IDL for other vendors and the training yardstick in share/roadcast/, the systemd units there too (in
# /lib/systemd/system for the prefix /usr); a manual page per program in share/man/man1/; the
# copyright and the changelog in share/doc/roadcast/.
# The programs find the share/roadcast/ files relative to themselves (runtime/installed_paths.h).
# Each installed program with what its manual page says it is (the page's NAME line).
set(programs
  "roadcast-graph:builds the traffic graph and its spectrum of every frame of rc/agents"
  "roadcast-trajectory:forecasts every agent's trajectory with uncertainty from rc/agents"
  "roadcast-spectral:forecasts each source's graph spectra from rc/graph"
  "roadcast-behavior:labels every agent overspeeding, neutral or underspeeding"
  "roadcast-autoware:publishes RoadCast's forecasts as Autoware's PredictedObjects"
  "roadcast-autoware-input:publishes Autoware's tracked objects as frames of rc/agents"
  "roadcast-replay:publishes rc/agents from datasets, recordings or synthetic traffic"
  "roadcast-echo:prints the samples of a RoadCast topic"
  "roadcast-inspect:reports on trajectory datasets and their traffic graphs"
  "roadcast-train:trains RoadCast's stream 1 and stream 2 models"
  "roadcast-eval:evaluates trajectory forecasts against the constant-velocity baselines"
  "roadcast-loadtest:runs RoadCast's load test"
  "roadcast-keystore:makes and checks RoadCast's DDS Security keystore"
  "roadcast-record:records RoadCast's topics into an MCAP file"
  "roadcast-view:serves the live pipeline to Foxglove and to a web page")
find_program(HELP2MAN help2man REQUIRED)
set(targets "")
set(pages "")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/man)
foreach(entry ${programs})
  string(REPLACE ":" ";" entry "${entry}")
  list(GET entry 0 program)
  list(GET entry 1 whatis)
  list(APPEND targets ${program})
  # The page is the program's own --help, so it says what the program does today.
  set(page ${CMAKE_CURRENT_BINARY_DIR}/man/${program}.1)
  add_custom_command(OUTPUT ${page}.gz
    COMMAND ${HELP2MAN} --no-info --no-discard-stderr --version-string=${PROJECT_VERSION} --name=${whatis}
            --output=${page} $<TARGET_FILE:${program}>
    COMMAND gzip -9nf ${page}
    DEPENDS ${program} VERBATIM)
  list(APPEND pages ${page}.gz)
endforeach()
add_custom_target(roadcast_manual_pages ALL DEPENDS ${pages})
install(TARGETS ${targets} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
file(GLOB configs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/config/*.pbtxt)
set(ROADCAST_CONFIGS ${configs} PARENT_SCOPE)  # the package marks them conffiles (package.cmake)
install(FILES ${ROADCAST_DATA_PROFILES} DESTINATION ${ROADCAST_INSTALL_DATADIR}/dds)
install(FILES ${ROADCAST_DATA_MODELS} DESTINATION ${ROADCAST_INSTALL_DATADIR}/models)
install(FILES ${ROADCAST_VENDOR_IDL} DESTINATION ${ROADCAST_INSTALL_DATADIR}/idl)
# Run by roadcast-loadtest through python3, so not an executable of the package.
install(FILES ${ROADCAST_DATA_YARDSTICK} DESTINATION ${ROADCAST_INSTALL_DATADIR}/train)
# Debian's places for a package's documents: its copyright, and its changelog compressed as
# Debian's tools do it (gzip -9n: no name, no stamp, so the same bytes every build).
configure_file(debian/changelog ${CMAKE_CURRENT_BINARY_DIR}/changelog COPYONLY)
file(STRINGS debian/changelog changelog_head LIMIT_COUNT 1)
if(NOT changelog_head MATCHES "^roadcast \\(${PROJECT_VERSION}\\) ")
  message(FATAL_ERROR "deploy/debian/changelog's latest entry is not of version ${PROJECT_VERSION}: ${changelog_head}")
endif()
# The package's maintainer (package.cmake's contact) is who signed the latest entry.
file(STRINGS debian/changelog changelog_signature REGEX "^ -- " LIMIT_COUNT 1)
string(REGEX REPLACE "^ -- (.*>)  .*$" "\\1" ROADCAST_MAINTAINER "${changelog_signature}")
if(NOT ROADCAST_MAINTAINER MATCHES "^[^<]+ <[^>]+>$")
  message(FATAL_ERROR "deploy/debian/changelog's latest entry has no ' -- Name <address>  date' line: ${changelog_signature}")
endif()
set(ROADCAST_MAINTAINER ${ROADCAST_MAINTAINER} PARENT_SCOPE)
execute_process(COMMAND gzip -9n -c ${CMAKE_CURRENT_BINARY_DIR}/changelog OUTPUT_FILE ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz
                COMMAND_ERROR_IS_FATAL ANY)
install(FILES debian/copyright ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz DESTINATION ${CMAKE_INSTALL_DOCDIR})
# The configs and the systemd units go where the prefix an install is given says, decided at
# install time: under /usr (Debian's packages, or `cmake --install --prefix /usr`) Debian's places,
# /etc/roadcast and /lib/systemd/system; under any other prefix PREFIX/etc/roadcast and
# PREFIX/share/roadcast/systemd. The units name the programs and configs where this install puts
# them (written under DESTDIR when one is set, as file(INSTALL) does).
install(CODE "
  if(CMAKE_INSTALL_PREFIX STREQUAL \"/usr\")
    set(ROADCAST_INSTALL_FULL_SYSCONFDIR /etc/roadcast)
    set(unit_dir /lib/systemd/system)
  else()
    set(ROADCAST_INSTALL_FULL_SYSCONFDIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_SYSCONFDIR}/roadcast\")
    set(unit_dir \"\${CMAKE_INSTALL_PREFIX}/${ROADCAST_INSTALL_DATADIR}/systemd\")
  endif()
  file(INSTALL ${configs} DESTINATION \"\${ROADCAST_INSTALL_FULL_SYSCONFDIR}\")
  file(INSTALL \"${CMAKE_CURRENT_SOURCE_DIR}/systemd/roadcast.target\" DESTINATION \"\${unit_dir}\")
  set(CMAKE_INSTALL_FULL_BINDIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
  set(ROADCAST_INSTALL_FULL_DATADIR \"\${CMAKE_INSTALL_PREFIX}/${ROADCAST_INSTALL_DATADIR}\")
  foreach(name roadcast-service@.service roadcast-discovery-server.service)
    set(unit \"\$ENV{DESTDIR}\${unit_dir}/\${name}\")
    message(STATUS \"Installing: \${unit}\")
    configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/systemd/\${name}.in\" \"\${unit}\" @ONLY)
    file(INSTALL \"${CMAKE_CURRENT_SOURCE_DIR}/systemd/roadcast-sandbox.conf\" DESTINATION \"\${unit_dir}/\${name}.d\")
  endforeach()
")
