# host/bench — performance (docs/performance.md), built only with -DATTSIM_BUILD_BENCH=ON (make bench):
#   attsim_bench_step            Google Benchmark: ns per RK4 step, attsim vs Boost.Odeint vs plain
#   attsim_bench_work_precision  attitude error against the reference vs cost, dt over two decades
#   attsim_bench_flops           floating-point operations of one step, counted by an instrumented scalar
#   attsim_bench_float_gain      float plain / compensated / floor / float parameters, scenario by scenario
#   attsim_bench_float_spread    float and float-floor errors over neighbouring initial attitudes
#   attsim_insn_count            qemu TCG plugin counting guest instructions between two markers
# The Cortex-M images the plugin counts are a separate CMake project (host/bench/target), and
# bench_report.py runs everything and writes out/bench.json.
option(ATTSIM_BUILD_BENCH "Build the benchmarks of host/bench (make bench)" OFF)
if(NOT ATTSIM_BUILD_BENCH)
  return()
endif()

find_package(benchmark CONFIG REQUIRED)  # Debian: libbenchmark-dev
find_path(ATTSIM_BENCH_ODEINT_INCLUDE_DIR boost/numeric/odeint.hpp REQUIRED)  # Debian: libboost-dev

add_library(attsim_bench_common INTERFACE)
target_include_directories(attsim_bench_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/host/src)
target_include_directories(attsim_bench_common SYSTEM INTERFACE ${ATTSIM_BENCH_ODEINT_INCLUDE_DIR})
target_link_libraries(attsim_bench_common INTERFACE attsim::firmware)

add_executable(attsim_bench_step step_benchmarks.cpp)
target_link_libraries(attsim_bench_step PRIVATE attsim_bench_common benchmark::benchmark)
target_compile_options(attsim_bench_step PRIVATE ${ATTSIM_WARNINGS})

# The qemu TCG plugin (a shared object qemu dlopens; C, no qemu headers needed).
add_library(attsim_insn_count MODULE insn_count_plugin.c)
set_target_properties(attsim_insn_count PROPERTIES C_VISIBILITY_PRESET hidden PREFIX lib)
target_compile_options(attsim_insn_count PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Werror)

add_executable(attsim_bench_work_precision work_precision.cpp)
target_include_directories(attsim_bench_work_precision PRIVATE ${PROJECT_SOURCE_DIR}/host/cli)  # attitude_error.hpp
target_link_libraries(attsim_bench_work_precision PRIVATE attsim_bench_common attsim_host_reference)
target_compile_options(attsim_bench_work_precision PRIVATE ${ATTSIM_WARNINGS})

add_executable(attsim_bench_flops flop_count.cpp)
target_link_libraries(attsim_bench_flops PRIVATE attsim_bench_common)
target_compile_options(attsim_bench_flops PRIVATE ${ATTSIM_WARNINGS})

add_executable(attsim_bench_float_gain float_gain.cpp)
target_link_libraries(attsim_bench_float_gain PRIVATE attsim_bench_common attsim_host_cli)
target_compile_options(attsim_bench_float_gain PRIVATE ${ATTSIM_WARNINGS})

add_executable(attsim_bench_float_spread float_spread.cpp)
target_link_libraries(attsim_bench_float_spread PRIVATE attsim_bench_common attsim_host_cli)
target_compile_options(attsim_bench_float_spread PRIVATE ${ATTSIM_WARNINGS})

# attsim_bench_campaign: campaign throughput (threads, schedules, per-run overhead); bench_report.py adds
# mpirun -np 1/2 of the attsim binary when it was built with MPI.
if(TARGET attsim_host_campaign_cli)
  add_executable(attsim_bench_campaign campaign_bench.cpp)
  target_link_libraries(attsim_bench_campaign PRIVATE attsim_host_campaign_cli)
  target_compile_options(attsim_bench_campaign PRIVATE ${ATTSIM_WARNINGS})
endif()
