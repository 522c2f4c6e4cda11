# mmc_planner: two-cuts, the TCSA graph, instance generators and named shapes (more to come: the
# local and global planners). Uses core only so far.
add_library(mmc_planner
  instance_generators.cpp
  portable_random.cpp
  shape_library.cpp
  tcsa_graph.cpp
  two_cuts.cpp
)
target_include_directories(mmc_planner PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_planner PUBLIC mmc_core)

if(MMC_BUILD_BENCHMARKS)
  # Prints nodes, edges and build time of TCSA graphs; see planner/bench/tcsa_bench.cpp.
  add_executable(mmc_tcsa_bench bench/tcsa_bench.cpp)
  target_link_libraries(mmc_tcsa_bench PRIVATE mmc_planner)
endif()
