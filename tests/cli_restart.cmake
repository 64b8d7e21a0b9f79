# Checkpoint and restart of an explicit run with fracture and contact (the reduced scabbing
# deck): a run stopped by SIGTERM and restarted from its checkpoint ends with the same
# energy.csv, tracked.csv and links.csv, byte for byte, as the run that was never stopped, and so
# does a restart from a periodic checkpoint. Bad restarts are refused with the option named.
cmake_minimum_required(VERSION 3.21)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(READ "${DECK}" deck)
string(REPLACE "<Parameter name=\"Interval\" type=\"int\" value=\"125\"/>"
       "<Parameter name=\"Interval\" type=\"int\" value=\"125\"/>\n    <Parameter name=\"Checkpoint Interval\" type=\"int\" value=\"1000\"/>"
       deck "${deck}")
if(NOT deck MATCHES "Checkpoint Interval")
  message(FATAL_ERROR "the deck has no Output/Interval of 125 to add the checkpoints to")
endif()
file(WRITE "${WORK}/deck.xml" "${deck}")
function(run)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE status
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(status "${status}" PARENT_SCOPE)
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()
function(expect_same_histories what)
  foreach(file energy.csv tracked.csv links.csv)
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK}/full/${file}"
                            "${WORK}/results/scabbing/${file}" RESULT_VARIABLE different)
    if(different)
      message(FATAL_ERROR "${what}: ${file} differs from the uninterrupted run's")
    endif()
  endforeach()
endfunction()

run("${FRACSIM}" --xml=deck.xml --quiet)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the uninterrupted run failed: ${out}${err}")
endif()
file(RENAME "${WORK}/results/scabbing" "${WORK}/full")

# A periodic checkpoint (after step 2000 of 2500) of a finished run.
file(COPY "${WORK}/full/" DESTINATION "${WORK}/results/scabbing")
run("${FRACSIM}" --xml=deck.xml --quiet --restart=results/scabbing/checkpoint.h5)
if(NOT status EQUAL 0 OR NOT out MATCHES "restarting after step 2000 \\(t = 0.0004 s\\)")
  message(FATAL_ERROR "the restart from the periodic checkpoint failed: ${out}${err}")
endif()
expect_same_histories("restarted after step 2000")

# Stopped by SIGTERM: the checkpoint it writes when it stops.
file(REMOVE_RECURSE "${WORK}/results")
run(timeout --preserve-status -s TERM 1 "${FRACSIM}" --xml=deck.xml --quiet)
if(status EQUAL 0)
  message(STATUS "the run ended before SIGTERM; nothing to restart")
else()
  if(NOT status EQUAL 143 OR NOT err MATCHES "go on with --restart=results/scabbing.failed/checkpoint.h5")
    message(FATAL_ERROR "exit ${status}, no restart hint: ${err}")
  endif()
  # A restart that fails (here: a deck with another time step) loses nothing: the checkpoint is
  # still in results/scabbing.failed.
  string(REPLACE "<Parameter name=\"Time Step\" type=\"double\" value=\"2.0e-7\"/>"
         "<Parameter name=\"Time Step\" type=\"double\" value=\"1.0e-7\"/>" finer "${deck}")
  file(WRITE "${WORK}/finer.xml" "${finer}")
  run("${FRACSIM}" --xml=finer.xml --quiet --restart=results/scabbing.failed/checkpoint.h5)
  if(NOT status EQUAL 1 OR NOT err MATCHES "--restart: the checkpoint belongs to a run of 2500 steps of 2e-07 s; this deck gives 5000 steps of 1e-07 s"
     OR NOT EXISTS "${WORK}/results/scabbing.failed/checkpoint.h5")
    message(FATAL_ERROR "a restart with another time step: exit ${status}, ${err}")
  endif()
  run("${FRACSIM}" --xml=deck.xml --quiet --restart=results/scabbing.failed/checkpoint.h5)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "the restart after SIGTERM failed: ${out}${err}")
  endif()
  expect_same_histories("stopped by SIGTERM and restarted")
endif()

# Bad restarts: no such file, not a checkpoint, another lattice.
run("${FRACSIM}" --xml=deck.xml --quiet --restart=nowhere.h5)
if(NOT status EQUAL 1 OR NOT err MATCHES "--restart: cannot read the checkpoint 'nowhere.h5'")
  message(FATAL_ERROR "a missing checkpoint: exit ${status}, ${err}")
endif()
run("${FRACSIM}" --xml=deck.xml --quiet --restart=deck.xml)
if(NOT status EQUAL 1 OR NOT err MATCHES "--restart: 'deck.xml' is not an HDF5 checkpoint")
  message(FATAL_ERROR "a file that is not a checkpoint: exit ${status}, ${err}")
endif()
string(REPLACE "{0.0, 0.0, 0.4, 0.1}" "{0.0, 0.0, 0.4, 0.12}" taller "${deck}")
file(WRITE "${WORK}/taller.xml" "${taller}")
run("${FRACSIM}" --xml=taller.xml --quiet --restart=full/checkpoint.h5)
if(NOT status EQUAL 1 OR NOT err MATCHES "--restart: the checkpoint 'full/checkpoint.h5' holds [0-9]+ cells and [0-9]+ links; the deck's lattice has")
  message(FATAL_ERROR "a checkpoint of another lattice: exit ${status}, ${err}")
endif()
