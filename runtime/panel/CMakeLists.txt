# SPDX-License-Identifier: MIT
# The browser panel: its page embedded in the binary, served by cpp-httplib (Debian
# libcpp-httplib-dev, a compiled library found with pkg-config).
file(GLOB B720_PANEL_PAGE CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/page/*)
set(B720_PANEL_ASSETS_CC ${CMAKE_CURRENT_BINARY_DIR}/panel_assets.cc)
add_custom_command(OUTPUT ${B720_PANEL_ASSETS_CC}
  COMMAND ${CMAKE_COMMAND} -DOUT=${B720_PANEL_ASSETS_CC} "-DFILES=${B720_PANEL_PAGE}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  DEPENDS ${B720_PANEL_PAGE} ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  COMMENT "Embedding the panel's page"
  VERBATIM)
b720_floor(panel
  SOURCES src/panel_server.cc ${B720_PANEL_ASSETS_CC}
  DEPENDS b720_realtime b720_output PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
