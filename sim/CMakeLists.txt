# mmc_sim: the Box2D simulator of magnetic cubes, its motion execution, its pictures and
# synthetic overhead camera frames.
# Plain C++ on mmc_core, Box2D and OpenCV; no LCM.
add_library(mmc_sim
  antialiased_draw.cpp
  camera_frame.cpp
  camera_model.cpp
  cube_drawing.cpp
  cube_traces.cpp
  magnets.cpp
  motion_executor.cpp
  neighbor_grid.cpp
  picture.cpp
  picture_layout.cpp
  picture_panel.cpp
  sim_params.cpp
  simulator.cpp
  png_encoder.cpp
  ffmpeg_encoder.cpp
  table_friction.cpp
  tag_render.cpp
  video.cpp
)
target_include_directories(mmc_sim PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_sim PUBLIC mmc_core opencv_core opencv_imgproc apriltag::apriltag PRIVATE box2d::box2d PNG::PNG)

if(MMC_BUILD_BENCHMARKS)
  # Wall time per motion for 2-20 cubes, and the cost of the magnet-pair count k.
  add_executable(mmc_sim_bench bench/sim_bench.cpp)
  target_link_libraries(mmc_sim_bench PRIVATE mmc_sim)
  # Milliseconds per picture and per video frame.
  add_executable(mmc_picture_bench bench/picture_bench.cpp)
  target_link_libraries(mmc_picture_bench PRIVATE mmc_sim)
endif()
