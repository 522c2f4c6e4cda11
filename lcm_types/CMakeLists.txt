# mmc_lcm_types: C++ headers generated from the .lcm definitions at build time (never committed),
# with decoders that refuse lengths the datagram cannot hold (harden_decoders.cmake).
file(GLOB MMC_LCM_DEFINITIONS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
set(MMC_LCM_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(MMC_LCM_HEADERS)
foreach(def ${MMC_LCM_DEFINITIONS})
  get_filename_component(name ${def} NAME_WE)
  list(APPEND MMC_LCM_HEADERS ${MMC_LCM_GEN_DIR}/mmc/${name}.hpp)
endforeach()
add_custom_command(
  OUTPUT ${MMC_LCM_HEADERS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${MMC_LCM_GEN_DIR}
  COMMAND ${LCM_GEN} --cpp --cpp-std c++11 --cpp-hpath ${MMC_LCM_GEN_DIR} ${MMC_LCM_DEFINITIONS}
  COMMAND ${CMAKE_COMMAND} "-DHEADERS=${MMC_LCM_HEADERS}" -P ${CMAKE_CURRENT_SOURCE_DIR}/harden_decoders.cmake
  DEPENDS ${MMC_LCM_DEFINITIONS} ${CMAKE_CURRENT_SOURCE_DIR}/harden_decoders.cmake
  COMMENT "Generating LCM C++ types"
  VERBATIM)
add_custom_target(mmc_lcm_types_gen DEPENDS ${MMC_LCM_HEADERS})

add_library(mmc_lcm_types INTERFACE)
add_dependencies(mmc_lcm_types mmc_lcm_types_gen)
# SYSTEM: generated code is not ours to keep warning-clean.
target_include_directories(mmc_lcm_types SYSTEM INTERFACE ${MMC_LCM_GEN_DIR})
target_link_libraries(mmc_lcm_types INTERFACE PkgConfig::LCM)
