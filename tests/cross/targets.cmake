# targets.cmake — what each cross target builds, runs and must fit in (docs/integration.md).
# Sets, for ATTSIM_CROSS_TARGET:
#   ATTSIM_CROSS_SCALARS        scalars of the golden checkers built for the target
#   ATTSIM_CROSS_BAREMETAL      ON for Cortex-M images (attsim::baremetal, semihosting)
#   ATTSIM_CROSS_QEMU_MACHINE   qemu-system-arm board running the image; empty: build-only
#   ATTSIM_CROSS_FORBID_DOUBLE  ON: a float image may not contain one double-precision helper
#   ATTSIM_CROSS_FRAME_LIMIT    [bytes] -Wstack-usage= bound on every firmware function's frame
#   ATTSIM_CROSS_BUDGET_<s>     "key=bytes;..." enforced on the <s> program (check_image.py keys:
#                               text data bss state stack; stack = the step's call graph)
#   ATTSIM_CROSS_GOAL_<s>       "key=bytes;..." the product's goals, reported as met or not met
#   ATTSIM_CROSS_PAINTED_LIMIT  [bytes] enforced on the stack the image measures by painting (bare metal)
#   ATTSIM_CROSS_PAINTED_GOAL   [bytes] reported against that measurement
#   ATTSIM_CROSS_CLOSED_LOOP    ON: also check attsim::firmware_closed_loop (float, bare metal) with
#                               ATTSIM_CROSS_CLOSED_LOOP_BUDGET "key=bytes;..." enforced on it
#   ATTSIM_CROSS_IGRF_BUDGET_<s> "key=bytes;..." enforced on the IGRF configuration's program (attsim_igrf_<s>:
#                               the IGRF-14 C API, degree 13; stack = attsim_igrf_field_<s>'s call graph)
#   ATTSIM_CROSS_PASSIVE_BUDGET_<s>  "key=bytes;..." enforced on the passive-magnetic program (row "rods")
#   ATTSIM_CROSS_IGRF_SIM_BUDGET_<s> "key=bytes;..." enforced on the simulator-in-IGRF program
#                               (attsim_igrf_sim_<s>, row "igrf13_sim"; stack = attsim_igrf_sim_step_<s>'s)
# Everywhere .data = .bss = 0 is enforced (no global mutable state in the firmware). The M4F goals are
# the product's; a goal that is met is enforced as a budget, one that is not met is reported and held
# by a regression guard (docs/integration.md lists both).
set(ATTSIM_CROSS_BAREMETAL OFF)
set(ATTSIM_CROSS_QEMU_MACHINE "")
set(ATTSIM_CROSS_FORBID_DOUBLE OFF)
set(ATTSIM_CROSS_FRAME_LIMIT 2048)
set(ATTSIM_CROSS_BUDGET_float "data=0;bss=0")
set(ATTSIM_CROSS_BUDGET_double "data=0;bss=0")
set(ATTSIM_CROSS_GOAL_float "")
set(ATTSIM_CROSS_GOAL_double "")
set(ATTSIM_CROSS_PAINTED_LIMIT "")
set(ATTSIM_CROSS_PAINTED_GOAL "")
set(ATTSIM_CROSS_CLOSED_LOOP OFF)
set(ATTSIM_CROSS_CLOSED_LOOP_BUDGET "")
set(ATTSIM_CROSS_IGRF_BUDGET_float "data=0;bss=0")
set(ATTSIM_CROSS_IGRF_BUDGET_double "data=0;bss=0")
set(ATTSIM_CROSS_PASSIVE_BUDGET_float "data=0;bss=0")
set(ATTSIM_CROSS_PASSIVE_BUDGET_double "data=0;bss=0")
set(ATTSIM_CROSS_IGRF_SIM_BUDGET_float "data=0;bss=0")
set(ATTSIM_CROSS_IGRF_SIM_BUDGET_double "data=0;bss=0")

if(ATTSIM_CROSS_TARGET STREQUAL "cortex-m4f")
  set(ATTSIM_CROSS_SCALARS float)
  set(ATTSIM_CROSS_BAREMETAL ON)
  set(ATTSIM_CROSS_QEMU_MACHINE mps2-an386)
  set(ATTSIM_CROSS_FORBID_DOUBLE ON)
  # Every goal but text is met and enforced: state, the step's call-graph stack and the painted stack
  # (which includes libm's sinf/cosf frames on an inclined orbit). Text: the compensated state update,
  # its norm check, the unit read-out of q and the correction to unit norm through the error term took
  # the firmware past the goal (8467 B now: docs/integration.md, Findings 6), so the enforced budget is 8576 B, within
  # the 512 B the product allows above the 8192 B goal.
  set(ATTSIM_CROSS_GOAL_float "text=8192;state=256;stack=512")
  set(ATTSIM_CROSS_BUDGET_float "text=8576;data=0;bss=0;state=256;stack=512")
  set(ATTSIM_CROSS_PAINTED_GOAL 512)
  set(ATTSIM_CROSS_PAINTED_LIMIT 512)
  # The closed-loop configuration's own row (the standard models plus the two command inputs; 9336 B
  # of text now).
  set(ATTSIM_CROSS_CLOSED_LOOP ON)
  set(ATTSIM_CROSS_CLOSED_LOOP_BUDGET "text=9472;data=0;bss=0;state=288;stack=512")
  # The IGRF configuration (IGRF-14 to degree 13, C API): ~21 KiB of coefficient tables in flash.
  set(ATTSIM_CROSS_IGRF_BUDGET_float "text=24576;data=0;bss=0;state=1024;stack=512")
  # The passive-magnetic program (rods, eddy currents; its own row "rods"): 12.3 KiB text (12572 B now;
  # docs/integration.md, Findings 6), the state within its C storage
  # (attsim_passive_sim_f, 1088 B), 704 B stack.
  set(ATTSIM_CROSS_PASSIVE_BUDGET_float "text=12800;data=0;bss=0;state=1088;stack=704")
  # The standard simulator in IGRF-14 (its own row "igrf13_sim"): the tables and the simulator, the state
  # within its C storage (attsim_igrf_sim_f, 1216 B), the step's stack with the field evaluation below it.
  set(ATTSIM_CROSS_IGRF_SIM_BUDGET_float "text=32768;data=0;bss=0;state=1216;stack=768")
elseif(ATTSIM_CROSS_TARGET STREQUAL "cortex-m7")
  set(ATTSIM_CROSS_SCALARS double)
  set(ATTSIM_CROSS_BAREMETAL ON)
  set(ATTSIM_CROSS_QEMU_MACHINE mps2-an500)
elseif(ATTSIM_CROSS_TARGET STREQUAL "cortex-m0plus")
  set(ATTSIM_CROSS_SCALARS float)
  set(ATTSIM_CROSS_BAREMETAL ON)
elseif(ATTSIM_CROSS_TARGET STREQUAL "aarch64-linux-gnu" OR ATTSIM_CROSS_TARGET STREQUAL "arm-linux-gnueabihf")
  set(ATTSIM_CROSS_SCALARS float double)
else()
  message(FATAL_ERROR "attsim: unknown ATTSIM_CROSS_TARGET '${ATTSIM_CROSS_TARGET}' (cortex-m4f, cortex-m7, "
                      "cortex-m0plus, aarch64-linux-gnu, arm-linux-gnueabihf)")
endif()
