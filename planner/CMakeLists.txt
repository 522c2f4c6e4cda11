# mmc_planner: the local planner (and, to come, the assembly graph and the global planner).
add_library(mmc_planner
  alignment.cpp
  join_checks.cpp
  local_planner.cpp
  local_planner_options.cpp
)
target_include_directories(mmc_planner PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_planner PUBLIC mmc_core mmc_sim PRIVATE Threads::Threads)

if(MMC_BUILD_BENCHMARKS)
  # A seeded suite of random local problems: success rate, failure reasons, times and costs.
  add_executable(mmc_local_planner_bench bench/local_planner_bench.cpp)
  target_link_libraries(mmc_local_planner_bench PRIVATE mmc_planner)
endif()
