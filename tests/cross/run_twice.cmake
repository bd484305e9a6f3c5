# run_twice.cmake — runs a target program twice and checks that it passes and prints exactly the same
# output both times (the golden checkers print every result bit's digest: same output = bit-identical).
#   cmake -DRUN="prog|arg|..." -DOUTPUT=<file> -P run_twice.cmake
# RUN separates arguments with '|'. The first run's output is kept in OUTPUT (read by check_image.py --table).
if(NOT RUN OR NOT OUTPUT)
  message(FATAL_ERROR "run_twice.cmake: pass -DRUN=<prog|args> and -DOUTPUT=<file>")
endif()
string(REPLACE "|" ";" command "${RUN}")

foreach(run 1 2)
  # stdout and stderr together (qemu's semihosting console writes to stderr).
  execute_process(COMMAND ${command} OUTPUT_VARIABLE out${run} ERROR_VARIABLE out${run}
                  RESULT_VARIABLE rc${run} TIMEOUT 600)
  if(NOT rc${run} STREQUAL "0")
    message("${out${run}}")
    message(FATAL_ERROR "run ${run} of ${command} failed (exit status ${rc${run}})")
  endif()
endforeach()
message("${out1}")
if(NOT out1 STREQUAL out2)
  message("second run:\n${out2}")
  message(FATAL_ERROR "the second run printed something else: results are not reproducible")
endif()
file(WRITE "${OUTPUT}" "${out1}")
message("second run: identical output, results bit-identical between runs")
