cmake_minimum_required(VERSION 3.25)
project(mmc VERSION 0.1.0 DESCRIPTION "Magnetic modular cube assembly: simulator, planner, lab control"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(MMC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MMC_BUILD_TESTS "Build the GoogleTest suites" ON)
option(MMC_BUILD_BENCHMARKS "Build the benchmark programs" ON)
# Debug information costs about 40 % of a normal build's compile time; the test command's build
# (tools/bootstrap.sh test) goes without it.
option(MMC_DEBUG_INFO "Debug information in RelWithDebInfo builds" ON)

# With ccache installed (not required), a new build folder or a reconfigure reuses earlier compiles.
find_program(MMC_CCACHE ccache)
if(MMC_CCACHE)
  set(CMAKE_C_COMPILER_LAUNCHER ${MMC_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${MMC_CCACHE})
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(NOT MMC_DEBUG_INFO AND NOT MMC_SANITIZE)
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -DNDEBUG")
  set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O2 -DNDEBUG")
endif()
if(MMC_SANITIZE)
  # -O1 -g1: what the sanitizers' reports need (line tables), at half the compile time of -O2 -g.
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g1 -DNDEBUG")
  set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O1 -g1 -DNDEBUG")
  # Stop on the first UB report so a sanitized test run fails instead of printing and passing.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # At -O1 GCC takes engaged std::optionals and libstdc++'s regex states for uninitialised; the
  # normal build keeps the warning.
  add_compile_options(-Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(MMC_SANITIZED=1)
  # The test suites' own code at -O0: still instrumented, at 40 % less of their compile time,
  # which is most of the sanitized build's; the code under test keeps -O1.
  set(MMC_TEST_COMPILE_OPTIONS -O0)
endif()

# Third-party dependencies, all from Debian packages (see tools/bootstrap.sh).
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(box2d 2.4 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
find_package(apriltag REQUIRED)
find_package(PNG REQUIRED)
find_package(NLopt 2.7 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_program(LCM_GEN lcm-gen REQUIRED)
if(MMC_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
endif()

# Every module includes headers by their path from the repository root: "core/polyomino.hpp".
set(MMC_SOURCE_ROOT ${PROJECT_SOURCE_DIR})
include(GNUInstallDirs)
include(cmake/precompiled_headers.cmake)
# The modules and tools compile as unity sources (eight files per compiler run): about a third
# less build time, which is most of CI's. Their file-local names must therefore differ across
# the files of one target. The test suites compile file by file (tests/CMakeLists.txt).
option(MMC_UNITY_BUILD "Compile the modules' sources in batches" ON)
set(CMAKE_UNITY_BUILD ${MMC_UNITY_BUILD})

add_subdirectory(core)
add_subdirectory(lcm_types)
add_subdirectory(sim)
add_subdirectory(vision)
add_subdirectory(coil_driver)
add_subdirectory(planner)
add_subdirectory(tools)
add_subdirectory(tools/install)
if(MMC_BUILD_TESTS)
  add_subdirectory(tests)
endif()
mmc_precompile_common_headers()
