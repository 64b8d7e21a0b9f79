# Progress goes to standard error: the last report names the final step; --quiet silences it and
# leaves standard output (what the run did) as it was.
cmake_minimum_required(VERSION 3.21)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND "${FRACSIM}" "--xml=${DECK}" WORKING_DIRECTORY "${WORK}"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "exit ${status}\n${out}${err}")
endif()
if(NOT err MATCHES "fracsim: step 100/100 \\(100 %\\), t = 1e-05 of 1e-05 s, [0-9.e+]+ steps/s, took")
  message(FATAL_ERROR "no final progress report on standard error:\n${err}")
endif()
execute_process(COMMAND "${FRACSIM}" "--xml=${DECK}" --quiet WORKING_DIRECTORY "${WORK}"
                RESULT_VARIABLE status OUTPUT_VARIABLE quietOut ERROR_VARIABLE quietErr)
if(NOT status EQUAL 0 OR NOT quietErr STREQUAL "")
  message(FATAL_ERROR "--quiet: exit ${status}, standard error:\n${quietErr}")
endif()
# The lattice's build time is the only line that may differ.
string(REGEX REPLACE "built in [0-9.e+-]+ s" "" out "${out}")
string(REGEX REPLACE "built in [0-9.e+-]+ s" "" quietOut "${quietOut}")
if(NOT quietOut STREQUAL out)
  message(FATAL_ERROR "--quiet changed standard output:\n${quietOut}\nversus\n${out}")
endif()
