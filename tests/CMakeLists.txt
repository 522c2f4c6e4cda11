# One GoogleTest executable per module, each registered with CTest test by test.

add_library(mmc_test_support support/hostile_datagrams.cpp support/private_network.cpp support/subprocess.cpp)
target_include_directories(mmc_test_support PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_test_support PUBLIC mmc_process)

# mmc_add_test_suite(name SOURCES... LIBS ... [CLOSED_LOOP filter] [LONG filter]): an executable
# `name` run by CTest. The tests a GoogleTest filter names get its label, and the sanitized run
# leaves both labels out (tools/bootstrap.sh), having run them in the normal build:
# * closed_loop: whole lab runs that assemble a goal, seconds each normally and minutes under the
#   sanitizers (the sanitized run keeps one of them by name);
# * long: searches and replays over many instances, whose code shorter tests also cover.
function(mmc_add_test_suite name)
  cmake_parse_arguments(ARG "" "CLOSED_LOOP;LONG" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  # Test files share helper names (kR, scene, ...) by design: one file, one compiler run.
  set_target_properties(${name} PROPERTIES UNITY_BUILD OFF)
  target_link_libraries(${name} PRIVATE mmc_test_support GTest::gtest_main GTest::gmock ${ARG_LIBS})
  # GCC 12 warns of out-of-bounds copies in std::string concatenations and inserts of short
  # literals once it inlines them (GCC bug 105651, and its kin), which it does with the
  # precompiled test header.
  target_compile_options(${name} PRIVATE "$<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds;-Wno-stringop-overflow;-Wno-stringop-overread>"
                         ${MMC_TEST_COMPILE_OPTIONS})
  target_compile_definitions(${name} PRIVATE
    MMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MMC_BINARY="$<TARGET_FILE:mmc>")
  add_dependencies(${name} mmc)
  set(labelled)
  foreach(label IN ITEMS closed_loop long)
    string(TOUPPER ${label} key)
    if(ARG_${key})
      gtest_discover_tests(${name} TEST_FILTER "${ARG_${key}}" DISCOVERY_TIMEOUT 60
                           PROPERTIES TIMEOUT 600 LABELS ${label})
      list(APPEND labelled ${ARG_${key}})
    endif()
  endforeach()
  if(labelled)
    list(JOIN labelled ":" others)
    gtest_discover_tests(${name} TEST_FILTER "-${others}" DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
  endif()
endfunction()

mmc_add_test_suite(mmc_core_tests
  SOURCES
    core/cube_test.cpp
    core/file_format_test.cpp
    core/geometry_test.cpp
    core/include_layers_test.cpp
    core/json_io_test.cpp
    core/motion_test.cpp
    core/multiset_test.cpp
    core/polyomino_test.cpp
    core/structures_test.cpp
  LIBS mmc_core nlohmann_json::nlohmann_json)

add_executable(lcm_probe lcm/lcm_probe.cpp)
target_link_libraries(lcm_probe PRIVATE mmc_lcm_bridge)
mmc_add_test_suite(mmc_lcm_tests
  SOURCES
    lcm/bridge_test.cpp
    lcm/message_auth_test.cpp
    lcm/rejections_test.cpp
    lcm/messages_test.cpp
    lcm/multiprocess_test.cpp
    lcm/node_loop_test.cpp
  LIBS mmc_lcm_bridge mmc_node)
target_compile_definitions(mmc_lcm_tests PRIVATE MMC_LCM_PROBE="$<TARGET_FILE:lcm_probe>")
add_dependencies(mmc_lcm_tests lcm_probe)

# The generated Python and Java types; needs .venv/ (tools/bootstrap.sh) and the jar.
set(MMC_PYTHON ${PROJECT_SOURCE_DIR}/.venv/bin/python CACHE FILEPATH "Python with tools/python/requirements.txt")
if(EXISTS ${MMC_PYTHON} AND MMC_LCM_TYPES_JAR)
  mmc_add_test_suite(mmc_bindings_tests SOURCES lcm/bindings_test.cpp LIBS mmc_lcm_types nlohmann_json::nlohmann_json)
  # lcm-spy's own classes, from the pip lcm package the README runs lcm-spy from.
  file(GLOB MMC_SPY_JAR ${PROJECT_SOURCE_DIR}/.venv/lib/python3*/site-packages/share/java/lcm.jar)
  target_compile_definitions(mmc_bindings_tests PRIVATE MMC_PYTHON="${MMC_PYTHON}"
                             MMC_LCM_PYTHON_DIR="${MMC_LCM_PYTHON_DIR}" MMC_LCM_TYPES_JAR="${MMC_LCM_TYPES_JAR}"
                             MMC_JAR_PROGRAM="${Java_JAR_EXECUTABLE}" MMC_JAVA_PROGRAM="${Java_JAVA_EXECUTABLE}"
                             MMC_SPY_JAR="${MMC_SPY_JAR}")
  add_dependencies(mmc_bindings_tests mmc_lcm_python mmc_lcm_java)
else()
  message(WARNING "The Python and Java binding tests are not built: run tools/bootstrap.sh build (it makes .venv/), "
                  "and install default-jdk-headless and liblcm-java")
endif()

mmc_add_test_suite(mmc_sim_tests
  SOURCES
    sim/camera_frame_test.cpp
    sim/camera_model_test.cpp
    sim/cube_traces_test.cpp
    sim/magnets_test.cpp
    sim/neighbor_grid_test.cpp
    sim/physics_test.cpp
    sim/picture_test.cpp
    sim/render_command_test.cpp
    sim/snapshot_test.cpp
    sim/table_friction_test.cpp
    sim/tag_render_test.cpp
    sim/video_test.cpp
  LIBS mmc_sim mmc_sim_render mmc_vision nlohmann_json::nlohmann_json apriltag::apriltag-utils)  # -utils: image_u8_destroy

mmc_add_test_suite(mmc_planner_tests
  SOURCES
    planner/experiment_runner_test.cpp
    planner/experiment_suites_test.cpp
    planner/fork_join_test.cpp
    planner/global_planner_test.cpp
    planner/exhaustive_search_test.cpp
    planner/instance_features_test.cpp
    planner/instance_generators_test.cpp
    planner/join_checks_test.cpp
    planner/join_departure_test.cpp
    planner/local_bound_test.cpp
    planner/local_search_test.cpp
    planner/local_planner_test.cpp
    planner/plan_json_test.cpp
    planner/plan_robustness_test.cpp
    planner/portable_random_test.cpp
    planner/results_file_test.cpp
    planner/shape_library_test.cpp
    planner/start_perturbation_test.cpp
    planner/tcsa_graph_test.cpp
    planner/thread_cpu_clock_test.cpp
    planner/two_cuts_test.cpp
  LIBS mmc_planner nlohmann_json::nlohmann_json
  LONG "LocalBound.IsNeverAboveTheExhaustiveOptimumOfCost:GlobalPlanner.APlanIsWhatItsMotionsDoFromItsStartInOneWorld:LocalSearch.GivesTheSamePlanOnOneThreadAndOnMany")

mmc_add_test_suite(mmc_tools_tests
  SOURCES
    tools/arg_parser_test.cpp
    tools/calibration_test.cpp
    tools/chart_canvas_test.cpp
    tools/check_command_test.cpp
    tools/command_table_test.cpp
    tools/timeline_test.cpp
    tools/describe_test.cpp
    tools/experiment_command_test.cpp
    tools/plan_commands_test.cpp
    tools/planner_commands_test.cpp
    tools/progress_line_test.cpp
    tools/report_test.cpp
    tools/schema_validation_test.cpp
    tools/simulate_test.cpp
    tools/study_test.cpp
  LIBS mmc_calibration mmc_check mmc_cli mmc_command_table mmc_core mmc_report mmc_study nlohmann_json::nlohmann_json ${OpenCV_LIBS})

mmc_add_test_suite(mmc_coil_driver_tests
  SOURCES
    coil_driver/calibration_test.cpp
    coil_driver/coil_cli_test.cpp
    coil_driver/coil_config_test.cpp
    coil_driver/coil_controller_test.cpp
    coil_driver/coil_node_test.cpp
    coil_driver/current_limits_test.cpp
    coil_driver/field_command_test.cpp
    coil_driver/field_model_test.cpp
    coil_driver/firmware_emulator_test.cpp
    coil_driver/firmware_link_test.cpp
    coil_driver/protocol_test.cpp
  LIBS mmc_coil_driver mmc_lcm_bridge nlohmann_json::nlohmann_json)

# Synthetic frames of a known lab, for the vision tests and benchmark.
add_library(mmc_synthetic_lab support/synthetic_lab.cpp)
target_include_directories(mmc_synthetic_lab PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_synthetic_lab PUBLIC mmc_sim_render mmc_vision)

mmc_add_test_suite(mmc_vision_tests
  SOURCES
    vision/cube_poses_test.cpp
    vision/cube_tracker_test.cpp
    vision/frame_source_test.cpp
    vision/image_file_test.cpp
    vision/table_calibration_test.cpp
    vision/tag_detector_test.cpp
    vision/vision_json_test.cpp
    vision/vision_pipeline_test.cpp
    vision/vision_rerun_test.cpp
    vision/vision_tools_test.cpp
  LIBS mmc_rerun mmc_synthetic_lab mmc_vision_bridge)

# The lab: the sim node, mmcd end to end, LCM logs, the lab configuration.
mmc_add_test_suite(mmc_lab_tests
  SOURCES
    lab/camera_errors_test.cpp
    lab/field_playout_test.cpp
    lab/goal_test.cpp
    lab/hil_test.cpp
    lab/hostile_bus_test.cpp
    lab/join_guard_test.cpp
    lab/lab_bundle_test.cpp
    lab/lab_clock_test.cpp
    lab/lab_config_test.cpp
    lab/lcm_log_test.cpp
    lab/live_view_test.cpp
    lab/mmcd_test.cpp
    lab/plan_executor_test.cpp
    lab/planner_rerun_test.cpp
    lab/reader_fuzz_test.cpp
    lab/run_key_test.cpp
    lab/simulated_table_test.cpp
    lab/sim_node_test.cpp
    lab/table_field_test.cpp
    lab/test_lab.cpp
    lab/tracked_state_test.cpp
    lab/vision_node_test.cpp
  LIBS mmc_calibration mmc_daemon mmc_hil mmc_lcm_log mmc_live_view mmc_rerun mmc_sim_node mmc_vision_node nlohmann_json::nlohmann_json
       PkgConfig::HTTPLIB
  CLOSED_LOOP "LiveView.ThePageShows*:Mmcd.ACoilDriverKilled*:Mmcd.AJoin*:Mmcd.ARecorderKilled*:Mmcd.StructuresInNoAssembly*:Mmcd.ARecordedCalibration*:HilRun.*")
target_compile_definitions(mmc_lab_tests PRIVATE MMC_MMCD="$<TARGET_FILE:mmcd>"
                           MMC_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(mmc_lab_tests mmcd)

if(MMC_BUILD_BENCHMARKS)
  add_executable(mmc_vision_bench bench/vision_bench.cpp)
  target_link_libraries(mmc_vision_bench PRIVATE mmc_synthetic_lab)
endif()

# A lab's own program against an installed tree (not under the sanitizers: the consumer is a
# plain build).
if(NOT MMC_SANITIZE)
  add_test(NAME Install.ALabsOwnProgramBuildsAgainstAnInstalledTree
           COMMAND ${PROJECT_SOURCE_DIR}/tests/install/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(Install.ALabsOwnProgramBuildsAgainstAnInstalledTree PROPERTIES TIMEOUT 300)
endif()

# A suite as a SLURM job array on a real single-node cluster, one task killed and resubmitted
# (needs root, slurm-wlm and munge; skipped without root).
add_test(NAME Slurm.AJobArrayWithAKilledTaskMergesToTheSingleMachineRun
         COMMAND ${PROJECT_SOURCE_DIR}/tests/slurm/job_array_test.sh $<TARGET_FILE:mmc> ${PROJECT_SOURCE_DIR})
set_tests_properties(Slurm.AJobArrayWithAKilledTaskMergesToTheSingleMachineRun
                     PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 600)
