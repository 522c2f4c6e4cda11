# `cmake --install`: the executables, the libraries a lab's own code builds on (exported as the
# CMake package `mmc`: mmc::core, mmc::lcm_types, mmc::sim, mmc::planner; and as pkg-config
# `mmc`), their headers (the generated LCM ones too), the .lcm definitions, the Python and Java
# types, the Python log reader and the examples. Headers keep their repository paths under
# include/mmc/, so installed code includes "core/polyomino.hpp" and <mmc/plan_t.hpp> as ours does.
# Debian's mmc-utils also installs a /usr/bin/mmc: keep the default prefix (/usr/local) or
# another one.
include(CMakePackageConfigHelpers)

set(mmc_libraries mmc_core mmc_lcm_types mmc_sim mmc_planner)
set_target_properties(mmc_core PROPERTIES EXPORT_NAME core)
set_target_properties(mmc_lcm_types PROPERTIES EXPORT_NAME lcm_types)
set_target_properties(mmc_sim PROPERTIES EXPORT_NAME sim)
set_target_properties(mmc_planner PROPERTIES EXPORT_NAME planner)

install(TARGETS mmc mmc-camera mmcd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${mmc_libraries} EXPORT mmcTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
set(include_dir ${CMAKE_INSTALL_INCLUDEDIR}/mmc)
foreach(module core sim planner)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${module}/ DESTINATION ${include_dir}/${module}
          FILES_MATCHING PATTERN "*.hpp" PATTERN "bench" EXCLUDE PATTERN "render" EXCLUDE)
endforeach()
install(DIRECTORY ${PROJECT_BINARY_DIR}/lcm_types/generated/mmc DESTINATION ${include_dir})

set(data_dir ${CMAKE_INSTALL_DATADIR}/mmc)
file(GLOB lcm_definitions ${PROJECT_SOURCE_DIR}/lcm_types/*.lcm)
install(FILES ${lcm_definitions} DESTINATION ${data_dir}/lcm_types)
install(DIRECTORY ${MMC_LCM_PYTHON_DIR}/mmc DESTINATION ${data_dir}/python)
install(FILES ${PROJECT_SOURCE_DIR}/tools/python/mmc_lcm_log.py ${PROJECT_SOURCE_DIR}/tools/python/requirements.txt
        DESTINATION ${data_dir}/python)
if(MMC_LCM_TYPES_JAR)
  install(FILES ${MMC_LCM_TYPES_JAR} DESTINATION ${CMAKE_INSTALL_DATADIR}/java)
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tools/examples/ DESTINATION ${data_dir}/examples)
install(FILES ${PROJECT_SOURCE_DIR}/docs/schemas/mmc.schema.json DESTINATION ${data_dir}/schemas)

set(package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/mmc)
install(EXPORT mmcTargets NAMESPACE mmc:: DESTINATION ${package_dir})
configure_package_config_file(mmcConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/mmcConfig.cmake
                              INSTALL_DESTINATION ${package_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mmcConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mmcConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/mmcConfigVersion.cmake
        DESTINATION ${package_dir})

# Relative to the .pc file, so the tree works wherever `cmake --install --prefix` puts it.
string(REGEX REPLACE "[^/]+" ".." MMC_PC_TO_PREFIX "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
configure_file(mmc.pc.in ${CMAKE_CURRENT_BINARY_DIR}/mmc.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mmc.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
