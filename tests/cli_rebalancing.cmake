# Rebalancing (docs/parallel.md): the reduced scabbing deck on 2 ranks, repartitioned at the end of
# every window of 300 steps (Imbalance Factor 1 and Least Gain 0, so that it always does),
# writes the same links.csv and tracked.csv, byte for byte, as the run that never repartitions,
# the same sensors (reactions, summed over other ranks' rows, to round-off), and one fields.xdmf
# series of the same steps whose files are all there. A checkpoint written after repartitions
# restarts to the same results; on one rank nothing is repartitioned; a Static deck refuses it.
cmake_minimum_required(VERSION 3.21)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(ENV{OMPI_ALLOW_RUN_AS_ROOT} 1)
set(ENV{OMPI_ALLOW_RUN_AS_ROOT_CONFIRM} 1)
file(READ "${DECK}" deck)
# A support under the impact, across the cut between the ranks, whose cells change owner.
string(REPLACE "<ParameterList name=\"right support\">" "<ParameterList name=\"middle support\">
      <Parameter name=\"Region\" type=\"Array(double)\" value=\"{0.18, 0.0, 0.22, 0.006}\"/>
      <Parameter name=\"Dofs\" type=\"string\" value=\"v\"/>
    </ParameterList>
    <ParameterList name=\"right support\">" deck "${deck}")
string(REPLACE "<ParameterList name=\"Output\">" "<ParameterList name=\"Output\">
    <Parameter name=\"Checkpoint Interval\" type=\"int\" value=\"1000\"/>
    <ParameterList name=\"Sensors\">
      <ParameterList name=\"left\"><Parameter name=\"Type\" type=\"string\" value=\"Reaction\"/>
        <Parameter name=\"Condition\" type=\"string\" value=\"left support\"/></ParameterList>
      <ParameterList name=\"middle\"><Parameter name=\"Type\" type=\"string\" value=\"Reaction\"/>
        <Parameter name=\"Condition\" type=\"string\" value=\"middle support\"/></ParameterList>
      <ParameterList name=\"bottom\"><Parameter name=\"Type\" type=\"string\" value=\"Displacement\"/>
        <Parameter name=\"Point\" type=\"Array(double)\" value=\"{0.2, 0.001}\"/></ParameterList>
      <ParameterList name=\"cracks\"><Parameter name=\"Type\" type=\"string\" value=\"Cracks\"/></ParameterList>
    </ParameterList>" deck "${deck}")
if(NOT deck MATCHES "name=\"Directory\" type=\"string\" value=\"([^\"]+)\"")
  message(FATAL_ERROR "the deck names no Output/Directory")
endif()
set(results "${CMAKE_MATCH_1}")
file(WRITE "${WORK}/plain.xml" "${deck}")
string(REGEX REPLACE "</ParameterList>[ \t\r\n]*$" "  <ParameterList name=\"Rebalancing\">
    <Parameter name=\"Enabled\" type=\"bool\" value=\"true\"/>
    <Parameter name=\"Window\" type=\"int\" value=\"300\"/>
    <Parameter name=\"Imbalance Factor\" type=\"double\" value=\"1.0\"/>
    <Parameter name=\"Least Gain\" type=\"double\" value=\"0.0\"/>
  </ParameterList>
</ParameterList>
" rebalanced "${deck}")
file(WRITE "${WORK}/rebalanced.xml" "${rebalanced}")

function(run)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE status
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(status "${status}" PARENT_SCOPE)
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()
# Fails naming `what` unless the results match the plain run's (in WORK/plain).
function(expect_plain_results what)
  foreach(file links.csv tracked.csv)
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK}/plain/${file}"
                            "${WORK}/${results}/${file}" RESULT_VARIABLE different)
    if(different)
      message(FATAL_ERROR "${what}: ${file} differs from the run that never repartitions")
    endif()
  endforeach()
  execute_process(COMMAND ${PYTHON} ${COMPARE} "${WORK}/plain/sensors.csv"
                          "${WORK}/${results}/sensors.csv" 1e-12
                  RESULT_VARIABLE different OUTPUT_VARIABLE worst)
  if(different)
    message(FATAL_ERROR "${what}: sensors.csv differs from the plain run's: ${worst}")
  endif()
  file(STRINGS "${WORK}/plain/fields.xdmf" plain_times REGEX "<Time Value")
  file(STRINGS "${WORK}/${results}/fields.xdmf" times REGEX "<Time Value")
  if(NOT plain_times STREQUAL times)
    message(FATAL_ERROR "${what}: fields.xdmf lists other steps than the plain run's")
  endif()
  file(READ "${WORK}/${results}/fields.xdmf" xdmf)
  string(REGEX MATCHALL ">[^<>:]+\\.h5:" references "${xdmf}")
  list(REMOVE_DUPLICATES references)
  foreach(reference IN LISTS references)
    string(REGEX REPLACE "^>(.*):$" "\\1" h5 "${reference}")
    if(NOT EXISTS "${WORK}/${results}/${h5}")
      message(FATAL_ERROR "${what}: fields.xdmf points into ${h5}, which is not there")
    endif()
  endforeach()
endfunction()

run(${MPIEXEC} -n 2 --oversubscribe "${FRACSIM}" --xml=plain.xml --quiet)
if(NOT status EQUAL 0 OR out MATCHES "repartitioned")
  message(FATAL_ERROR "the run without rebalancing failed or repartitioned: ${out}${err}")
endif()
file(RENAME "${WORK}/${results}" "${WORK}/plain")

run(${MPIEXEC} -n 2 --oversubscribe "${FRACSIM}" --xml=rebalanced.xml --quiet)
# (The lines are matched in two parts on either side of their "; ", which a CMake list would
# split at.)
string(REGEX MATCHALL "fracsim: repartitioned after step [0-9]+ \\(t = [0-9.e+-]+ s\\): the ranks' work over 300 steps was [0-9.e+-]+ times balanced work" lines "${out}")
string(REGEX MATCHALL " [1-9][0-9]* cells changed owner, for [0-9.e+-]+ % less work a step \\(in [0-9.e+-]+ s\\)\n" moved "${out}")
list(LENGTH moved moves)
list(LENGTH lines repartitions)
if(NOT status EQUAL 0 OR repartitions LESS 3 OR NOT moves EQUAL repartitions)
  message(FATAL_ERROR "the rebalanced run failed or repartitioned fewer than 3 times: ${out}${err}")
endif()
if(out MATCHES "restarting after step" OR NOT out MATCHES "fracsim: balance: ")
  message(FATAL_ERROR "a repartition reads as a restart, or the summary has no balance: ${out}")
endif()
expect_plain_results("repartitioned ${repartitions} times")
string(REGEX MATCHALL "central difference, [0-9]+ steps" plans "${out}")
list(LENGTH plans plans)
if(NOT plans EQUAL 1)
  message(FATAL_ERROR "the scheme announced its plan ${plans} times, not once: ${out}")
endif()

# The checkpoint after step 2000, written after repartitions, restarts (on 2 ranks, rebalancing
# on) to the same results.
file(RENAME "${WORK}/${results}" "${WORK}/first")
file(COPY "${WORK}/first/" DESTINATION "${WORK}/${results}")
run(${MPIEXEC} -n 2 --oversubscribe "${FRACSIM}" --xml=rebalanced.xml --quiet
    --restart=${results}/checkpoint.h5)
if(NOT status EQUAL 0 OR NOT out MATCHES "restarting after step 2000 ")
  message(FATAL_ERROR "the restart from a checkpoint after repartitions failed: ${out}${err}")
endif()
expect_plain_results("restarted from a checkpoint after repartitions")

# One rank has nothing to rebalance.
file(REMOVE_RECURSE "${WORK}/${results}")
run("${FRACSIM}" --xml=rebalanced.xml --quiet)
if(NOT status EQUAL 0 OR out MATCHES "repartitioned")
  message(FATAL_ERROR "one rank repartitioned, or failed: ${out}${err}")
endif()
foreach(file links.csv tracked.csv)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK}/plain/${file}"
                          "${WORK}/${results}/${file}" RESULT_VARIABLE different)
  if(different)
    message(FATAL_ERROR "one rank with rebalancing on: ${file} differs from 2 ranks without")
  endif()
endforeach()

# A scheme that does not restart cannot repartition: the parameter is named.
file(REMOVE_RECURSE "${WORK}/${results}")
string(REGEX REPLACE "name=\"Type\" type=\"string\" value=\"Central Difference\""
       "name=\"Type\" type=\"string\" value=\"Static\"" static "${rebalanced}")
file(WRITE "${WORK}/static.xml" "${static}")
run("${FRACSIM}" --xml=static.xml --quiet)
if(status EQUAL 0 OR NOT err MATCHES "fracsim/Rebalancing/Enabled: the Static scheme cannot repartition")
  message(FATAL_ERROR "a Static deck with rebalancing was not refused by name: ${out}${err}")
endif()
