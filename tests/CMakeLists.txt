# SPDX-License-Identifier: MIT
include(GoogleTest)

# Generated check points (expected values from the Python reference evaluator).
add_executable(check_points_test ${B720_CHECK_POINT_SOURCES})
target_link_libraries(check_points_test PRIVATE b720_tables GTest::gtest_main)
gtest_discover_tests(check_points_test DISCOVERY_MODE PRE_TEST)

# Hand-typed report values, hand computations and linkage products.
add_executable(tables_test
  tables/report_tables_test.cc
  tables/report_formulas_test.cc
  tables/atmosphere_pressure_test.cc
  tables/linkages_test.cc
  tables/interpolation_test.cc
  tables/zero_increment_test.cc)
target_link_libraries(tables_test PRIVATE b720_tables GTest::gtest_main)
gtest_discover_tests(tables_test DISCOVERY_MODE PRE_TEST)

add_executable(cli_test cli/coeff_command_test.cc cli/terminal_text_test.cc)
target_link_libraries(cli_test PRIVATE b720_cli GTest::gtest_main)
gtest_discover_tests(cli_test DISCOVERY_MODE PRE_TEST)

# The committed generated/ must be exactly what the generator makes from tables/.
add_test(NAME codegen_check
         COMMAND ${B720_PYTHON} -B -m b720gen --check --werror --root ${PROJECT_SOURCE_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/codegen)
# Generator unit tests and the bad-input corpus.
add_test(NAME codegen_pytest
         COMMAND ${B720_PYTHON} -B -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/codegen/tests
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/codegen)
# A position located on one axis handed to a table on another must not compile.
add_test(NAME typed_axis_positions
         COMMAND ${CMAKE_COMMAND} -E env B720_CXX=${CMAKE_CXX_COMPILER}
                 ${B720_PYTHON} -B -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/tables/test_typed_positions.py)

# Adding a term to a build-up changes the flying with no C++ edit: a copy of tables/ with one
# more lift term is generated into the build tree and the unchanged coefficients.cc compiled
# against it (the rest of the model links from b720_output as built).
set(B720_EDIT_ROOT ${PROJECT_BINARY_DIR}/buildup_edit)
file(GLOB_RECURSE B720_EDIT_DEPS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tables/*.yaml ${PROJECT_SOURCE_DIR}/codegen/b720gen/*)
add_custom_command(OUTPUT ${B720_EDIT_ROOT}/generated/include/b720/tables/aero/lift.h
  COMMAND ${B720_PYTHON} -B ${PROJECT_SOURCE_DIR}/tests/tables/add_lift_term.py ${PROJECT_SOURCE_DIR} ${B720_EDIT_ROOT}
  DEPENDS ${B720_EDIT_DEPS} ${PROJECT_SOURCE_DIR}/tests/tables/add_lift_term.py
  COMMENT "Generating tables/ with one more lift term (build-up edit test)")
# The per-derivative code (the sources of the floors the derivative evaluates: atmosphere, aero,
# engine, fcs, model) is compiled again against the edited headers, as one unity TU; its objects
# define every symbol of those floors, so the linker takes nothing from their libraries.
set(B720_MODEL_SOURCES)
foreach(floor atmosphere aero engine fcs model)
  get_target_property(_srcs b720_${floor} SOURCES)
  get_target_property(_dir b720_${floor} SOURCE_DIR)
  list(TRANSFORM _srcs PREPEND ${_dir}/)
  list(APPEND B720_MODEL_SOURCES ${_srcs})
endforeach()
add_executable(buildup_edit_trim tables/buildup_edit_trim.cc ${B720_MODEL_SOURCES}
               ${B720_EDIT_ROOT}/generated/include/b720/tables/aero/lift.h)
set_target_properties(buildup_edit_trim PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
target_include_directories(buildup_edit_trim BEFORE PRIVATE ${B720_EDIT_ROOT}/generated/include)
target_link_libraries(buildup_edit_trim PRIVATE b720_output)
add_test(NAME buildup_edit_changes_trim
         COMMAND ${B720_PYTHON} -B ${PROJECT_SOURCE_DIR}/tests/tables/test_buildup_edit.py $<TARGET_FILE:b720>
                 $<TARGET_FILE:buildup_edit_trim> ${B720_EDIT_ROOT} ${PROJECT_SOURCE_DIR})
# The YAML edit loop: one cl_basic value edited (as YAML data) in a copy of tables/ recompiles only
# the b720 objects that read lift's tables, and one flare.yaml constant only the flare's registry
# and the two autopilot files that fly it, as the built objects' dependency files say.
add_test(NAME yaml_edit_recompiles
         COMMAND ${B720_PYTHON} -B ${PROJECT_SOURCE_DIR}/tests/tables/test_edit_rebuild.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
# add_lift_term.py edits lift.yaml by its structure: a reformatted (YAML round-tripped) lift.yaml
# takes the same edit.
add_test(NAME buildup_edit_any_format
         COMMAND ${B720_PYTHON} -B -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/tables/test_add_lift_term.py)
# One source of truth: every generated name is read (or documentation_only), and no number in
# runtime/ re-types a YAML datum (tests/tables/test_one_source.py).
add_test(NAME one_source
         COMMAND ${B720_PYTHON} -B -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/tables/test_one_source.py)

# Hostile scenarios through the real binary: exact located errors, no output created or altered.
add_test(NAME bad_input_scenarios
         COMMAND ${B720_PYTHON} -B -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/bad_input)
set_tests_properties(bad_input_scenarios PROPERTIES ENVIRONMENT "B720_BIN=$<TARGET_FILE:b720>")

# Every subcommand's exit status through the binary: data checks of trims, usage errors, escaping.
add_test(NAME cli_exit_status
         COMMAND ${B720_PYTHON} -B -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/cli/test_exit_status.py)
set_tests_properties(cli_exit_status PROPERTIES ENVIRONMENT "B720_BIN=$<TARGET_FILE:b720>")
# b720 validate: every band's row, reproducible, the approach L/D the trim's, docs/validation.md
# current (tests/validation/test_validate.py).
add_test(NAME validate_table
         COMMAND ${B720_PYTHON} -B -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/validation)
set_tests_properties(validate_table PROPERTIES ENVIRONMENT "B720_BIN=$<TARGET_FILE:b720>")
# The model inside every published band (issue 22): fails on any row outside its band that is not
# a KNOWN disagreement of the report's printed data, and on a KNOWN row that passes.
add_test(NAME validate_check COMMAND $<TARGET_FILE:b720> validate --check)
# The README's quick-start example output is what the default approach prints.
add_test(NAME readme_quickstart
         COMMAND ${B720_PYTHON} -B -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/cli/test_readme_quickstart.py)
set_tests_properties(readme_quickstart PROPERTIES ENVIRONMENT "B720_BIN=$<TARGET_FILE:b720>")

# The run plotter and the autopilot-matrix table on synthetic runs (tools/plot_run.py,
# tools/autopilot_matrix.py). The plot tests skip without python3-matplotlib, which
# tools/install_deps.sh installs.
add_test(NAME tools_pytest
         COMMAND ${CMAKE_COMMAND} -E env B720=$<TARGET_FILE:b720>
                 ${B720_PYTHON} -B -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/tools)

add_test(NAME cli_coeff_runs COMMAND b720 coeff cl_basic alpha=4 flap=30)
set_tests_properties(cli_coeff_runs PROPERTIES PASS_REGULAR_EXPRESSION "^cl_basic = 0.93 \\[1\\]")
add_test(NAME cli_data_runs COMMAND b720 data)
set_tests_properties(cli_data_runs PROPERTIES PASS_REGULAR_EXPRESSION "estimated")

# Flight-dynamics runtime: rigid-body core, physics checks, trim, scenarios, goldens.
add_executable(runtime_test
  runtime/eom/rigid_body_test.cc
  runtime/eom/physics_test.cc
  runtime/eom/sensor_outputs_test.cc
  runtime/eom/kinematics_memo_test.cc
  runtime/eom/sincos_test.cc
  runtime/eom/atan2_test.cc
  runtime/aero/configuration_terms_test.cc
  runtime/sim/trim_test.cc
  runtime/sim/stall_test.cc
  runtime/sim/envelope_test.cc
  runtime/sim/margins_test.cc
  runtime/sim/scenario_test.cc
  runtime/sim/events_test.cc
  runtime/sim/json_test.cc
  runtime/sim/csv_row_test.cc
  runtime/sim/row_outputs_test.cc
  runtime/sim/float_mode_test.cc
  runtime/fcs/flight_controls_test.cc
  runtime/aircraft/mass_properties_test.cc
  runtime/sim/weather_run_test.cc
  runtime/sim/error_models_test.cc
  runtime/sim/rollout_test.cc
  runtime/ils/runway_terms_test.cc)
target_link_libraries(runtime_test PRIVATE b720_output GTest::gtest_main)
target_compile_definitions(runtime_test PRIVATE B720_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(runtime_test DISCOVERY_MODE PRE_TEST)

# The core floor's helpers (UTF-8, numbers, bounded reads, stop signals, the angle wrap) and the wind's one
# conversion: their own process, since a raised stop signal stays requested for the process.
add_executable(core_test runtime/core/core_helpers_test.cc runtime/core/wrap_deg_test.cc)
target_link_libraries(core_test PRIVATE b720_environment b720_core GTest::gtest_main)
gtest_discover_tests(core_test DISCOVERY_MODE PRE_TEST)

# The crew without flying: the event scheduler, the scenario pilot, the rollout crew and the
# actions driven from hand-built events and synthetic state sequences (no trim, no integration),
# and the speed hold's gust filter.
add_executable(crew_test
  runtime/run/event_scheduler_test.cc
  runtime/run/scenario_pilot_test.cc
  runtime/run/rollout_crew_test.cc
  runtime/run/actions_test.cc
  runtime/run/pilot_speed_filter_test.cc)
target_link_libraries(crew_test PRIVATE b720_run GTest::gtest_main)
gtest_discover_tests(crew_test DISCOVERY_MODE PRE_TEST)

# Mean wind field (shear, microburst) and discrete 1-cosine gusts.
add_executable(wind_test runtime/environment/wind_field_test.cc runtime/environment/gust_test.cc)
target_link_libraries(wind_test PRIVATE b720_model GTest::gtest_main)
gtest_discover_tests(wind_test DISCOVERY_MODE PRE_TEST)
# Landing-gear ground reactions: statics, damping, friction, moments, drops onto the gear; the oleo leg.
add_executable(ground_test runtime/ground/gear_test.cc runtime/ground/oleo_test.cc)
target_link_libraries(ground_test PRIVATE b720_model GTest::gtest_main)
gtest_discover_tests(ground_test DISCOVERY_MODE PRE_TEST)

add_executable(golden_test golden/golden_test.cc)
target_link_libraries(golden_test PRIVATE b720_output GTest::gtest_main)
target_compile_definitions(golden_test PRIVATE B720_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
                                               B720_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
gtest_discover_tests(golden_test DISCOVERY_MODE PRE_TEST)

# Regenerate tests/golden/*.csv after a deliberate change; commit them with the reason.
add_custom_target(update_goldens
  COMMAND ${CMAKE_COMMAND} -E env B720_UPDATE_GOLDENS=1 $<TARGET_FILE:golden_test> --gtest_filter=Cases/GoldenTest.*
  DEPENDS golden_test
  COMMENT "Rewriting tests/golden/*.csv"
  VERBATIM)

# The FlightGear link: FDM and controls packets byte for byte, over loopback UDP, and the
# geodesy that places the run at its site (checked against Vincenty's direct solution).
add_executable(realtime_test
  runtime/realtime/fdm_packet_test.cc
  runtime/realtime/ctrls_packet_test.cc
  runtime/realtime/geodetic_test.cc
  runtime/realtime/udp_test.cc
  runtime/realtime/session_test.cc)
target_link_libraries(realtime_test PRIVATE b720_realtime b720_realtime GTest::gtest_main)
target_compile_definitions(realtime_test PRIVATE B720_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
gtest_discover_tests(realtime_test TEST_PREFIX "realtime." DISCOVERY_MODE PRE_TEST)  # ctest -R realtime

# Environment: Dryden turbulence statistics, spectra, laws and determinism.
add_executable(environment_test runtime/environment/turbulence_test.cc runtime/environment/turbulence_exact_test.cc)
set_source_files_properties(runtime/environment/turbulence_exact_test.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_link_libraries(environment_test PRIVATE b720_model GTest::gtest_main)
gtest_discover_tests(environment_test DISCOVERY_MODE PRE_TEST)

# Autopilot: mode logic, and closed-loop flying of tests/closed_loop/*.yaml and the default approach.
add_executable(autopilot_test runtime/autopilot/mode_logic_test.cc runtime/autopilot/approach_guard_test.cc runtime/autopilot/landing_monitor_test.cc runtime/autopilot/flare_law_test.cc runtime/autopilot/glideslope_damper_test.cc runtime/autopilot/align_test.cc runtime/autopilot/localizer_blend_test.cc runtime/autopilot/thrust_pitch_test.cc closed_loop/closed_loop_test.cc)
target_link_libraries(autopilot_test PRIVATE b720_output GTest::gtest_main)
target_compile_definitions(autopilot_test PRIVATE B720_CLOSED_LOOP_DIR="${PROJECT_SOURCE_DIR}/tests/closed_loop"
                                                  B720_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
gtest_discover_tests(autopilot_test DISCOVERY_MODE PRE_TEST)

# Campaigns: Philox draws, dispersion statistics, loading, runs on threads, summary statistics;
# and through the binary: the same bytes at -j 1, -j 2 and on two MPI ranks, --run I, interrupts.
add_executable(campaign_test
  runtime/campaign/philox_test.cc
  runtime/campaign/dispersion_test.cc
  runtime/campaign/statistics_test.cc
  runtime/campaign/tails_test.cc
  runtime/campaign/campaign_test.cc
  runtime/campaign/run_metrics_test.cc
  runtime/campaign/wind_limits_test.cc
  runtime/campaign/rollout_metrics_test.cc)
target_link_libraries(campaign_test PRIVATE b720_campaign GTest::gtest_main)
target_compile_definitions(campaign_test PRIVATE B720_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
gtest_discover_tests(campaign_test DISCOVERY_MODE PRE_TEST)
add_executable(campaign_report_test runtime/campaign_report/campaign_report_test.cc)
target_link_libraries(campaign_report_test PRIVATE b720_campaign_report GTest::gtest_main)
gtest_discover_tests(campaign_report_test DISCOVERY_MODE PRE_TEST)
find_program(B720_MPIRUN NAMES mpirun)
add_test(NAME campaign_cli
         COMMAND ${B720_PYTHON} -B -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/campaign)
set_tests_properties(campaign_cli PROPERTIES
  ENVIRONMENT "B720_BIN=$<TARGET_FILE:b720>;B720_MPI=$<BOOL:${B720_MPI}>;B720_MPIRUN=${B720_MPIRUN}" TIMEOUT 600)

# tools/slurm/campaign.sbatch through a one-node Slurm started by the test (root, slurm-wlm and
# munge; skipped otherwise): the ranks srun starts give forty.yaml's bytes at -j 1.
if(B720_MPI)
  add_test(NAME campaign_slurm
           COMMAND bash -c "rm -rf \"$0\" && \"$1\" campaign \"$2\" -o \"$0\" -j 1 -q >/dev/null && bash \"$3\" \"$1\" \"$2\" \"$0\""
                   ${CMAKE_CURRENT_BINARY_DIR}/campaign_slurm_reference $<TARGET_FILE:b720> ${PROJECT_SOURCE_DIR}/tests/campaign/forty.yaml
                   ${PROJECT_SOURCE_DIR}/tests/campaign/test_slurm.sh)
  set_tests_properties(campaign_slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400)
endif()

# b720 fly through the binary on the loopback: FDM packets, controls in, the panel's API, and
# the panel itself in headless Chromium (skipped without chromium, which install_deps installs).
# Two tests, so that ctest -j2 runs them side by side (one took 108 s, the suite's longest): the
# flights and the API (realtime_fly), the page and the panel's attacks (realtime_panel).
set(B720_REALTIME ${PROJECT_SOURCE_DIR}/tests/realtime)
add_test(NAME realtime_fly
         COMMAND ${B720_PYTHON} -B -m pytest -q -p no:cacheprovider ${B720_REALTIME}/test_fly.py ${B720_REALTIME}/test_controls_nul.py
                 ${B720_REALTIME}/test_panel_security.py)
add_test(NAME realtime_panel
         COMMAND ${B720_PYTHON} -B -m pytest -q -p no:cacheprovider ${B720_REALTIME}/test_panel_dom.py ${B720_REALTIME}/test_panel_keys.py
                 ${B720_REALTIME}/test_panel_live.py ${B720_REALTIME}/test_panel_cross_origin.py)
set_tests_properties(realtime_fly realtime_panel PROPERTIES ENVIRONMENT "B720_BIN=$<TARGET_FILE:b720>" TIMEOUT 300)

# The off-nominal matrix: the default approach with one condition changed per case, judged.
add_executable(offnominal_test offnominal/offnominal_test.cc offnominal/captures_test.cc)
target_link_libraries(offnominal_test PRIVATE b720_output GTest::gtest_main)
target_compile_definitions(offnominal_test PRIVATE B720_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
gtest_discover_tests(offnominal_test DISCOVERY_MODE PRE_TEST)
# docs/autopilot.md's matrix table, from the matrix's own summaries (cmake --build build --target matrix).
add_custom_target(matrix
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${PROJECT_BINARY_DIR}/matrix
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/matrix
  COMMAND ${CMAKE_COMMAND} -E env B720_MATRIX_OUT=${PROJECT_BINARY_DIR}/matrix $<TARGET_FILE:offnominal_test> --gtest_filter=Cases/*:MatrixDocs.*
  COMMAND ${B720_PYTHON} ${PROJECT_SOURCE_DIR}/tools/autopilot_matrix.py ${PROJECT_BINARY_DIR}/matrix
          --cases ${PROJECT_BINARY_DIR}/matrix/cases.yaml --write-into ${PROJECT_SOURCE_DIR}/docs/autopilot.md
  DEPENDS offnominal_test
  COMMENT "Flying the off-nominal matrix and writing its table into docs/autopilot.md"
  VERBATIM)

# Benchmarks: cmake --build build --target bench runs them all; docs/performance.md. Built with
# everything else so that ctest can check its stdout stays machine-readable (one quick lookup).
find_package(benchmark REQUIRED)
add_executable(b720_bench bench/bench_main.cc)
target_link_libraries(b720_bench PRIVATE b720_output b720_campaign b720_realtime benchmark::benchmark yaml-cpp)
target_compile_definitions(b720_bench PRIVATE B720_TABLES_DIR="${PROJECT_SOURCE_DIR}/tables"
                                              B720_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
                                              B720_BENCH_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}")
# b720_step_instructions: the bounded work callgrind counts (issue 27), printed after the times.
add_executable(b720_step_instructions bench/step_instructions.cc)
target_link_libraries(b720_step_instructions PRIVATE b720_campaign)
target_compile_definitions(b720_step_instructions PRIVATE B720_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
add_custom_target(bench COMMAND $<TARGET_FILE:b720_bench>
                  COMMAND ${B720_PYTHON} -B ${PROJECT_SOURCE_DIR}/tests/bench/callgrind_steps.py $<TARGET_FILE:b720_step_instructions>
                  DEPENDS b720_bench b720_step_instructions USES_TERMINAL)
add_test(NAME bench_machine_readable_stdout
         COMMAND ${B720_PYTHON} -B ${PROJECT_SOURCE_DIR}/tests/bench/check_machine_readable.py $<TARGET_FILE:b720_bench>)
set_tests_properties(bench_machine_readable_stdout PROPERTIES TIMEOUT 30)

# Heap allocations per step (its own executable: it replaces the global operator new, which
# the sanitizer builds leave to ASan, so it runs in the normal build only).
if(NOT B720_SANITIZE)
  add_executable(allocation_test runtime/sim/allocation_test.cc)
  target_link_libraries(allocation_test PRIVATE b720_output b720_campaign GTest::gtest_main)
  target_compile_definitions(allocation_test PRIVATE B720_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
  gtest_discover_tests(allocation_test DISCOVERY_MODE PRE_TEST)
endif()

# The runtime's floors: every include looks down, the floors form no cycle, docs/architecture.md
# lists them as the build does; and the check fails on an upward include (tests/architecture/).
add_test(NAME architecture_layers
         COMMAND ${B720_PYTHON} -B -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/architecture/test_layers.py
                 ${PROJECT_SOURCE_DIR}/tests/architecture/test_file_sizes.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/architecture)

# The Python module against the command, value for value (tests/python; python/).
if(TARGET _b720)
  add_test(NAME python_module
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python B720_BIN=$<TARGET_FILE:b720>
                   ${B720_PYTHON} -B -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
endif()

# cmake --install with find_package(b720) from a consumer, and the .deb unpacked and flown
# (tests/install; cmake/install.cmake).
if(TARGET _b720)
  add_test(NAME install_package
           COMMAND ${CMAKE_COMMAND} -E env B720_BUILD_DIR=${PROJECT_BINARY_DIR} B720_BIN=$<TARGET_FILE:b720>
                   ${B720_PYTHON} -B -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/install)
endif()
