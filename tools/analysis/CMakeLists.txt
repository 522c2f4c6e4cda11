# Analysis: the hardware-in-the-loop suite, fitting the simulator to recorded runs, and the
# statistics, tables and charts of experiment results.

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
add_library(mmc_report report/chart_canvas.cpp report/charts.cpp report/experiment_report.cpp report/experiment_statistics.cpp
            report/log_timeline.cpp report/svg_text.cpp report/svg_timeline.cpp)
target_include_directories(mmc_report PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_report PUBLIC mmc_planner mmc_hil mmc_sim_render mmc_coil_driver mmc_lcm_log)

# Which parameters make assembly hard: per-parameter intervals and regressions on the instance
# features (mmc study, docs/study.md).
add_library(mmc_study study/effect_plot.cpp study/regression.cpp study/study.cpp)
target_include_directories(mmc_study PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_study PUBLIC mmc_planner mmc_report)

# Recorded runs done again: the planner of every recorded plan, the vision of every recorded
# frame (mmc replay --rerun planner|vision).
add_library(mmc_rerun rerun/planner_rerun.cpp rerun/vision_rerun.cpp)
target_include_directories(mmc_rerun PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_rerun PUBLIC mmc_daemon mmc_lcm_log mmc_planner mmc_vision_bridge)
