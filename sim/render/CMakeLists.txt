# mmc_sim_render: pictures, videos and synthetic overhead camera frames of simulated cubes.
# On mmc_core, OpenCV's core and imgproc, AprilTag (tag drawing) and libpng; videos through the
# ffmpeg program (docs/architecture.md, "Executables").
add_library(mmc_sim_render
  antialiased_draw.cpp
  camera_frame.cpp
  camera_model.cpp
  cube_drawing.cpp
  cube_traces.cpp
  piped_program.cpp
  picture.cpp
  picture_layout.cpp
  picture_panel.cpp
  png_encoder.cpp
  tag_render.cpp
  video.cpp
)
target_include_directories(mmc_sim_render PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_sim_render PUBLIC mmc_core opencv_core opencv_imgproc apriltag::apriltag PRIVATE PNG::PNG)

if(MMC_BUILD_BENCHMARKS)
  # Milliseconds per picture and per video frame.
  add_executable(mmc_picture_bench bench/picture_bench.cpp)
  target_link_libraries(mmc_picture_bench PRIVATE mmc_sim_render)
endif()
