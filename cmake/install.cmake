# The install tree (GNU layout under CMAKE_INSTALL_PREFIX; the Debian package uses /usr):
#   bin/heavelab, bin/heavelab-cli
#   share/applications/<id>.desktop, share/metainfo/<id>.metainfo.xml,
#   share/icons/hicolor/{scalable,16x16,...,256x256}/apps/<id>.{svg,png}
#   share/man/man1/heavelab.1.gz, heavelab-cli.1.gz   (help2man, from the programs' --help)
#   share/doc/heavelab/     README.md, copyright, the manual (docs/*.md and its pictures),
#                           examples/slurm-study.sh
#   share/heavelab/         scenarios/*.json (the presets), exercises/ (and their answers),
#                           vessels/*.csv (the built-in vessels' heave RAO tables),
#                           scatter/*.csv (a site's scatter diagram for operability --scatter),
#                           examples/*.json (the README's worked example)
# The programs read nothing from here at run time: presets, exercises and vessels are compiled in,
# and the window's icon is a Qt resource. These files are for users and the desktop.
include(GNUInstallDirs)
set(HEAVELAB_APP_ID org.heavelab.heavelab)
set(HEAVELAB_HOMEPAGE "https://heavelab.org" CACHE STRING
    "Home page named by the AppStream metainfo and the package; it serves screenshot.png")
set(HEAVELAB_DOCDIR ${CMAKE_INSTALL_DATADIR}/doc/heavelab)
set(_res ${PROJECT_SOURCE_DIR}/resources)

install(TARGETS heavelab-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES README.md DESTINATION ${HEAVELAB_DOCDIR})
install(FILES LICENSE DESTINATION ${HEAVELAB_DOCDIR} RENAME copyright)
file(GLOB _docs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md ${PROJECT_SOURCE_DIR}/docs/*.png)
install(FILES ${_docs} DESTINATION ${HEAVELAB_DOCDIR})
install(PROGRAMS docs/slurm-study.sh DESTINATION ${HEAVELAB_DOCDIR}/examples)
install(DIRECTORY ${_res}/scenarios ${_res}/exercises DESTINATION ${CMAKE_INSTALL_DATADIR}/heavelab
        FILES_MATCHING PATTERN "*.json")
install(DIRECTORY ${_res}/examples DESTINATION ${CMAKE_INSTALL_DATADIR}/heavelab
        FILES_MATCHING PATTERN "*.json")
install(DIRECTORY ${_res}/vessels ${_res}/scatter DESTINATION ${CMAKE_INSTALL_DATADIR}/heavelab
        FILES_MATCHING PATTERN "*.csv")

# manual pages: help2man turns each program's --help and --version into roff; heavelab-cli's
# page also holds every subcommand's --help (cmake/man_page.cmake), so they cannot drift
find_program(HEAVELAB_HELP2MAN help2man)
if(NOT HEAVELAB_HELP2MAN)
  message(WARNING "help2man not found (Debian package help2man): no manual pages are built")
endif()
function(heavelab_man_page target summary)
  if(NOT HEAVELAB_HELP2MAN)
    return()
  endif()
  set(_out ${PROJECT_BINARY_DIR}/man/${target}.1.gz)
  add_custom_command(
    OUTPUT ${_out}
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${target}> -DNAME=${target}
            "-DSUMMARY=${summary}" -DHELP2MAN=${HEAVELAB_HELP2MAN} -DOUT=${_out}
            -P ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
    DEPENDS ${target} ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
    COMMENT "Manual page ${target}(1)" VERBATIM)
  add_custom_target(${target}_man ALL DEPENDS ${_out})
  install(FILES ${_out} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endfunction()
heavelab_man_page(heavelab-cli "command-line simulator of drilling with active heave compensation")

if(HEAVELAB_BUILD_GUI)
  install(TARGETS heavelab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  heavelab_man_page(heavelab "desktop simulator of drilling with active heave compensation")
  install(FILES ${_res}/desktop/${HEAVELAB_APP_ID}.desktop
          DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  configure_file(${_res}/desktop/${HEAVELAB_APP_ID}.metainfo.xml.in
                 ${PROJECT_BINARY_DIR}/desktop/${HEAVELAB_APP_ID}.metainfo.xml @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/desktop/${HEAVELAB_APP_ID}.metainfo.xml
          DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  install(FILES ${_res}/desktop/heavelab.svg RENAME ${HEAVELAB_APP_ID}.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  add_executable(heavelab_render_icon ${_res}/desktop/render_icon.cpp)
  target_link_libraries(heavelab_render_icon PRIVATE Qt6::Gui Qt6::Svg)
  heavelab_warnings(heavelab_render_icon)
  set(_pngs "")
  foreach(_size 16 22 24 32 48 64 128 256)
    set(_png ${PROJECT_BINARY_DIR}/desktop/icon-${_size}.png)
    add_custom_command(
      OUTPUT ${_png}
      COMMAND heavelab_render_icon ${_res}/desktop/heavelab.svg ${_size} ${_png}
      DEPENDS heavelab_render_icon ${_res}/desktop/heavelab.svg VERBATIM)
    list(APPEND _pngs ${_png})
    install(FILES ${_png} RENAME ${HEAVELAB_APP_ID}.png
            DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${_size}x${_size}/apps)
  endforeach()
  add_custom_target(heavelab_icons ALL DEPENDS ${_pngs})
endif()

include(${PROJECT_SOURCE_DIR}/cmake/debian_package.cmake)
