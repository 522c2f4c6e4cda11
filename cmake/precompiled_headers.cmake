# Precompiled headers shared by every C++ target of the project. Most translation units include
# the standard containers, Eigen, nlohmann::json and fmt (and every test GoogleTest): parsing them
# took about half of each compile. Two headers are built once, one for the modules and one for the
# tests (GoogleTest's macros differ), and every other target reuses one of them; a target whose
# flags a header does not fit compiles the plain includes instead (GCC checks, nothing breaks).
# The sources still include what they use: the precompiled header only makes that cheap.

option(MMC_PRECOMPILE_HEADERS "Compile the common third-party headers once per build" ON)

set(MMC_PCH_HEADERS
  <algorithm> <array> <cmath> <cstdint> <filesystem> <functional> <map> <memory> <optional>
  <set> <sstream> <string> <string_view> <unordered_map> <variant> <vector>
  <Eigen/Core> <fmt/format.h> <nlohmann/json.hpp>)

# The targets defined in DIR and below it.
function(mmc_targets_below dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    mmc_targets_below(${sub} below)
    list(APPEND targets ${below})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

# A library that only owns one precompiled header, linked to what its users link for the header.
function(mmc_add_pch_owner name)
  set(source ${PROJECT_BINARY_DIR}/${name}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "// Owns the precompiled header ${name}.\n")
  add_library(${name} OBJECT ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE -pthread)
endfunction()

# Every compiled C++ target of the project reuses one of the two headers.
function(mmc_precompile_common_headers)
  if(NOT MMC_PRECOMPILE_HEADERS)
    return()
  endif()
  mmc_targets_below(${PROJECT_SOURCE_DIR} targets)
  mmc_add_pch_owner(mmc_pch_modules Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)
  target_precompile_headers(mmc_pch_modules PRIVATE ${MMC_PCH_HEADERS})
  if(MMC_BUILD_TESTS)
    mmc_add_pch_owner(mmc_pch_tests Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json GTest::gtest GTest::gmock)
    target_precompile_headers(mmc_pch_tests PRIVATE ${MMC_PCH_HEADERS} <gtest/gtest.h> <gmock/gmock.h>)
    target_compile_options(mmc_pch_tests PRIVATE ${MMC_TEST_COMPILE_OPTIONS})  # the suites' flags
  endif()
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(NOT type MATCHES "^(STATIC_LIBRARY|SHARED_LIBRARY|OBJECT_LIBRARY|EXECUTABLE)$")
      continue()
    endif()
    get_target_property(links ${target} LINK_LIBRARIES)
    if(MMC_BUILD_TESTS AND links MATCHES "GTest::")
      set(owner mmc_pch_tests)
    else()
      set(owner mmc_pch_modules)
    endif()
    # The header's libraries come along, and -pthread (which defines _REENTRANT, and which LCM's
    # and GLib's flags give some targets), so that the reused header's macros are the target's own.
    target_link_libraries(${target} PRIVATE Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)
    target_compile_options(${target} PRIVATE -pthread)
    target_precompile_headers(${target} REUSE_FROM ${owner})
  endforeach()
endfunction()
