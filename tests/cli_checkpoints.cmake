# Checkpoints are verified and fit their deck (issue 23, class 5), on the small deck with a
# checkpoint after step 60 of 100:
# - a restart from DIR.running/checkpoint.h5 (all a run killed by SIGKILL leaves) works, ends
#   with the uninterrupted run's histories byte for byte, and the checkpoint survives, in
#   DIR.failed (a killed run's outputs are a failed run's);
# - a checkpoint with one byte of a dataset flipped is refused, naming the dataset;
# - a deck with another thickness, material or fracture setting is refused, naming the list.
cmake_minimum_required(VERSION 3.21)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(READ "${DECK}" deck)
string(REPLACE "<Parameter name=\"Interval\" type=\"int\" value=\"10\"/>"
       "<Parameter name=\"Interval\" type=\"int\" value=\"10\"/>\n    <Parameter name=\"Checkpoint Interval\" type=\"int\" value=\"60\"/>"
       deck "${deck}")
if(NOT deck MATCHES "Checkpoint Interval")
  message(FATAL_ERROR "the deck has no Output/Interval of 10 to add the checkpoints to")
endif()
file(WRITE "${WORK}/deck.xml" "${deck}")
function(run)
  execute_process(COMMAND "${FRACSIM}" ${ARGN} --quiet WORKING_DIRECTORY "${WORK}"
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(status "${status}" PARENT_SCOPE)
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

run(--xml=deck.xml)
if(NOT status EQUAL 0 OR NOT EXISTS "${WORK}/results/small/checkpoint.h5")
  message(FATAL_ERROR "the uninterrupted run: exit ${status}, ${out}${err}")
endif()
file(RENAME "${WORK}/results/small" "${WORK}/full")

# What SIGKILL leaves: the staging folder with its checkpoint, no lock held.
file(COPY "${WORK}/full/" DESTINATION "${WORK}/results/small.running")
file(SHA256 "${WORK}/full/checkpoint.h5" checkpoint)
run(--xml=deck.xml --restart=results/small.running/checkpoint.h5)
if(NOT status EQUAL 0 OR NOT out MATCHES "restarting after step 60 ")
  message(FATAL_ERROR "the restart from DIR.running: exit ${status}, ${out}${err}")
endif()
foreach(file energy.csv tracked.csv links.csv)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK}/full/${file}"
                          "${WORK}/results/small/${file}" RESULT_VARIABLE different)
  if(different)
    message(FATAL_ERROR "restarted from DIR.running: ${file} differs from the uninterrupted run's")
  endif()
endforeach()
if(NOT EXISTS "${WORK}/results/small.failed/checkpoint.h5")
  message(FATAL_ERROR "the checkpoint read from DIR.running is gone")
endif()
file(SHA256 "${WORK}/results/small.failed/checkpoint.h5" kept)
if(NOT kept STREQUAL checkpoint)
  message(FATAL_ERROR "the checkpoint read from DIR.running changed")
endif()

# Refused restarts: exit 1, the message, and the checkpoint still there.
function(expect_refused what deck checkpoint pattern)
  run(--xml=${deck} --restart=${checkpoint})
  if(NOT status EQUAL 1 OR NOT err MATCHES "${pattern}" OR NOT EXISTS "${WORK}/${checkpoint}")
    message(FATAL_ERROR "${what}: exit ${status}, ${err}")
  endif()
endfunction()
file(COPY_FILE "${WORK}/full/checkpoint.h5" "${WORK}/damaged.h5")
execute_process(COMMAND "${FLIP}" "${WORK}/damaged.h5" displacement RESULT_VARIABLE flipped)
file(SHA256 "${WORK}/damaged.h5" damaged)
if(NOT flipped EQUAL 0 OR damaged STREQUAL checkpoint)
  message(FATAL_ERROR "flip_dataset_byte did not damage the checkpoint")
endif()
expect_refused("a flipped byte" deck.xml damaged.h5
               "--restart: the checkpoint 'damaged.h5' is damaged: displacement does not match the checksum it carries")
# One list changed at a time, then two.
function(changed name from to)
  string(REPLACE "${from}" "${to}" text "${deck}")
  if(text STREQUAL deck)
    message(FATAL_ERROR "${name}: no ${from} in the deck")
  endif()
  file(WRITE "${WORK}/${name}.xml" "${text}")
  set(text "${text}" PARENT_SCOPE)
endfunction()
changed(thicker "name=\"Thickness\" type=\"double\" value=\"0.1\"" "name=\"Thickness\" type=\"double\" value=\"0.12\"")
expect_refused("another thickness" thicker.xml full/checkpoint.h5
               "--restart: the checkpoint 'full/checkpoint.h5' was written under another Geometry than this deck's")
changed(stiffer "value=\"3.0e10\"" "value=\"3.1e10\"")
expect_refused("another Young's modulus" stiffer.xml full/checkpoint.h5
               "written under another Material than this deck's")
changed(elastic "<ParameterList name=\"Initial Conditions\">" "<ParameterList name=\"Fracture\"><Parameter name=\"Enabled\" type=\"bool\" value=\"false\"/></ParameterList>\n  <ParameterList name=\"Initial Conditions\">")
expect_refused("fracture off" elastic.xml full/checkpoint.h5
               "written under another Fracture than this deck's")
string(REPLACE "value=\"3.0e10\"" "value=\"3.1e10\"" both "${text}")
file(WRITE "${WORK}/both.xml" "${both}")
expect_refused("two lists" both.xml full/checkpoint.h5
               "written under another Material and Fracture than this deck's")
# A default written out is the default left out: the same state.
changed(explicit "<ParameterList name=\"Initial Conditions\">" "<ParameterList name=\"Fracture\"><Parameter name=\"Enabled\" type=\"bool\" value=\"true\"/></ParameterList>\n  <ParameterList name=\"Initial Conditions\">")
file(REMOVE_RECURSE "${WORK}/results")
file(COPY "${WORK}/full/" DESTINATION "${WORK}/results/small")
run(--xml=explicit.xml --restart=results/small/checkpoint.h5)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "a deck with a default written out: exit ${status}, ${err}")
endif()
