# mmc_sim: the simulator, and pictures of it (synthetic overhead camera frames).
add_library(mmc_sim
  camera_frame.cpp
  camera_model.cpp
  tag_render.cpp
)
target_include_directories(mmc_sim PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_sim PUBLIC mmc_core ${OpenCV_LIBS} apriltag::apriltag)
