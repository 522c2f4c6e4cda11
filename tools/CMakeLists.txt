# tools: what runs the lab, in three layers (docs/architecture.md, "Layout"). Only tools (and the
# integration tests) know LCM.
#   lab/       the lab runtime: LCM bridge, nodes, lab configuration, logs, the daemon library
#   analysis/  HIL suite, simulator calibration, experiment reports (on lab/)
#   app/       the executables mmc, mmc-camera and mmcd (on both)

# Every executable of tools lands in build/tools/, whatever its layer.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

add_subdirectory(lab)
add_subdirectory(analysis)
add_subdirectory(app)
