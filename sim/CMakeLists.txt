# mmc_sim: the Box2D simulator of magnetic cubes, its motion execution, and pictures.
add_library(mmc_sim
  magnets.cpp
  motion_executor.cpp
  neighbor_grid.cpp
  sim_params.cpp
  simulator.cpp
  table_friction.cpp
)
target_include_directories(mmc_sim PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_sim PUBLIC mmc_core PRIVATE box2d::box2d)
