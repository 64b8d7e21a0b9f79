# scripts/plot-results on a finished run (the small deck's, from cli_two_ranks) writes its
# energy and tracked plots, and a comparison of two runs, as PNG files.
cmake_minimum_required(VERSION 3.21)
file(REMOVE "${RUN}/energy.png" "${RUN}/tracked.png" "${OUT}")
execute_process(COMMAND "${SCRIPT}" "${RUN}" "${RUN}" "--compare=${OUT}"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "plot-results: exit ${status}\n${out}${err}")
endif()
foreach(png "${RUN}/energy.png" "${RUN}/tracked.png" "${OUT}")
  file(READ "${png}" header LIMIT 8 HEX)
  if(NOT header STREQUAL "89504e470d0a1a0a")
    message(FATAL_ERROR "${png} is not a PNG (${header})")
  endif()
endforeach()
# --release measures what is left above the high-pass frequency after a time, per period.
execute_process(COMMAND "${SCRIPT}" "${RUN}" "--compare=${OUT}" "--release=0" "--high-pass=1e6"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0 OR NOT out MATCHES "low frequency [0-9]+ Hz; r.m.s. vertical velocity above 1000000 Hz per period")
  message(FATAL_ERROR "plot-results --release: exit ${status}\n${out}${err}")
endif()
execute_process(COMMAND "${SCRIPT}" "${RUN}/no-such-folder" RESULT_VARIABLE status
                ERROR_VARIABLE err)
if(status EQUAL 0 OR NOT err MATCHES "has no energy.csv")
  message(FATAL_ERROR "a folder without results must be refused: exit ${status}, ${err}")
endif()
