# SPDX-License-Identifier: MIT
# The runtime's floors, lowest first (docs/architecture.md). Each folder is one library with its
# own include directory, and sees only the floors it names: an include of a floor above, or of
# one it does not name, does not compile (tests/architecture/test_layers.py checks the same from
# the sources, and that the floors form no cycle).

# b720_floor(NAME [SOURCES src/x.cc ...] DEPENDS target ...): the library b720_NAME of the folder
# runtime/NAME/, its headers under include/b720/NAME/.
function(b720_floor name)
  cmake_parse_arguments(F "" "" "SOURCES;DEPENDS" ${ARGN})
  if(F_SOURCES)
    add_library(b720_${name} STATIC ${F_SOURCES})
    target_include_directories(b720_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
    target_link_libraries(b720_${name} PUBLIC ${F_DEPENDS})
  else()
    add_library(b720_${name} INTERFACE)
    target_include_directories(b720_${name} INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
    target_link_libraries(b720_${name} INTERFACE ${F_DEPENDS})
  endif()
endfunction()

# Packages the upper floors use, found here so that their imported targets are seen by every floor:
# threads (campaigns), nlohmann-json (Debian nlohmann-json3-dev: live commands and the panel's),
# cpp-httplib (Debian libcpp-httplib-dev, a compiled library found with pkg-config: the panel).
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

foreach(floor core state
              atmosphere aero engine aircraft fcs ground environment ils autopilot landing
              model analysis scenario run output validation campaign campaign_report realtime panel cli)
  add_subdirectory(${floor})
endforeach()
