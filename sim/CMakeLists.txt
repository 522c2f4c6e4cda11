# mmc_sim: the Box2D simulator of magnetic cubes and its motion execution.
# Plain C++ on mmc_core and Box2D; no LCM, no OpenCV (the planner links it).
add_library(mmc_sim
  magnets.cpp
  motion_executor.cpp
  neighbor_grid.cpp
  sim_params.cpp
  simulator.cpp
  table_friction.cpp
)
target_include_directories(mmc_sim PUBLIC $<BUILD_INTERFACE:${MMC_SOURCE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mmc>)
target_link_libraries(mmc_sim PUBLIC mmc_core PRIVATE box2d::box2d)

add_subdirectory(render)

if(MMC_BUILD_BENCHMARKS)
  # Wall time per motion for 2-20 cubes, and the cost of the magnet-pair count k.
  add_executable(mmc_sim_bench bench/sim_bench.cpp)
  target_link_libraries(mmc_sim_bench PRIVATE mmc_sim)
endif()
