# mmc_planner: two-cuts and the TCSA graph, instance generators and named shapes, the local
# planner (Align-Walk-Realign), the global planner, and the experiment suites and their runner.
add_library(mmc_planner
  alignment.cpp
  connection_options.cpp
  exhaustive_search.cpp
  experiment_record.cpp
  experiment_runner.cpp
  experiment_suites.cpp
  fork_join.cpp
  global_planner.cpp
  instance_features.cpp
  instance_generators.cpp
  join_checks.cpp
  join_departure.cpp
  local_bound.cpp
  local_planner.cpp
  local_planner_options.cpp
  local_search.cpp
  plan_json.cpp
  plan_replay.cpp
  plan_robustness.cpp
  portable_random.cpp
  results_file.cpp
  shape_library.cpp
  start_perturbation.cpp
  tcsa_graph.cpp
  thread_cpu_clock.cpp
  two_cuts.cpp
)
target_include_directories(mmc_planner PUBLIC $<BUILD_INTERFACE:${MMC_SOURCE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mmc>)
target_link_libraries(mmc_planner PUBLIC mmc_core mmc_sim PRIVATE Threads::Threads)

if(MMC_BUILD_BENCHMARKS)
  # Prints nodes, edges and build time of TCSA graphs.
  add_executable(mmc_tcsa_bench bench/tcsa_bench.cpp)
  target_link_libraries(mmc_tcsa_bench PRIVATE mmc_planner)
  # A seeded suite of random local problems: success rate, failure reasons, times and costs.
  add_executable(mmc_local_planner_bench bench/local_planner_bench.cpp)
  target_link_libraries(mmc_local_planner_bench PRIVATE mmc_planner)
  # How the joins of global plans end when played from states a little off the plan.
  add_executable(mmc_join_robustness_bench bench/join_robustness_bench.cpp)
  target_link_libraries(mmc_join_robustness_bench PRIVATE mmc_planner)
endif()
