# mmc_coil_driver: field commands to safe coil currents, and the firmware link (docs/architecture.md, "The lab").
# Plain C++ with Eigen and POSIX terminals; no LCM (the node in tools/lab/coil_node/ knows LCM).
add_library(mmc_coil_driver
  byte_stream.cpp
  calibration_csv.cpp
  calibration_file.cpp
  calibration_fit.cpp
  cobs.cpp
  coil_backend.cpp
  coil_config.cpp
  coil_controller.cpp
  coil_plant.cpp
  crc16.cpp
  current_limits.cpp
  faults.cpp
  field_command.cpp
  field_model.cpp
  firmware_emulator.cpp
  firmware_link.cpp
  protocol.cpp
  pseudo_terminal.cpp
  pty_emulator.cpp
  serial_port.cpp
  thermal_model.cpp
)
target_include_directories(mmc_coil_driver PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_coil_driver PUBLIC mmc_core Eigen3::Eigen nlohmann_json::nlohmann_json)

if(MMC_BUILD_BENCHMARKS)
  add_executable(coil_driver_bench bench/coil_driver_bench.cpp)
  target_link_libraries(coil_driver_bench PRIVATE mmc_coil_driver)
endif()
