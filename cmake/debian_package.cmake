# The Debian package: cpack -G DEB (build/CPackConfig.cmake) turns the install tree, under
# /usr, into heavelab_<version>_<arch>.deb. Its dependencies are what dpkg-shlibdeps finds the
# installed programs link (Qt's runtime libraries, libc, ...), plus the Qt platform plugins
# the window loads at run time (no program links them, so shlibdeps cannot see them).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME heavelab)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "HeaveLab developers")
set(CPACK_PACKAGE_CONTACT "HeaveLab developers <maintainers@heavelab.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "simulator of offshore drilling with active heave compensation")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "HeaveLab simulates a floating rig drilling while the vessel heaves: a crown-mounted
compensator (an air spring plus a hydraulic actuator driven by feed-forward from
the heave) keeps the weight on the bit steady. It shows where the bit load and the
wire-rope load still vary and how an impedance sub smooths the bit load: live charts,
lanes, Bode view, sweeps, operability over sea states, PDF reports, and a training
station with exercises, faults, a driller's console and debriefs. heavelab-cli runs
scenarios, sweeps and cluster studies from scripts.")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE ${HEAVELAB_HOMEPAGE})
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
if(HEAVELAB_BUILD_GUI)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins")
endif()
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/package)
set(CPACK_INSTALL_CMAKE_PROJECTS "${PROJECT_BINARY_DIR};${PROJECT_NAME};ALL;/")
include(CPack)
