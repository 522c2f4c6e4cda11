# mmc_core: the vocabulary every module shares. Plain C++ with Eigen, nlohmann::json and fmt;
# never Box2D, OpenCV or LCM.
add_library(mmc_core
  configuration.cpp
  cube.cpp
  file_format.cpp
  field_trajectory.cpp
  geometry.cpp
  json_io.cpp
  json_lines.cpp
  json_reader.cpp
  motion.cpp
  polyomino.cpp
  polyomino_multiset.cpp
  structures.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp
)
# mmc_version(): stamped from git at every build, rewritten only when it changes.
add_custom_target(mmc_version_stamp
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DPROJECT_VERSION=${PROJECT_VERSION}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/write_version.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp
  COMMENT "Stamping the version"
  VERBATIM)
add_dependencies(mmc_core mmc_version_stamp)
target_include_directories(mmc_core PUBLIC $<BUILD_INTERFACE:${MMC_SOURCE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mmc>)
target_link_libraries(mmc_core PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)
