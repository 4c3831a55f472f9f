# Install layout (FHS under CMAKE_INSTALL_PREFIX) and the Debian package.
include(GNUInstallDirs)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rollerrig
        PATTERN "icons" EXCLUDE)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/rollerrig.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/rollerrig-mime.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME rollerrig.xml)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/rollerrig.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
foreach(size 16 32 48 64 128 256)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/rollerrig-${size}.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps
          RENAME rollerrig.png)
endforeach()
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/rollerrig-cli.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} OPTIONAL)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME rollerrig-workbench)
set(CPACK_PACKAGE_VENDOR "Roller Rig Workbench developers")
set(CPACK_PACKAGE_CONTACT "Roller Rig Workbench developers <rollerrig@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_INSTALL_DIRECTORY rollerrig)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # Depends: computed from the binaries by dpkg-shlibdeps
# Runtime pieces that no binary links to: the Qt platform plugins and Mesa's GL drivers.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins, libgl1-mesa-dri, fonts-dejavu-core, shared-mime-info, desktop-file-utils")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "Workbench for the lateral dynamics of a freight truck on a roller rig
 Linear and nonlinear 3-degree-of-freedom models (lateral displacement, yaw, warp) of the
 1/5-scale three-piece freight truck on the Virginia Tech roller rig (thesis, 1989):
 eigen-analysis, root loci, critical speeds, time histories, a 3D view and a CLI.")
include(CPack)
