# SIGTERM stops a run cleanly: exit status 143, a message naming the step reached, every step up
# to it in the histories of DIR.failed (tracked rows at every step, the stopped step's energy row
# written even off the Interval), and the earlier results in DIR untouched.
cmake_minimum_required(VERSION 3.21)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/results/impulse_elastic")
file(WRITE "${WORK}/results/impulse_elastic/earlier.txt" "an earlier run's results\n")
file(WRITE "${WORK}/results/impulse_elastic/.fracsim-results" "") # fracsim made it
execute_process(COMMAND timeout --preserve-status -s TERM 3 "${FRACSIM}" "--xml=${DECK}" --quiet
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE status OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT status EQUAL 143)
  message(FATAL_ERROR "exit ${status} instead of 143 (128 + SIGTERM)\n${out}${err}")
endif()
if(NOT err MATCHES "Energy Decaying: stopped by SIGTERM after step ([0-9]+) of 4000 \\(t = [0-9.e+-]+ s\\); the state there is the last output, and the outputs are kept in results/impulse_elastic.failed")
  message(FATAL_ERROR "no stop message:\n${err}")
endif()
set(step ${CMAKE_MATCH_1})
file(STRINGS "${WORK}/results/impulse_elastic.failed/tracked.csv" tracked)
list(LENGTH tracked rows)
math(EXPR expected "${step} + 2") # the header and steps 0 to step
if(NOT rows EQUAL expected)
  message(FATAL_ERROR "tracked.csv has ${rows} lines, expected ${expected} for step ${step}")
endif()
file(STRINGS "${WORK}/results/impulse_elastic.failed/energy.csv" energy)
list(LENGTH energy rows)
# the header, steps 0, 10, ... up to step, and step itself when it is not one of them
math(EXPR expected "${step} / 10 + 2")
math(EXPR remainder "${step} % 10")
if(NOT remainder EQUAL 0)
  math(EXPR expected "${expected} + 1")
endif()
if(NOT rows EQUAL expected)
  message(FATAL_ERROR "energy.csv has ${rows} lines, expected ${expected} for step ${step}")
endif()
file(READ "${WORK}/results/impulse_elastic/earlier.txt" earlier)
if(NOT earlier STREQUAL "an earlier run's results\n")
  message(FATAL_ERROR "the earlier results changed")
endif()
