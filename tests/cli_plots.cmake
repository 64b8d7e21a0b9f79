# scripts/plot-results on a finished run (the small deck's, from cli_two_ranks) writes its
# energy and tracked plots, and a comparison of two runs, as PNG files; on that run's histories
# with a sensors.csv written here (in WORK), the load against the CMOD or two named columns,
# and clear errors for a missing sensors.csv or an unknown column.
cmake_minimum_required(VERSION 3.21)
# Fails unless the PNG file `png` is there.
function(expect_png png)
  file(READ "${png}" header LIMIT 8 HEX)
  if(NOT header STREQUAL "89504e470d0a1a0a")
    message(FATAL_ERROR "${png} is not a PNG (${header})")
  endif()
endfunction()
file(REMOVE "${RUN}/energy.png" "${RUN}/tracked.png" "${OUT}")
execute_process(COMMAND "${SCRIPT}" "${RUN}" "${RUN}" "--compare=${OUT}"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "plot-results: exit ${status}\n${out}${err}")
endif()
foreach(png "${RUN}/energy.png" "${RUN}/tracked.png" "${OUT}")
  expect_png("${png}")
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
if(EXISTS "${RUN}/sensors.png")
  message(FATAL_ERROR "a run without sensors.csv got a sensors.png")
endif()

# A notched beam's sensors: the platen's reaction "load" pushes down (fy < 0), peaks at 1500 N
# at a CMOD of 30 um and softens; the supports' reaction "support" pushes up.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/beam" "${WORK}/arc")
foreach(folder beam arc)
  file(COPY "${RUN}/energy.csv" "${RUN}/tracked.csv" DESTINATION "${WORK}/${folder}")
endforeach()
file(WRITE "${WORK}/beam/sensors.csv"
     "time,load:fx,load:fy,load:m,support:fx,support:fy,support:m,cmod:du,cmod:dv,cmod:opening,cracks:broken,cracks:length,cracks:max_opening\n"
     "0,0,0,0,0,0,0,0,0,0,0,0,0\n"
     "1e-3,0,-900,0,0,900,0,1e-5,0,1e-5,0,0,0\n"
     "2e-3,0,-1500,0,0,1500,0,3e-5,0,3e-5,4,0.004,2e-5\n"
     "3e-3,0,-700,0,0,700,0,6e-5,0,6e-5,9,0.009,5e-5\n")
# Arc-length control: a load_factor column right after time.
file(WRITE "${WORK}/arc/sensors.csv"
     "time,load_factor,load:fx,load:fy,load:m,cmod:du,cmod:dv,cmod:opening\n"
     "0,0,0,0,0,0,0,0\n"
     "1,0.5,0,-450,0,1e-5,0,1e-5\n"
     "2,0.8,0,-720,0,2e-5,0,2e-5\n")

# Fails naming `what` unless plot-results on `folder` with the further arguments succeeds,
# prints a line matching `expected` and leaves a sensors.png there.
function(expect_sensor_plot what expected folder)
  file(REMOVE "${folder}/sensors.png")
  execute_process(COMMAND "${SCRIPT}" "${folder}" ${ARGN} RESULT_VARIABLE status
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0 OR NOT out MATCHES "${expected}")
    message(FATAL_ERROR "${what}: exit ${status}\n${out}${err}")
  endif()
  expect_png("${folder}/sensors.png")
endfunction()
expect_sensor_plot("the default load-CMOD plot"
                   "sensors.png: -load:fy against cmod:opening \\(4 rows; largest -load:fy 1500 at cmod:opening 3e-05\\)"
                   "${WORK}/beam")
expect_sensor_plot("the load-CMOD plot of an arc-length run"
                   "sensors.png: -load:fy against cmod:opening \\(3 rows; largest -load:fy 720 at cmod:opening 2e-05\\)"
                   "${WORK}/arc")
# Named columns are drawn as written.
expect_sensor_plot("plot-results --x --y"
                   "support:fy against cmod:opening \\(4 rows; largest support:fy 1500 at cmod:opening 3e-05\\)"
                   "${WORK}/beam" --x cmod:opening --y support:fy)
expect_sensor_plot("plot-results --y load_factor" "largest load_factor 0.8 at cmod:opening 2e-05"
                   "${WORK}/arc" --x cmod:opening --y load_factor)
# An unknown column is named, with the columns there are; a folder without sensors.csv is named.
execute_process(COMMAND "${SCRIPT}" "${WORK}/beam" --x cmod:opening --y supprt:fy
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(status EQUAL 0 OR NOT err MATCHES "sensors.csv has no column \"supprt:fy\" \\(--y\\); its columns are: time, load:fx, load:fy, load:m, support:fx, support:fy")
  message(FATAL_ERROR "an unknown column must be refused: exit ${status}, ${out}${err}")
endif()
execute_process(COMMAND "${SCRIPT}" "${RUN}" --y load:fy RESULT_VARIABLE status
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(status EQUAL 0 OR NOT err MATCHES "has no sensors.csv")
  message(FATAL_ERROR "a folder without sensors.csv must be refused: exit ${status}, ${out}${err}")
endif()
