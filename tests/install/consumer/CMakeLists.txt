# A lab's own program built on an installed mmc (tests/install/install_test.sh): find_package(mmc).
cmake_minimum_required(VERSION 3.25)
project(mmc_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(mmc 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE mmc::planner mmc::lcm_types)
