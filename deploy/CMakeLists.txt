# What `cmake --install` puts where (GNU's layout under the prefix): the programs in bin/; the
# services' configs in etc/roadcast/ (/etc/roadcast for the prefix /usr); the DDS profiles,
# models, systemd units and the training yardstick in share/roadcast/. The programs find the
# share/roadcast/ files relative to themselves (core/installed_paths.h).
# Under the prefix /usr the configs go to /etc (GNUInstallDirs' rule, Debian's place); under any other,
# to PREFIX/etc, following `cmake --install --prefix`.
if(CMAKE_INSTALL_FULL_SYSCONFDIR STREQUAL "/etc")
  set(ROADCAST_INSTALL_SYSCONFDIR /etc/roadcast)
else()
  set(ROADCAST_INSTALL_SYSCONFDIR ${CMAKE_INSTALL_SYSCONFDIR}/roadcast)
endif()

install(TARGETS roadcast-graph roadcast-trajectory roadcast-spectral roadcast-behavior roadcast-autoware
                roadcast-replay roadcast-echo roadcast-inspect roadcast-train roadcast-eval roadcast-loadtest
                roadcast-keystore roadcast-record roadcast-view
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
file(GLOB configs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/config/*.pbtxt)
install(FILES ${configs} DESTINATION ${ROADCAST_INSTALL_SYSCONFDIR})
install(FILES ${ROADCAST_DATA_PROFILES} DESTINATION ${ROADCAST_INSTALL_DATADIR}/dds)
install(FILES ${ROADCAST_DATA_MODELS} DESTINATION ${ROADCAST_INSTALL_DATADIR}/models)
install(PROGRAMS ${ROADCAST_DATA_YARDSTICK} DESTINATION ${ROADCAST_INSTALL_DATADIR}/train)
install(FILES systemd/roadcast.target DESTINATION ${ROADCAST_INSTALL_DATADIR}/systemd)
# The unit names the programs and configs where this install puts them: written at install time,
# with the prefix `cmake --install --prefix` was given (and under DESTDIR when one is set).
install(CODE "
  set(CMAKE_INSTALL_FULL_BINDIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
  if(IS_ABSOLUTE \"${ROADCAST_INSTALL_SYSCONFDIR}\")
    set(ROADCAST_INSTALL_FULL_SYSCONFDIR \"${ROADCAST_INSTALL_SYSCONFDIR}\")
  else()
    set(ROADCAST_INSTALL_FULL_SYSCONFDIR \"\${CMAKE_INSTALL_PREFIX}/${ROADCAST_INSTALL_SYSCONFDIR}\")
  endif()
  set(unit \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${ROADCAST_INSTALL_DATADIR}/systemd/roadcast-service@.service\")
  message(STATUS \"Installing: \${unit}\")
  configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/systemd/roadcast-service@.service.in\" \"\${unit}\" @ONLY)
")
