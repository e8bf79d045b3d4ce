# SPDX-License-Identifier: MIT
# `cmake --install` (issue 25): the b720 command, the model library (b720::model and the floors
# it links: the physics, state, core and the generated tables) with their headers and a package
# config, so `find_package(b720)` and `target_link_libraries(app b720::model)` work; the Python
# package (python/CMakeLists.txt); the scenarios and docs. `cpack -G DEB` packs the same tree.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS b720 RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

set(B720_MODEL_FLOORS core state atmosphere aero engine aircraft fcs ground environment model)
set(_b720_export b720_tables)
foreach(floor ${B720_MODEL_FLOORS})
  list(APPEND _b720_export b720_${floor})
  set_target_properties(b720_${floor} PROPERTIES EXPORT_NAME ${floor})  # b720::model, b720::core...
  install(DIRECTORY runtime/${floor}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
endforeach()
set_target_properties(b720_tables PROPERTIES EXPORT_NAME tables)
install(TARGETS ${_b720_export} EXPORT b720Targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(DIRECTORY generated/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
set(B720_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/b720)
install(EXPORT b720Targets NAMESPACE b720:: DESTINATION ${B720_CMAKE_DIR} COMPONENT dev)
file(WRITE ${PROJECT_BINARY_DIR}/b720Config.cmake.in
     "@PACKAGE_INIT@\ninclude(\"\${CMAKE_CURRENT_LIST_DIR}/b720Targets.cmake\")\ncheck_required_components(b720)\n")
configure_package_config_file(${PROJECT_BINARY_DIR}/b720Config.cmake.in ${PROJECT_BINARY_DIR}/b720Config.cmake
                              INSTALL_DESTINATION ${B720_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/b720ConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/b720Config.cmake ${PROJECT_BINARY_DIR}/b720ConfigVersion.cmake DESTINATION ${B720_CMAKE_DIR}
        COMPONENT dev)

# Scenarios and docs: share/b720/scenarios keeps the campaigns' relative scenario paths.
install(DIRECTORY scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/b720 COMPONENT runtime)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)

# The Debian package (cpack -G DEB in build/): everything above, dependencies from dpkg-shlibdeps.
set(CPACK_PACKAGE_NAME b720)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "b720 maintainers <b720@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Boeing 720B nonlinear simulation and autopilot: the b720 command, its Python module, the model library")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-numpy")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_GENERATOR DEB)
include(CPack)
