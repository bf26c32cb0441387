# Installation layout and the Debian package (CPack).
#
#   <prefix>/bin/gaitstudio, gaitstudio-cli, gaitstudio-robotd   (install() rules in app/*)
#   <prefix>/share/gaitstudio/{robots,gaits,examples}              bundled data; the programs
#                                                                  find it as ../share/gaitstudio
#                                                                  next to their executable
#   <prefix>/share/applications/<id>.desktop, metainfo/<id>.metainfo.xml,
#   icons/hicolor/scalable/apps/<id>.svg, mime/packages/<id>.xml, man/man1/<program>.1.gz and
#   gaitstudio-cli-<subcommand>.1.gz, bash-completion/completions/gaitstudio-cli
#
# `cpack -G DEB` in the build folder writes gaitstudio_<version>_<arch>.deb there.

set(GS_APP_ID "org.ragno.gaitstudio" CACHE STRING "Reverse-DNS id of the desktop application")
set(GS_PACKAGE_MAINTAINER
    "Gait Studio maintainers <maintainers@users.noreply.gaitstudio.example>"
    CACHE STRING "Maintainer field of the Debian package")

# --- bundled data -----------------------------------------------------------------------------
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/robots ${PROJECT_SOURCE_DIR}/resources/gaits
                  ${PROJECT_SOURCE_DIR}/resources/examples ${PROJECT_SOURCE_DIR}/resources/models
        DESTINATION ${CMAKE_INSTALL_DATADIR}/gaitstudio)

# --- desktop integration ----------------------------------------------------------------------
if(GS_BUILD_GUI)
    configure_file(linux/gaitstudio.desktop.in ${CMAKE_CURRENT_BINARY_DIR}/${GS_APP_ID}.desktop
                   @ONLY)
    configure_file(linux/gaitstudio.metainfo.xml.in
                   ${CMAKE_CURRENT_BINARY_DIR}/${GS_APP_ID}.metainfo.xml @ONLY)
    # the project and gait file types the desktop entry opens (shared-mime-info)
    configure_file(linux/gaitstudio.mime.xml.in ${CMAKE_CURRENT_BINARY_DIR}/mime/${GS_APP_ID}.xml
                   @ONLY)
    install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mime/${GS_APP_ID}.xml
            DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages)
    install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${GS_APP_ID}.desktop
            DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
    install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${GS_APP_ID}.metainfo.xml
            DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
    # the studio's own window icon (resources/icons), as the desktop's application icon
    install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/gaitstudio.svg
            DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
            RENAME ${GS_APP_ID}.svg)
endif()

# --- man pages, generated from each program's --help ------------------------------------------
# help2man when installed (packaging/setup.sh installs it), else a plain page from manpage.cmake.
# Not in sanitizer builds: those are never packaged, and running them at build time is slow.
find_program(GS_HELP2MAN help2man)
set(gs_manpages)
set(gs_cli_stamp)
if(NOT GS_SANITIZE AND NOT CMAKE_CROSSCOMPILING)
    set(gs_man_gaitstudio "desktop studio for the gaits of the hexapod robot Ragno")
    set(gs_man_gaitstudio-cli "simulate, evolve, identify and diagnose gaits of the hexapod Ragno")
    set(gs_man_gaitstudio-robotd "virtual Ragno robot behind the robot link protocol")
    foreach(program gaitstudio gaitstudio-cli gaitstudio-robotd)
        if(NOT TARGET ${program})
            continue()
        endif()
        set(page ${CMAKE_CURRENT_BINARY_DIR}/man/${program}.1.gz)
        add_custom_command(
            OUTPUT ${page}
            COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${program}> -DNAME=${program}
                    "-DSUMMARY=${gs_man_${program}}" -DVERSION=${PROJECT_VERSION}
                    -DHELP2MAN=${GS_HELP2MAN} -DOUT=${page}
                    -P ${CMAKE_CURRENT_SOURCE_DIR}/manpage.cmake
            DEPENDS ${program} ${CMAKE_CURRENT_SOURCE_DIR}/manpage.cmake
            COMMENT "Man page ${program}.1"
            VERBATIM)
        list(APPEND gs_manpages ${page})
    endforeach()
    # gaitstudio-cli: a page per subcommand (gaitstudio-cli-diagnose.1, ...) and the bash
    # completion, both generated from its CLI11 definition (packaging/cli_pages.cmake).
    if(TARGET gaitstudio-cli)
        set(gs_cli_pages ${CMAKE_CURRENT_BINARY_DIR}/man-cli)
        set(gs_completion ${CMAKE_CURRENT_BINARY_DIR}/completion/gaitstudio-cli)
        set(gs_cli_stamp ${CMAKE_CURRENT_BINARY_DIR}/cli_pages.stamp)
        add_custom_command(
            OUTPUT ${gs_cli_stamp} ${gs_completion}
            COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/completion
            COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:gaitstudio-cli>
                    -DVERSION=${PROJECT_VERSION} -DHELP2MAN=${GS_HELP2MAN} -DOUTDIR=${gs_cli_pages}
                    -DCOMPLETION=${gs_completion} -DMANPAGE=${CMAKE_CURRENT_SOURCE_DIR}/manpage.cmake
                    -DSTAMP=${gs_cli_stamp} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_pages.cmake
            DEPENDS gaitstudio-cli ${CMAKE_CURRENT_SOURCE_DIR}/manpage.cmake
                    ${CMAKE_CURRENT_SOURCE_DIR}/cli_pages.cmake
            COMMENT "Man pages of the gaitstudio-cli subcommands, bash completion"
            VERBATIM)
        install(DIRECTORY ${gs_cli_pages}/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man1
                FILES_MATCHING PATTERN "*.1.gz")
        install(FILES ${gs_completion}
                DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
    endif()
    add_custom_target(gs_manpages ALL DEPENDS ${gs_manpages} ${gs_cli_stamp})
    install(FILES ${gs_manpages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()

# --- CPack: the Debian package ----------------------------------------------------------------
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "gaitstudio")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_VENDOR "Gait Studio")
set(CPACK_PACKAGE_CONTACT "${GS_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
# Lines of at most 80 columns, as Debian wants; "." is an empty line between paragraphs.
string(CONCAT CPACK_PACKAGE_DESCRIPTION
    "Gait Studio is a desktop studio in which a roboticist designs, evolves,\n"
    "simulates and uploads gaits for the six-legged walking robot Ragno. It\n"
    "simulates the robot in ODE, evolves gaits with a self-adaptive\n"
    "population-level evolutionary algorithm, identifies the model from\n"
    "measurements and diagnoses which physical effect the model is missing.\n"
    ".\n"
    "The package holds the studio (gaitstudio), the command-line tool\n"
    "(gaitstudio-cli), the virtual robot (gaitstudio-robotd) and the bundled\n"
    "robot, gaits and example data.")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME "DEB-DEFAULT")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${GS_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_COMPRESSION_TYPE "xz")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# Linked libraries come from dpkg-shlibdeps; these are loaded at run time and not seen by it:
# Mesa's EGL and DRI drivers (the studio's OpenGL view, the headless EGL renderer) and Qt's
# SVG plugins (the window icon). Qt's xcb and offscreen platforms are in libqt6gui6.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libegl-mesa0, libgl1-mesa-dri")
if(GS_BUILD_GUI)
    string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", libqt6svg6")
endif()
include(CPack)
