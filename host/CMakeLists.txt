# host/ — the harness around the firmware: demo, reference propagator, scenario I/O, the attsim CLI.
add_executable(attsim_demo src/demo_main.cpp)
target_link_libraries(attsim_demo PRIVATE attsim::firmware)
target_compile_options(attsim_demo PRIVATE ${ATTSIM_WARNINGS})
