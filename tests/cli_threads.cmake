# The program on 1 and 2 Kokkos threads, on 1 and on 2 MPI ranks, writes bitwise the same
# tracked displacements, link table and energies for each deck (registered only when
# Kokkos has a threaded backend): the link rows are gathered node by node in link order and the
# sums added in fixed blocks, whatever the thread count. EXACT_DECKS must agree byte for byte
# between thread counts; the other decks solve with Belos, whose inner products (Tpetra's) are
# reduced in an order that depends on the thread count, and must agree to REL_TOLERANCE of each
# file's largest value (tests/compare_csv.py, run by PYTHON).
cmake_minimum_required(VERSION 3.21)
file(REMOVE_RECURSE "${WORK}")
set(ENV{OMPI_ALLOW_RUN_AS_ROOT} 1)
set(ENV{OMPI_ALLOW_RUN_AS_ROOT_CONFIRM} 1)
# OpenMP may not spin or bind: two ranks of two threads share the test's cores.
set(ENV{OMP_PROC_BIND} false)
set(ENV{OMP_WAIT_POLICY} passive)

foreach(deck IN LISTS EXACT_DECKS ROUNDED_DECKS)
  get_filename_component(name "${deck}" NAME_WE)
  file(STRINGS "${deck}" directory_line REGEX "name=\"Directory\"")
  string(REGEX REPLACE ".*value=\"([^\"]*)\".*" "\\1" directory "${directory_line}")
  foreach(ranks 1 2)
    foreach(threads 1 2)
      set(where "${WORK}/${name}/np${ranks}.t${threads}")
      file(MAKE_DIRECTORY "${where}")
      set(command "${FRACSIM}" "--kokkos-threads=${threads}" "--xml=${deck}" --quiet)
      if(ranks GREATER 1)
        set(command ${MPIEXEC} -n ${ranks} --oversubscribe --bind-to none ${command})
      endif()
      execute_process(COMMAND ${command} WORKING_DIRECTORY "${where}" RESULT_VARIABLE code
                      OUTPUT_VARIABLE out ERROR_VARIABLE err)
      if(NOT code EQUAL 0)
        message(FATAL_ERROR "${name} on ${ranks} rank(s) x ${threads} thread(s): ${code}\n${out}${err}")
      endif()
    endforeach()
    set(one "${WORK}/${name}/np${ranks}.t1/${directory}")
    set(two "${WORK}/${name}/np${ranks}.t2/${directory}")
    foreach(f tracked.csv links.csv energy.csv)
      if(NOT EXISTS "${one}/${f}")
        continue()
      endif()
      file(SHA256 "${one}/${f}" a)
      file(SHA256 "${two}/${f}" b)
      if(a STREQUAL b)
        continue()
      endif()
      if(deck IN_LIST EXACT_DECKS)
        message(FATAL_ERROR "${name}: ${f} on ${ranks} rank(s) differs between 1 and 2 threads")
      endif()
      # Differences relative to the file's largest value (tests/compare_csv.py).
      execute_process(COMMAND ${PYTHON} ${COMPARE} "${one}/${f}" "${two}/${f}" ${REL_TOLERANCE}
                      RESULT_VARIABLE over OUTPUT_VARIABLE worst OUTPUT_STRIP_TRAILING_WHITESPACE)
      if(NOT over EQUAL 0)
        message(FATAL_ERROR "${name}: ${f} on ${ranks} rank(s) differs between 1 and 2 threads "
                            "by ${worst} of its largest value, more than ${REL_TOLERANCE}")
      endif()
      message(STATUS "${name}: ${f} on ${ranks} rank(s): 1 and 2 threads within ${worst}")
    endforeach()
  endforeach()
  message(STATUS "${name}: the same on 1 and 2 threads")
endforeach()
