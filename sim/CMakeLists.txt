# mmc_sim: the simulator and its pictures. Plain C++ on mmc_core, Box2D and OpenCV; no LCM.
add_library(mmc_sim
  antialiased_draw.cpp
  cube_drawing.cpp
  cube_traces.cpp
  picture.cpp
  picture_layout.cpp
  picture_panel.cpp
  video.cpp
)
target_include_directories(mmc_sim PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_sim PUBLIC mmc_core ${OpenCV_LIBS})

if(MMC_BUILD_BENCHMARKS)
  add_executable(mmc_picture_bench bench/picture_bench.cpp)
  target_link_libraries(mmc_picture_bench PRIVATE mmc_sim)
endif()
