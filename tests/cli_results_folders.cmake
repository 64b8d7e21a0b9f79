# fracsim replaces only the results folders it made, one run at a time (issue 23, classes 3 and
# 4): a user's folder named as Output/Directory, or a user's DIR.previous, survives and the run is
# refused (exit 1) before it starts; so are ".", "..", the working directory and its ancestors.
# While a run goes, a second run into its folder is refused at once naming the folder; a run
# killed by SIGKILL leaves no lock behind, and the next run replaces its staging folder.
cmake_minimum_required(VERSION 3.21)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(READ "${DECK}" deck)
function(run name directory)
  string(REPLACE "value=\"results/small\"" "value=\"${directory}\"" text "${deck}")
  file(WRITE "${WORK}/${name}.xml" "${text}")
  execute_process(COMMAND "${FRACSIM}" --xml=${name}.xml --quiet WORKING_DIRECTORY "${WORK}"
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(status "${status}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()
function(expect_refused what pattern)
  if(NOT status EQUAL 1 OR NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "${what}: exit ${status}, ${err}")
  endif()
endfunction()
function(expect_file path text)
  if(NOT EXISTS "${WORK}/${path}")
    message(FATAL_ERROR "${path} is gone")
  endif()
  file(READ "${WORK}/${path}" content)
  if(NOT content STREQUAL "${text}")
    message(FATAL_ERROR "${path} changed")
  endif()
endfunction()

# A folder of fracsim's own is replaced: twice into results/small.
foreach(time 1 2)
  run(good results/small)
  if(NOT status EQUAL 0 OR NOT EXISTS "${WORK}/results/small/.fracsim-results")
    message(FATAL_ERROR "run ${time} into results/small: exit ${status}, ${err}")
  endif()
endforeach()
if(EXISTS "${WORK}/results/small.lock" OR EXISTS "${WORK}/results/small.previous")
  message(FATAL_ERROR "a finished run left its lock or DIR.previous behind")
endif()

# The user's own folder, non-empty, is neither emptied nor replaced.
file(WRITE "${WORK}/mine/notes.txt" "my notes\n")
run(mine mine)
expect_refused("a user's folder" "Output/Directory: 'mine' holds files that fracsim did not write")
expect_file(mine/notes.txt "my notes\n")
if(EXISTS "${WORK}/mine.running" OR EXISTS "${WORK}/mine.lock")
  message(FATAL_ERROR "a refused run left mine.running or mine.lock")
endif()
# An empty folder is taken.
file(MAKE_DIRECTORY "${WORK}/empty")
run(empty empty)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "an empty folder: exit ${status}, ${err}")
endif()

# The user's DIR.previous (or DIR.failed) survives.
foreach(suffix previous failed)
  file(WRITE "${WORK}/results/small.${suffix}/keep.txt" "mine\n")
  run(good results/small)
  expect_refused("a user's small.${suffix}" "'results/small.${suffix}' holds files that fracsim did not write")
  expect_file(results/small.${suffix}/keep.txt "mine\n")
  file(REMOVE_RECURSE "${WORK}/results/small.${suffix}")
endforeach()

# The working directory and its ancestors.
foreach(directory . .. ./ results/.. "${WORK}" /)
  run(here "${directory}")
  expect_refused("Directory '${directory}'" "is the working directory or one of its ancestors")
endforeach()
if(NOT EXISTS "${WORK}/results/small/.fracsim-results")
  message(FATAL_ERROR "a refused run touched results/small")
endif()

# Two runs into one folder: the long deck runs in the background while a second one starts.
file(READ "${LONG_DECK}" long)
if(NOT long MATCHES "name=\"Directory\" type=\"string\" value=\"([^\"]+)\"")
  message(FATAL_ERROR "the long deck names no Output/Directory")
endif()
set(shared "${CMAKE_MATCH_1}")
file(WRITE "${WORK}/long.xml" "${long}")
execute_process(COMMAND sh -c "\"${FRACSIM}\" --xml=long.xml --quiet >first.log 2>&1 & echo $! >first.pid"
                WORKING_DIRECTORY "${WORK}")
file(READ "${WORK}/first.pid" pid)
string(STRIP "${pid}" pid)
foreach(attempt RANGE 300)
  if(EXISTS "${WORK}/${shared}.running/.fracsim-results")
    break()
  endif()
  execute_process(COMMAND sleep 0.1)
endforeach()
run(second "${shared}")
execute_process(COMMAND kill -0 ${pid} RESULT_VARIABLE gone)
if(gone)
  file(READ "${WORK}/first.log" log)
  message(FATAL_ERROR "the first run ended before the second started: ${log}")
endif()
expect_refused("a second run into ${shared}"
               "Output/Directory: another run is writing into '${shared}' \\(it holds the lock '${shared}.lock'\\)")
# SIGKILL: the lock goes with the process; the next run takes the folder.
execute_process(COMMAND kill -KILL ${pid})
foreach(attempt RANGE 50)
  run(third "${shared}")
  if(NOT err MATCHES "another run is writing")
    break()
  endif()
  execute_process(COMMAND sleep 0.1) # until the killed process is gone
endforeach()
if(NOT status EQUAL 0 OR NOT EXISTS "${WORK}/${shared}/.fracsim-results"
   OR EXISTS "${WORK}/${shared}.running" OR EXISTS "${WORK}/${shared}.lock")
  message(FATAL_ERROR "the run after a killed one: exit ${status}, ${err}")
endif()
