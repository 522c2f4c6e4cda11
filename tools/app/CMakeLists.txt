# The executables: argument parsing, the mmc commands, mmc-camera and mmcd. Thin: they parse,
# wire and run what the layers below provide.

add_library(mmc_cli cli/arg_parser.cpp cli/progress_line.cpp)
target_include_directories(mmc_cli PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_cli PUBLIC mmc_core)

add_subdirectory(check)

add_library(mmc_command_table mmc/command_table.cpp)
target_include_directories(mmc_command_table PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_command_table PUBLIC mmc_cli)

# mmcd: the lab daemon.
add_executable(mmcd mmcd/main.cpp)
target_link_libraries(mmcd PRIVATE mmc_cli mmc_daemon)

# mmc-camera: the commands that handle camera images; mmc runs them (docs/architecture.md, "Executables").
add_executable(mmc-camera mmc/camera_main.cpp mmc/calibrate_camera_command.cpp mmc/sim_node_command.cpp
               mmc/vision_command.cpp)
target_link_libraries(mmc-camera PRIVATE mmc_command_table mmc_sim_node mmc_vision_node)

# mmc loads no image codecs or video I/O: --as-needed drops every library no linked object uses.
add_executable(mmc
  mmc/main.cpp
  mmc/calibrate_sim_command.cpp
  mmc/check_command.cpp
  mmc/coil_calibrate_command.cpp
  mmc/coil_driver_command.cpp
  mmc/coil_emulator_command.cpp
  mmc/connect_command.cpp
  mmc/describe_command.cpp
  mmc/generate_command.cpp
  mmc/goal_command.cpp
  mmc/log_export_command.cpp
  mmc/log_plot_command.cpp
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
  mmc/study_command.cpp
  mmc/tcsa_command.cpp
  mmc/view_command.cpp
)
target_link_options(mmc PRIVATE LINKER:--as-needed)
target_link_libraries(mmc PRIVATE mmc_command_table mmc_core mmc_lcm_bridge mmc_node mmc_sim mmc_sim_render mmc_planner mmc_report
                      mmc_coil_node mmc_lcm_log mmc_hil mmc_calibration mmc_check mmc_lab mmc_live_view mmc_rerun
                      mmc_study)
add_dependencies(mmc mmc-camera)
if(MMC_BUILD_BENCHMARKS)
  # Start-up time of mmc --help and mmc describe, against mmc-camera (OpenCV's codecs loaded).
  add_executable(mmc_startup_bench mmc/bench/startup_bench.cpp)
  target_compile_definitions(mmc_startup_bench PRIVATE MMC_BINARY="$<TARGET_FILE:mmc>"
                             MMC_CAMERA_BINARY="$<TARGET_FILE:mmc-camera>"
                             MMC_EXAMPLE_TARGET="${PROJECT_SOURCE_DIR}/tools/examples/targets/l_tetromino.json")
  add_dependencies(mmc_startup_bench mmc mmc-camera)
endif()
