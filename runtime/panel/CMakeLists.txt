# SPDX-License-Identifier: MIT
# The browser panel: its page embedded in the binary, served by cpp-httplib (Debian
# libcpp-httplib-dev, a compiled library found with pkg-config). Every file under src/page/
# (subfolders too) is embedded and served at its path below it; a file type embed_assets.cmake
# has no Content-Type for stops the build.
file(GLOB_RECURSE B720_PANEL_PAGE CONFIGURE_DEPENDS LIST_DIRECTORIES false ${CMAKE_CURRENT_SOURCE_DIR}/src/page/*)
list(SORT B720_PANEL_PAGE)
set(B720_PANEL_ASSETS_CC ${CMAKE_CURRENT_BINARY_DIR}/panel_assets.cc)
add_custom_command(OUTPUT ${B720_PANEL_ASSETS_CC}
  COMMAND ${CMAKE_COMMAND} -DOUT=${B720_PANEL_ASSETS_CC} -DBASE=${CMAKE_CURRENT_SOURCE_DIR}/src/page "-DFILES=${B720_PANEL_PAGE}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  DEPENDS ${B720_PANEL_PAGE} ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  COMMENT "Embedding the panel's page"
  VERBATIM)
b720_floor(panel
  SOURCES src/panel_server.cc src/http_gate.cc src/host_check.cc src/page_config.cc ${B720_PANEL_ASSETS_CC}
  DEPENDS b720_realtime b720_output PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
