# The Debian package (cpack -G DEB in the build tree): everything `cmake --install --prefix /usr`
# puts, so Debian's places (deploy/CMakeLists.txt): the programs in /usr/bin, the configs in
# /etc/roadcast as conffiles, the profiles and models in /usr/share/roadcast, the units in
# /lib/systemd/system; its dependencies from dpkg-shlibdeps over the programs; maintainer scripts
# that make the roadcast system user and tell systemd (deploy/debian/). tests/integration/
# package_test.sh builds it and checks it with lintian.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME roadcast)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT ${ROADCAST_MAINTAINER})  # who signed deploy/debian/changelog's latest entry
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "forecasts of road agents' trajectories and behavior, over DDS")
# The extended description; the synopsis is the summary above.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "RoadCast predicts, for every agent around a vehicle, its trajectory over the
next seconds with uncertainty and its behavior (overspeeding, neutral or
underspeeding), as separate services (graph building, trajectory stream,
spectral stream, behavior classification) talking over DDS topics.

The services run as systemd units of the template roadcast-service@.service
(roadcast.target starts the four), as the system user roadcast, on the
loopback-only DDS profile unless /etc/roadcast/roadcast.env names another.
Hosts that meet through a Fast DDS Discovery Server run it as
roadcast-discovery-server.service (fast-discovery-server, of fastdds-tools).")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "adduser")  # the maintainer scripts' adduser and deluser
# roadcast-discovery-server.service runs its fast-discovery-server, on the one host that needs it.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "fastdds-tools")
# Installed with the prefix /usr under a staging DESTDIR, so that /etc and /lib land in the package.
set(CPACK_INSTALL_PREFIX /usr)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_SET_DESTDIR ON)
set(CPACK_STRIP_FILES ON)
# Every config the package installs is a conffile: an administrator's edit survives an upgrade.
set(conffiles "")
foreach(c ${ROADCAST_CONFIGS})
  cmake_path(GET c FILENAME name)
  string(APPEND conffiles "/etc/roadcast/${name}\n")
endforeach()
file(WRITE ${PROJECT_BINARY_DIR}/deploy/debian/conffiles "${conffiles}")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${PROJECT_BINARY_DIR}/deploy/debian/conffiles ${PROJECT_SOURCE_DIR}/deploy/debian/postinst
    ${PROJECT_SOURCE_DIR}/deploy/debian/prerm ${PROJECT_SOURCE_DIR}/deploy/debian/postrm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
