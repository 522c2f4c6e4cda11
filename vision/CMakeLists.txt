# mmc_vision: AprilTag tracking of the cubes from an overhead camera.
add_library(mmc_vision
  cube_poses.cpp
  cube_tracker.cpp
  frame_source.cpp
  frame_source_spec.cpp
  image_file.cpp
  overlay.cpp
  table_calibration.cpp
  tag_detector.cpp
  tag_family.cpp
  vision_config.cpp
  vision_json.cpp
  vision_pipeline.cpp
  workspace_estimate.cpp
)
target_include_directories(mmc_vision PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_vision PUBLIC mmc_core ${OpenCV_LIBS} apriltag::apriltag)
