# Rebalancing (docs/parallel.md): the reduced scabbing deck on 2 ranks, repartitioned at the end of
# every window of 300 steps (Imbalance Factor 1 and Least Gain 0, so that it always does),
# writes the same links.csv and tracked.csv, byte for byte, as the run that never repartitions,
# the same sensors (reactions, summed over other ranks' rows, to round-off), and one fields.xdmf
# series of the same steps whose files are all there. A checkpoint written after repartitions
# restarts to the same results, also where it repartitions at a step the first run did; Newmark
# repartitioned agrees to round-off; on one rank nothing is repartitioned; Static refuses it.
cmake_minimum_required(VERSION 3.21)
include(${CMAKE_CURRENT_LIST_DIR}/fields_series.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/run_in_work.cmake)
# Sets `directory` to the Output/Directory of the deck text `deck`.
function(results_folder_of directory deck)
  if(NOT deck MATCHES "name=\"Directory\" type=\"string\" value=\"([^\"]+)\"")
    message(FATAL_ERROR "the deck names no Output/Directory")
  endif()
  set(${directory} "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()
# Sets `result` to the deck text `deck` repartitioned at every window of `window` steps.
function(with_rebalancing result deck window)
  string(REGEX REPLACE "</ParameterList>[ \t\r\n]*$" "  <ParameterList name=\"Rebalancing\">
    <Parameter name=\"Enabled\" type=\"bool\" value=\"true\"/>
    <Parameter name=\"Window\" type=\"int\" value=\"${window}\"/>
    <Parameter name=\"Imbalance Factor\" type=\"double\" value=\"1.0\"/>
    <Parameter name=\"Least Gain\" type=\"double\" value=\"0.0\"/>
  </ParameterList>
</ParameterList>
" text "${deck}")
  set(${result} "${text}" PARENT_SCOPE)
endfunction()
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
results_folder_of(results "${deck}")
file(WRITE "${WORK}/plain.xml" "${deck}")
with_rebalancing(rebalanced "${deck}" 300)
file(WRITE "${WORK}/rebalanced.xml" "${rebalanced}")

# Fails naming `what` unless links.csv and tracked.csv are the plain run's (in WORK/plain).
function(expect_plain_links_and_tracked what)
  foreach(file links.csv tracked.csv)
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK}/plain/${file}"
                            "${WORK}/${results}/${file}" RESULT_VARIABLE different)
    if(different)
      message(FATAL_ERROR "${what}: ${file} differs from the run that never repartitions")
    endif()
  endforeach()
endfunction()
# Fails naming `what` unless the results match the plain run's, the fields series included.
function(expect_plain_results what)
  expect_plain_links_and_tracked("${what}")
  execute_process(COMMAND ${PYTHON} ${COMPARE} "${WORK}/plain/sensors.csv"
                          "${WORK}/${results}/sensors.csv" 1e-12
                  RESULT_VARIABLE different OUTPUT_VARIABLE worst)
  if(different)
    message(FATAL_ERROR "${what}: sensors.csv differs from the plain run's: ${worst}")
  endif()
  expect_one_fields_series("${what}" "${WORK}/plain" "${WORK}/${results}")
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

# The same checkpoint restarted with windows of 100 steps and fields every 25: the restart
# repartitions after step 2100, where the first run did too and where the file of the steps it
# keeps (1800 to 2100) ends: its own steps get a file of their own, each step one group.
string(REPLACE "name=\"Window\" type=\"int\" value=\"300\"" "name=\"Window\" type=\"int\" value=\"100\""
       finer "${rebalanced}")
string(REPLACE "name=\"Interval\" type=\"int\" value=\"125\"" "name=\"Interval\" type=\"int\" value=\"25\"/>
    <Parameter name=\"Tracked Interval\" type=\"int\" value=\"125\""
       finer "${finer}")
file(WRITE "${WORK}/finer.xml" "${finer}")
file(REMOVE_RECURSE "${WORK}/${results}")
file(COPY "${WORK}/first/" DESTINATION "${WORK}/${results}")
run(${MPIEXEC} -n 2 --oversubscribe "${FRACSIM}" --xml=finer.xml --quiet
    --restart=${results}/checkpoint.h5)
if(NOT status EQUAL 0 OR NOT out MATCHES "repartitioned after step 2100 "
   OR NOT EXISTS "${WORK}/${results}/fields_until_step_2100_2.h5")
  message(FATAL_ERROR "the restart did not repartition after step 2100 into a file of its own: ${out}${err}")
endif()
expect_one_fields_series("restarted, repartitioned where the first run did" "" "${WORK}/${results}")
expect_plain_links_and_tracked("restarted with finer windows")

# Newmark (tests/data/restart_newmark.xml) repartitioned every 4 steps: its solves' inner
# products are sums over the ranks' rows, so the displacements agree to round-off (the links
# that break, byte for byte, on this deck), and the Newton iterations of every partition count.
file(READ "${NEWMARK_DECK}" newmark)
results_folder_of(newmark_results "${newmark}")
file(WRITE "${WORK}/newmark.xml" "${newmark}")
with_rebalancing(newmark "${newmark}" 4)
file(WRITE "${WORK}/newmark_rebalanced.xml" "${newmark}")
foreach(variant newmark newmark_rebalanced)
  file(REMOVE_RECURSE "${WORK}/${newmark_results}")
  run(${MPIEXEC} -n 2 --oversubscribe "${FRACSIM}" --xml=${variant}.xml --quiet)
  string(REGEX MATCH "Newmark: [0-9]+ Newton iterations" iterations_${variant} "${out}")
  if(NOT status EQUAL 0 OR NOT iterations_${variant})
    message(FATAL_ERROR "the ${variant} run failed: ${out}${err}")
  endif()
  file(RENAME "${WORK}/${newmark_results}" "${WORK}/${variant}")
endforeach()
if(NOT out MATCHES "repartitioned after step"
   OR NOT iterations_newmark STREQUAL iterations_newmark_rebalanced)
  message(FATAL_ERROR "Newmark: no repartition, or \"${iterations_newmark_rebalanced}\" against \"${iterations_newmark}\": ${out}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK}/newmark/links.csv"
                        "${WORK}/newmark_rebalanced/links.csv" RESULT_VARIABLE different)
execute_process(COMMAND ${PYTHON} ${COMPARE} "${WORK}/newmark/tracked.csv"
                        "${WORK}/newmark_rebalanced/tracked.csv" 1e-12
                RESULT_VARIABLE tracked_different OUTPUT_VARIABLE worst)
if(different OR tracked_different)
  message(FATAL_ERROR "Newmark repartitioned: links.csv differs, or tracked.csv beyond round-off: ${worst}")
endif()

# One rank has nothing to rebalance.
file(REMOVE_RECURSE "${WORK}/${results}")
run("${FRACSIM}" --xml=rebalanced.xml --quiet)
if(NOT status EQUAL 0 OR out MATCHES "repartitioned")
  message(FATAL_ERROR "one rank repartitioned, or failed: ${out}${err}")
endif()
expect_plain_links_and_tracked("one rank with rebalancing on, against 2 ranks without")

# A scheme that does not restart cannot repartition: the parameter is named.
file(REMOVE_RECURSE "${WORK}/${results}")
string(REGEX REPLACE "name=\"Type\" type=\"string\" value=\"Central Difference\""
       "name=\"Type\" type=\"string\" value=\"Static\"" static "${rebalanced}")
file(WRITE "${WORK}/static.xml" "${static}")
run("${FRACSIM}" --xml=static.xml --quiet)
if(status EQUAL 0 OR NOT err MATCHES "fracsim/Rebalancing/Enabled: the Static scheme cannot repartition")
  message(FATAL_ERROR "a Static deck with rebalancing was not refused by name: ${out}${err}")
endif()
