# Every deck shipped in inputs/ validates and builds its lattice (it runs in a scratch folder).
cmake_minimum_required(VERSION 3.21)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(GLOB decks "${INPUTS}/*.xml")
foreach(deck IN LISTS decks)
  execute_process(COMMAND "${FRACSIM}" "--xml=${deck}" WORKING_DIRECTORY "${WORK}"
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${deck}: exit ${status}\n${out}${err}")
  endif()
  message(STATUS "${out}")
endforeach()
