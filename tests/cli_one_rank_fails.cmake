# One rank failing alone ends the run (issue 23, class 7): on 2 ranks, rank 0 alone cannot write
# links.csv (a folder of that name is made in the staging folder while the run goes, as a full
# disk would make the write fail); rank 1 waits in the commit of the results folder. The run must
# end within 20 s of that, with rank 0's message and a non-zero exit status (MPI_Abort after the
# 10 s failure agreement), instead of both ranks waiting forever.
cmake_minimum_required(VERSION 3.21)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(ENV{OMPI_ALLOW_RUN_AS_ROOT} 1)
set(ENV{OMPI_ALLOW_RUN_AS_ROOT_CONFIRM} 1)
# The small deck for 1 ms (10000 steps, about 2 s) with few outputs.
file(READ "${DECK}" deck)
string(REPLACE "name=\"Final Time\" type=\"double\" value=\"1.0e-5\"" "name=\"Final Time\" type=\"double\" value=\"1.0e-3\"" deck "${deck}")
string(REPLACE "name=\"Interval\" type=\"int\" value=\"10\"" "name=\"Interval\" type=\"int\" value=\"2000\"" deck "${deck}")
if(NOT deck MATCHES "value=\"1.0e-3\"" OR NOT deck MATCHES "value=\"2000\"")
  message(FATAL_ERROR "the deck has no Final Time of 1e-5 s or no Output/Interval of 10")
endif()
file(WRITE "${WORK}/deck.xml" "${deck}")
# The shell runs fracsim in the background, waits for its staging folder, blocks links.csv, and
# prints the exit status and the seconds from then to the end. timeout ends a run that hangs.
execute_process(
  COMMAND sh -c "timeout -k 5 100 ${MPIEXEC} -n 2 --oversubscribe \"${FRACSIM}\" --xml=deck.xml --quiet >out.log 2>err.log &
pid=$!
while [ ! -d results/small.running ] && kill -0 $pid 2>/dev/null; do sleep 0.05; done
mkdir results/small.running/links.csv
start=$(date +%s)
wait $pid
status=$?
echo \"$status $(( $(date +%s) - start ))\""
  WORKING_DIRECTORY "${WORK}" OUTPUT_VARIABLE result TIMEOUT 110)
file(READ "${WORK}/err.log" err)
string(REGEX MATCH "^([0-9]+) ([0-9]+)" matched "${result}")
set(status "${CMAKE_MATCH_1}")
set(seconds "${CMAKE_MATCH_2}")
if(NOT matched OR status EQUAL 0 OR status EQUAL 124 OR status EQUAL 137 OR seconds GREATER 20)
  message(FATAL_ERROR "exit ${status} after ${seconds} s (124, 137: ended by the timeout): ${err}")
endif()
if(NOT err MATCHES "fracsim: error on rank 0 alone: cannot write 'results/small.running/links.csv'")
  message(FATAL_ERROR "no message of rank 0: exit ${status} after ${seconds} s: ${err}")
endif()
message(STATUS "exit ${status} ${seconds} s after the failure: ${err}")
