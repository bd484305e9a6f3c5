# host/scenario — scenario files (contract 1): the strict TOML loader, the writer, the built-in default.
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPLUSPLUS REQUIRED IMPORTED_TARGET tomlplusplus)

add_library(attsim_host_scenario STATIC scenario.cpp scenario_loader.cpp scenario_writer.cpp text_file.cpp)
target_include_directories(attsim_host_scenario PUBLIC ${PROJECT_SOURCE_DIR}/host ${PROJECT_SOURCE_DIR}/host/src)
target_link_libraries(attsim_host_scenario PUBLIC attsim::firmware PRIVATE PkgConfig::TOMLPLUSPLUS)
target_compile_options(attsim_host_scenario PRIVATE ${ATTSIM_WARNINGS})
