# tools: thin executables that parse, wire and run. Only tools (and integration tests) know LCM.

add_library(mmc_cli cli/arg_parser.cpp)
target_include_directories(mmc_cli PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_cli PUBLIC mmc_core)

# Conversions between LCM messages and core types: the one place that knows both.
add_library(mmc_lcm_bridge lcm_bridge/convert.cpp)
target_include_directories(mmc_lcm_bridge PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_lcm_bridge PUBLIC mmc_core mmc_lcm_types)

# The event loop, heartbeat and stop-signal handling shared by every LCM node.
add_library(mmc_node node/node_loop.cpp node/stop_signal.cpp)
target_include_directories(mmc_node PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_node PUBLIC mmc_lcm_types)

# Vision messages: camera frames, tag detections and tracked states.
add_library(mmc_vision_bridge lcm_bridge/vision_convert.cpp)
target_include_directories(mmc_vision_bridge PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_vision_bridge PUBLIC mmc_lcm_bridge mmc_vision)

configure_file(mmc/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/tools/mmc/version.hpp @ONLY)
add_executable(mmc
  mmc/main.cpp
  mmc/calibrate_camera_command.cpp
  mmc/describe_command.cpp
  mmc/vision_command.cpp
)
target_include_directories(mmc PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(mmc PRIVATE mmc_cli mmc_core mmc_lcm_bridge mmc_node mmc_vision_bridge)
