# tables/ -> codegen/ -> generated/: regenerate whenever a table, the generator or a
# template changes. The generator rewrites only files whose bytes change, so an edit
# to one YAML file recompiles only what includes the affected header.
file(GLOB_RECURSE B720_TABLE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tables/*.yaml)
file(GLOB_RECURSE B720_CODEGEN_FILES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/codegen/b720gen/*.py
     ${PROJECT_SOURCE_DIR}/codegen/b720gen/templates/*.jinja)
# Generate once at configure time too, so the per-concern source lists below are complete
# even when a new table file was just added.
execute_process(COMMAND ${B720_PYTHON} -B -m b720gen --write --root ${PROJECT_SOURCE_DIR}
                WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/codegen
                RESULT_VARIABLE _b720_gen_rc OUTPUT_QUIET ERROR_VARIABLE _b720_gen_err)
if(NOT _b720_gen_rc EQUAL 0)
  message(FATAL_ERROR "b720gen failed; generated/ was left untouched:\n${_b720_gen_err}")
endif()
file(GLOB_RECURSE B720_GENERATED_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/generated/*)
file(GLOB B720_REGISTRY_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/generated/src/*/*_registry.cc)
file(GLOB B720_CHECK_POINT_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/generated/tests/*/*_check_points_test.cc)

set(B720_CODEGEN_STAMP ${PROJECT_BINARY_DIR}/codegen.stamp)
add_custom_command(
  OUTPUT ${B720_CODEGEN_STAMP}
  BYPRODUCTS ${B720_GENERATED_FILES} ${PROJECT_SOURCE_DIR}/docs/data-sheet.md
  COMMAND ${B720_PYTHON} -B -m b720gen --write --root ${PROJECT_SOURCE_DIR}
  COMMAND ${CMAKE_COMMAND} -E touch ${B720_CODEGEN_STAMP}
  DEPENDS ${B720_TABLE_FILES} ${B720_CODEGEN_FILES}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/codegen
  COMMENT "b720gen: tables/ -> generated/"
  VERBATIM)
add_custom_target(b720_codegen DEPENDS ${B720_CODEGEN_STAMP})

# The generated data layer: header-only typed functions plus the id registry for tools.
add_library(b720_tables STATIC ${PROJECT_SOURCE_DIR}/generated/src/registry.cc ${B720_REGISTRY_SOURCES})
add_dependencies(b720_tables b720_codegen)
target_include_directories(b720_tables PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/generated/include> $<INSTALL_INTERFACE:include>)
target_compile_features(b720_tables PUBLIC cxx_std_20)
