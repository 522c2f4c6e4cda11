# tools: thin executables that parse, wire and run. Only tools (and integration tests) know LCM.

add_library(mmc_cli cli/arg_parser.cpp cli/progress_line.cpp)
target_include_directories(mmc_cli PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_cli PUBLIC mmc_core)

# Conversions between LCM messages and core types: the one place that knows both.
add_library(mmc_lcm_bridge lcm_bridge/convert.cpp lcm_bridge/message_auth.cpp)
target_include_directories(mmc_lcm_bridge PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_lcm_bridge PUBLIC mmc_core mmc_lcm_types PRIVATE PkgConfig::SODIUM)

# Child processes with RAII and private network namespaces: mmcd and the integration tests.
add_library(mmc_process process/child_process.cpp process/private_network.cpp)
target_include_directories(mmc_process PUBLIC ${MMC_SOURCE_ROOT})

# The event loop, heartbeat and stop-signal handling shared by every LCM node.
add_library(mmc_node node/node_bus.cpp node/node_loop.cpp node/stop_signal.cpp)
target_include_directories(mmc_node PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_node PUBLIC mmc_lcm_types)

# The coil driver LCM node: the library's controller and backends wired to MMC_* channels.
add_library(mmc_coil_node coil_node/coil_messages.cpp coil_node/coil_node.cpp)
target_include_directories(mmc_coil_node PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_coil_node PUBLIC mmc_coil_driver mmc_lcm_bridge mmc_node)

# Vision messages: camera frames, tag detections and tracked states.
add_library(mmc_vision_bridge lcm_bridge/vision_convert.cpp)
target_include_directories(mmc_vision_bridge PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_vision_bridge PUBLIC mmc_lcm_bridge mmc_vision)

# The vision node: AprilTag tracking from camera frames to MMC_TAGS and MMC_STATE.
add_library(mmc_vision_node vision_node/vision_node.cpp)
target_include_directories(mmc_vision_node PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_vision_node PUBLIC mmc_vision_bridge mmc_node)

# The lab configuration (mmcd and the sim node) and the lab clock.
add_library(mmc_lab lab/lab_config.cpp)
target_include_directories(mmc_lab PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_lab PUBLIC mmc_coil_driver mmc_lcm_bridge mmc_planner mmc_sim mmc_vision)

# The simulated table as an LCM node: field in, truth and camera frames out.
add_library(mmc_sim_node sim_node/camera_errors.cpp sim_node/camera_feed.cpp sim_node/field_playout.cpp sim_node/sim_node.cpp
            sim_node/simulated_table.cpp sim_node/table_camera.cpp sim_node/table_field.cpp)
target_include_directories(mmc_sim_node PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_sim_node PUBLIC mmc_lab mmc_vision_bridge mmc_node Threads::Threads)

# LCM event logs: record, replay, summarise (mmc record / replay / log-summary).
add_library(mmc_lcm_log lcm_log/event_log.cpp lcm_log/log_summary.cpp lcm_log/recorder.cpp lcm_log/replayer.cpp)
target_include_directories(mmc_lcm_log PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_lcm_log PUBLIC mmc_lcm_bridge)

# The lab control daemon: supervision of the nodes, planning and executing goals.
add_library(mmc_daemon mmcd/daemon.cpp mmcd/goal.cpp mmcd/join_guard.cpp mmcd/node_supervisor.cpp mmcd/plan_executor.cpp
            mmcd/plan_message.cpp mmcd/run_key.cpp mmcd/tracked_state.cpp)
target_include_directories(mmc_daemon PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_daemon PUBLIC mmc_lab mmc_lcm_bridge mmc_node mmc_process Threads::Threads)
add_executable(mmcd mmcd/main.cpp)
target_link_libraries(mmcd PRIVATE mmc_cli mmc_daemon)

# The hardware-in-the-loop suite: closed-loop mmcd runs on simulated tables, judged by the truth.
add_library(mmc_hil hil/hil_record.cpp hil/hil_runner.cpp hil/hil_suite.cpp)
target_include_directories(mmc_hil PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_hil PUBLIC mmc_planner mmc_lcm_log mmc_process)

# Fitting the simulator to recorded runs (mmc calibrate-sim), and the calibration routine.
add_library(mmc_calibration calibration/calibration_routine.cpp calibration/log_fit_problem.cpp calibration/sim_fit.cpp
            calibration/synthetic_log.cpp)
target_include_directories(mmc_calibration PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_calibration PUBLIC mmc_sim mmc_planner mmc_lcm_log mmc_daemon PRIVATE NLopt::nlopt)
if(MMC_BUILD_BENCHMARKS)
  # Known physics recovered from synthetic calibration runs: parameter errors, pivot-step errors.
  add_executable(mmc_calibration_bench calibration/bench/calibration_bench.cpp)
  target_link_libraries(mmc_calibration_bench PRIVATE mmc_calibration)
endif()

# Statistics, tables and charts of experiment results (mmc report).
add_library(mmc_report report/charts.cpp report/experiment_report.cpp report/experiment_statistics.cpp)
target_include_directories(mmc_report PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_report PUBLIC mmc_planner mmc_hil mmc_sim)

configure_file(mmc/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/tools/mmc/version.hpp @ONLY)
add_library(mmc_command_table mmc/command_table.cpp)
target_include_directories(mmc_command_table PUBLIC ${MMC_SOURCE_ROOT} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(mmc_command_table PUBLIC mmc_cli)

# mmc-camera: the commands that handle camera images; mmc runs them (docs/architecture.md, "Executables").
add_executable(mmc-camera mmc/camera_main.cpp mmc/calibrate_camera_command.cpp mmc/sim_node_command.cpp
               mmc/vision_command.cpp)
target_link_libraries(mmc-camera PRIVATE mmc_command_table mmc_sim_node mmc_vision_node)

# mmc loads no image codecs or video I/O: --as-needed drops every library no linked object uses.
add_executable(mmc
  mmc/main.cpp
  mmc/calibrate_sim_command.cpp
  mmc/coil_calibrate_command.cpp
  mmc/coil_driver_command.cpp
  mmc/coil_emulator_command.cpp
  mmc/connect_command.cpp
  mmc/describe_command.cpp
  mmc/generate_command.cpp
  mmc/goal_command.cpp
  mmc/log_summary_command.cpp
  mmc/plan_command.cpp
  mmc/record_command.cpp
  mmc/recording.cpp
  mmc/render_command.cpp
  mmc/robustness_options.cpp
  mmc/replay_command.cpp
  mmc/experiment_command.cpp
  mmc/report_command.cpp
  mmc/simulate_command.cpp
  mmc/tcsa_command.cpp
)
target_link_options(mmc PRIVATE LINKER:--as-needed)
target_link_libraries(mmc PRIVATE mmc_command_table mmc_core mmc_lcm_bridge mmc_node mmc_sim mmc_planner mmc_report
                      mmc_coil_node mmc_lcm_log mmc_hil mmc_calibration)
add_dependencies(mmc mmc-camera)
if(MMC_BUILD_BENCHMARKS)
  # Start-up time of mmc --help and mmc describe, against mmc-camera (OpenCV's codecs loaded).
  add_executable(mmc_startup_bench mmc/bench/startup_bench.cpp)
  target_compile_definitions(mmc_startup_bench PRIVATE MMC_BINARY="$<TARGET_FILE:mmc>"
                             MMC_CAMERA_BINARY="$<TARGET_FILE:mmc-camera>"
                             MMC_EXAMPLE_TARGET="${CMAKE_CURRENT_SOURCE_DIR}/examples/targets/l_tetromino.json")
  add_dependencies(mmc_startup_bench mmc mmc-camera)
endif()
