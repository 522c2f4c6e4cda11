# mmc_core: the vocabulary every module shares. Plain C++ with Eigen, nlohmann::json and fmt;
# never Box2D, OpenCV or LCM.
add_library(mmc_core
  configuration.cpp
  cube.cpp
  field_trajectory.cpp
  geometry.cpp
  json_io.cpp
  json_lines.cpp
  json_reader.cpp
  motion.cpp
  polyomino.cpp
  polyomino_multiset.cpp
  structures.cpp
)
target_include_directories(mmc_core PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_core PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)
