# The lab runtime: the LCM bridge, the nodes (coil driver, simulated table, vision), the lab
# configuration, LCM event logs, child processes and the daemon library behind mmcd.

# Conversions between LCM messages and core types: the one place that knows both.
add_library(mmc_lcm_bridge lcm_bridge/convert.cpp lcm_bridge/message_auth.cpp)
target_include_directories(mmc_lcm_bridge PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_lcm_bridge PUBLIC mmc_core mmc_lcm_types PRIVATE PkgConfig::SODIUM)

# Child processes with RAII and private network namespaces: mmcd and the integration tests.
add_library(mmc_process process/child_process.cpp process/private_network.cpp)
target_include_directories(mmc_process PUBLIC ${MMC_SOURCE_ROOT})

# The event loop, heartbeat and stop-signal handling shared by every LCM node.
add_library(mmc_node node/node_bus.cpp node/node_loop.cpp node/stop_signal.cpp)
target_include_directories(mmc_node PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_node PUBLIC mmc_lcm_types)

# The coil driver LCM node: the library's controller and backends wired to MMC_* channels.
add_library(mmc_coil_node coil_node/coil_messages.cpp coil_node/coil_node.cpp)
target_include_directories(mmc_coil_node PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_coil_node PUBLIC mmc_coil_driver mmc_lcm_bridge mmc_node)

# Vision messages: camera frames, tag detections and tracked states.
add_library(mmc_vision_bridge lcm_bridge/vision_convert.cpp)
target_include_directories(mmc_vision_bridge PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_vision_bridge PUBLIC mmc_lcm_bridge mmc_vision)

# The vision node: AprilTag tracking from camera frames to MMC_TAGS and MMC_STATE.
add_library(mmc_vision_node vision_node/vision_node.cpp)
target_include_directories(mmc_vision_node PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_vision_node PUBLIC mmc_vision_bridge mmc_node)

# The lab configuration (mmcd and the sim node) and the lab clock.
add_library(mmc_lab config/lab_bundle.cpp config/lab_config.cpp)
target_include_directories(mmc_lab PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_lab PUBLIC mmc_coil_driver mmc_lcm_bridge mmc_planner mmc_sim_render mmc_vision)

# The simulated table as an LCM node: field in, truth and camera frames out.
add_library(mmc_sim_node sim_node/camera_errors.cpp sim_node/camera_feed.cpp sim_node/field_playout.cpp sim_node/sim_node.cpp
            sim_node/simulated_table.cpp sim_node/table_camera.cpp sim_node/table_field.cpp)
target_include_directories(mmc_sim_node PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_sim_node PUBLIC mmc_lab mmc_vision_bridge mmc_node Threads::Threads)

# LCM event logs: record, replay, summarise (mmc record / replay / log-summary).
add_library(mmc_lcm_log lcm_log/event_log.cpp lcm_log/log_export.cpp lcm_log/log_summary.cpp lcm_log/recorder.cpp lcm_log/replayer.cpp)
target_include_directories(mmc_lcm_log PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_lcm_log PUBLIC mmc_lcm_bridge)

# The live view of a running lab: a snapshot of the bus served over HTTP (mmc view).
add_library(mmc_live_view live_view/live_page.cpp live_view/live_server.cpp live_view/live_snapshot.cpp)
target_include_directories(mmc_live_view PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_live_view PUBLIC mmc_lcm_bridge mmc_lcm_types PRIVATE PkgConfig::HTTPLIB Threads::Threads)

# The lab control daemon: supervision of the nodes, planning and executing goals.
add_library(mmc_daemon daemon/daemon.cpp daemon/goal.cpp daemon/join_guard.cpp daemon/node_supervisor.cpp daemon/plan_executor.cpp
            daemon/plan_message.cpp daemon/run_key.cpp daemon/tracked_state.cpp)
target_include_directories(mmc_daemon PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_daemon PUBLIC mmc_lab mmc_lcm_bridge mmc_node mmc_process Threads::Threads)
