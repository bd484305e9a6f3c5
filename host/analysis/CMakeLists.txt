# host/analysis — analyses of simulated time series that several verbs and campaigns share
# (settling.hpp: when a passively stabilised satellite has settled).
add_library(attsim_host_analysis STATIC settling.cpp)
target_include_directories(attsim_host_analysis PUBLIC ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(attsim_host_analysis PUBLIC attsim::firmware)
target_compile_options(attsim_host_analysis PRIVATE ${ATTSIM_WARNINGS})
