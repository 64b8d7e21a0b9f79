# Checkpoint and restart of a run with fracture and contact (the reduced scabbing deck, under
# central differences or, with tests/data/restart_newmark.xml, Newmark): a run stopped by SIGTERM
# and restarted from its checkpoint ends with the same energy.csv, tracked.csv and links.csv,
# byte for byte, as the run that was never stopped, and so does a restart from a periodic
# checkpoint (after step RESTART_STEP; the deck's own Checkpoint Interval, or 1000 steps added).
# Sensors of every type are added to the deck: sensors.csv continues byte for byte too.
# With MPIEXEC the periodic checkpoint is also restarted on 2 ranks: the same tracked
# displacements and broken links. Bad restarts are refused with the option named.
cmake_minimum_required(VERSION 3.21)
include(${CMAKE_CURRENT_LIST_DIR}/fields_series.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/run_in_work.cmake)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(ENV{OMPI_ALLOW_RUN_AS_ROOT} 1)
set(ENV{OMPI_ALLOW_RUN_AS_ROOT_CONFIRM} 1)
file(READ "${DECK}" deck)
if(NOT deck MATCHES "Checkpoint Interval")
  string(REPLACE "<Parameter name=\"Interval\" type=\"int\" value=\"125\"/>"
         "<Parameter name=\"Interval\" type=\"int\" value=\"125\"/>\n    <Parameter name=\"Checkpoint Interval\" type=\"int\" value=\"1000\"/>"
         deck "${deck}")
  if(NOT deck MATCHES "Checkpoint Interval")
    message(FATAL_ERROR "the deck has no Output/Interval of 125 to add the checkpoints to")
  endif()
endif()
# A sensor of each type (the decks are 0.4 m x 0.1 m beams on a "left support" and a "right
# support").
string(REPLACE "<ParameterList name=\"Output\">" "<ParameterList name=\"Output\">
    <ParameterList name=\"Sensors\">
      <ParameterList name=\"left\"><Parameter name=\"Type\" type=\"string\" value=\"Reaction\"/>
        <Parameter name=\"Condition\" type=\"string\" value=\"left support\"/></ParameterList>
      <ParameterList name=\"bottom\"><Parameter name=\"Type\" type=\"string\" value=\"Displacement\"/>
        <Parameter name=\"Point\" type=\"Array(double)\" value=\"{0.2, 0.001}\"/></ParameterList>
      <ParameterList name=\"cmod\"><Parameter name=\"Type\" type=\"string\" value=\"Opening\"/>
        <Parameter name=\"Points\" type=\"Array(double)\" value=\"{0.19, 0.001, 0.21, 0.001}\"/></ParameterList>
      <ParameterList name=\"cracks\"><Parameter name=\"Type\" type=\"string\" value=\"Cracks\"/></ParameterList>
    </ParameterList>" deck "${deck}")
if(NOT deck MATCHES "name=\"Directory\" type=\"string\" value=\"([^\"]+)\"")
  message(FATAL_ERROR "the deck names no Output/Directory")
endif()
set(results "${CMAKE_MATCH_1}")
file(WRITE "${WORK}/deck.xml" "${deck}")
# Fails naming `what` unless each of the files is byte for byte the uninterrupted run's.
function(expect_same_files what)
  foreach(file ${ARGN})
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK}/full/${file}"
                            "${WORK}/${results}/${file}" RESULT_VARIABLE different)
    if(different)
      message(FATAL_ERROR "${what}: ${file} differs from the uninterrupted run's")
    endif()
  endforeach()
endfunction()
function(expect_same_histories what)
  expect_same_files("${what}" energy.csv tracked.csv sensors.csv links.csv)
  # fields.xdmf is one time series, the same steps as the uninterrupted run's, and every file it
  # points into is there.
  expect_one_fields_series("${what}" "${WORK}/full" "${WORK}/${results}")
endfunction()

run("${FRACSIM}" --xml=deck.xml --quiet)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the uninterrupted run failed: ${out}${err}")
endif()
file(RENAME "${WORK}/${results}" "${WORK}/full")

# The last periodic checkpoint of a finished run.
file(COPY "${WORK}/full/" DESTINATION "${WORK}/${results}")
run("${FRACSIM}" --xml=deck.xml --quiet --restart=${results}/checkpoint.h5)
if(NOT status EQUAL 0 OR NOT out MATCHES "restarting after step ${RESTART_STEP} ")
  message(FATAL_ERROR "the restart from the periodic checkpoint failed: ${out}${err}")
endif()
expect_same_histories("restarted after step ${RESTART_STEP}")

# The same checkpoint restarted on 2 ranks: every node's update is computed as on 1 rank.
if(MPIEXEC)
  file(REMOVE_RECURSE "${WORK}/${results}")
  file(COPY "${WORK}/full/" DESTINATION "${WORK}/${results}")
  run(${MPIEXEC} -n 2 --oversubscribe "${FRACSIM}" --xml=deck.xml --quiet
      --restart=${results}/checkpoint.h5)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "the restart on 2 ranks failed: ${out}${err}")
  endif()
  expect_same_files("restarted on 2 ranks" tracked.csv links.csv)
  # The sensors but the reactions, which 2 ranks sum in another order, are the same numbers.
  foreach(tree full ${results})
    file(STRINGS "${WORK}/${tree}/sensors.csv" rows)
    set(kept "")
    foreach(row IN LISTS rows)
      string(REGEX REPLACE "^([^,]*),[^,]*,[^,]*,[^,]*," "\\1," row "${row}")
      list(APPEND kept "${row}")
    endforeach()
    set(sensors_${tree} "${kept}")
  endforeach()
  if(NOT sensors_full STREQUAL sensors_${results})
    message(FATAL_ERROR "restarted on 2 ranks: sensors.csv differs from the uninterrupted run's")
  endif()
endif()

# Stopped by SIGTERM: the checkpoint it writes when it stops.
# A signal that comes before the program installed its handlers (a slow start, as under the
# sanitizers) kills it silently: then try again, later.
foreach(delay 1 5 25)
  file(REMOVE_RECURSE "${WORK}/results")
  run(timeout --preserve-status -s TERM ${delay} "${FRACSIM}" --xml=deck.xml --quiet)
  if(NOT (status EQUAL 143 AND err STREQUAL ""))
    break()
  endif()
  message(STATUS "SIGTERM after ${delay} s came before the run started; again, later")
endforeach()
if(status EQUAL 0)
  message(STATUS "the run ended before SIGTERM; nothing to restart")
else()
  if(NOT status EQUAL 143 OR NOT err MATCHES "go on with --restart=${results}.failed/checkpoint.h5")
    message(FATAL_ERROR "exit ${status}, no restart hint: ${err}")
  endif()
  # A restart that is refused (here: a deck with another Final Time, so another Time Integrator
  # list) loses nothing: the checkpoint is still in DIR.failed.
  string(REGEX REPLACE "(name=\"Final Time\" type=\"double\" value=\")([^\"]+)\""
         "\\11\\2\"" longer "${deck}") # a 1 before the Final Time: more steps
  file(WRITE "${WORK}/longer.xml" "${longer}")
  run("${FRACSIM}" --xml=longer.xml --quiet --restart=${results}.failed/checkpoint.h5)
  if(NOT status EQUAL 1 OR NOT err MATCHES "--restart: the checkpoint '${results}.failed/checkpoint.h5' was written under another Time Integrator than this deck's"
     OR NOT EXISTS "${WORK}/${results}.failed/checkpoint.h5")
    message(FATAL_ERROR "a restart with another number of steps: exit ${status}, ${err}")
  endif()
  run("${FRACSIM}" --xml=deck.xml --quiet --restart=${results}.failed/checkpoint.h5)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "the restart after SIGTERM failed: ${out}${err}")
  endif()
  expect_same_histories("stopped by SIGTERM and restarted")
endif()

# Bad restarts: no such file, not a checkpoint, another scheme, other sensors, another lattice.
# Each exits 1 with a message matching `pattern`.
function(expect_refused what deck checkpoint pattern)
  run("${FRACSIM}" --xml=${deck} --quiet --restart=${checkpoint})
  if(NOT status EQUAL 1 OR NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "${what}: exit ${status}, ${err}")
  endif()
endfunction()
expect_refused("a missing checkpoint" deck.xml nowhere.h5
               "--restart: cannot read the checkpoint 'nowhere.h5'")
expect_refused("a file that is not a checkpoint" deck.xml deck.xml
               "--restart: 'deck.xml' is not an HDF5 checkpoint")
# OTHER_SCHEME: the scheme the deck is switched to (Energy Decaying unless told).
if(NOT DEFINED OTHER_SCHEME)
  set(OTHER_SCHEME "Energy Decaying")
endif()
string(REPLACE "value=\"${SCHEME}\"" "value=\"${OTHER_SCHEME}\"" other "${deck}")
file(WRITE "${WORK}/other_scheme.xml" "${other}")
expect_refused("a checkpoint of another scheme" other_scheme.xml full/checkpoint.h5
               "--restart: the checkpoint 'full/checkpoint.h5' was written by a ${SCHEME} run; the deck's Time Integrator/Type is ${OTHER_SCHEME}")
string(REPLACE "<ParameterList name=\"cracks\">" "<ParameterList name=\"crack\">" renamed "${deck}")
file(WRITE "${WORK}/other_sensors.xml" "${renamed}")
expect_refused("a deck with other sensors" other_sensors.xml full/checkpoint.h5
               "--restart: the run continued wrote no sensors.csv with the columns of this deck's Output/Sensors")
string(REPLACE "{0.0, 0.0, 0.4, 0.1}" "{0.0, 0.0, 0.4, 0.12}" taller "${deck}")
file(WRITE "${WORK}/taller.xml" "${taller}")
expect_refused("a checkpoint of another lattice" taller.xml full/checkpoint.h5
               "--restart: the checkpoint 'full/checkpoint.h5' holds [0-9]+ cells and [0-9]+ links; the deck's lattice has")
