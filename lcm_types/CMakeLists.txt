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
target_include_directories(mmc_lcm_types SYSTEM INTERFACE $<BUILD_INTERFACE:${MMC_LCM_GEN_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mmc>)
target_link_libraries(mmc_lcm_types INTERFACE PkgConfig::LCM)

# Python: the types as a package `mmc` in build/lcm_types/python/ (PYTHONPATH), for reading
# logs with tools/python/mmc_lcm_log.py and the pip lcm package.
set(MMC_LCM_PYTHON_DIR ${CMAKE_CURRENT_BINARY_DIR}/python CACHE INTERNAL "generated Python LCM types")
add_custom_command(
  OUTPUT ${MMC_LCM_PYTHON_DIR}/mmc/__init__.py
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${MMC_LCM_PYTHON_DIR}
  COMMAND ${LCM_GEN} --python --ppath ${MMC_LCM_PYTHON_DIR} ${MMC_LCM_DEFINITIONS}
  DEPENDS ${MMC_LCM_DEFINITIONS}
  COMMENT "Generating LCM Python types"
  VERBATIM)
add_custom_target(mmc_lcm_python ALL DEPENDS ${MMC_LCM_PYTHON_DIR}/mmc/__init__.py)

# Java: mmc_lcmtypes.jar, with which lcm-spy (and MATLAB) decode every mmc message. Needs javac
# and LCM's lcm.jar (Debian: default-jdk-headless, liblcm-java).
find_package(Java 11 COMPONENTS Development)
find_file(MMC_LCM_JAR lcm.jar PATHS /usr/share/java NO_DEFAULT_PATH)
if(Java_FOUND AND MMC_LCM_JAR)
  set(java_dir ${CMAKE_CURRENT_BINARY_DIR}/java)
  set(MMC_LCM_TYPES_JAR ${CMAKE_CURRENT_BINARY_DIR}/mmc_lcmtypes.jar CACHE INTERNAL "generated Java LCM types")
  set(java_sources)
  foreach(def ${MMC_LCM_DEFINITIONS})
    get_filename_component(name ${def} NAME_WE)
    list(APPEND java_sources ${java_dir}/src/mmc/${name}.java)
  endforeach()
  add_custom_command(
    OUTPUT ${MMC_LCM_TYPES_JAR}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${java_dir}
    COMMAND ${LCM_GEN} --java --jpath ${java_dir}/src ${MMC_LCM_DEFINITIONS}
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -cp ${MMC_LCM_JAR} -d ${java_dir}/classes ${java_sources}
    COMMAND ${Java_JAR_EXECUTABLE} cf ${MMC_LCM_TYPES_JAR} -C ${java_dir}/classes .
    DEPENDS ${MMC_LCM_DEFINITIONS}
    COMMENT "Building mmc_lcmtypes.jar"
    VERBATIM)
  add_custom_target(mmc_lcm_java ALL DEPENDS ${MMC_LCM_TYPES_JAR})
else()
  message(STATUS "mmc_lcmtypes.jar is not built: no javac or lcm.jar (apt-get install default-jdk-headless liblcm-java)")
endif()
