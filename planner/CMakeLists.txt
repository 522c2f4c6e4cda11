# mmc_planner: the local planner (and, to come, the assembly graph and the global planner).
add_library(mmc_planner
  alignment.cpp
  join_checks.cpp
  local_planner.cpp
  local_planner_options.cpp
)
target_include_directories(mmc_planner PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_planner PUBLIC mmc_core mmc_sim PRIVATE Threads::Threads)
