# Runs a libFuzzer target for SECONDS from the seeds in SEEDS, keeping what it finds in CORPUS;
# fails on a crash, a leak of an exception other than InputError, a timeout or a sanitizer report
# (libFuzzer then writes the input that did it into CORPUS/.. as crash-*, timeout-* or oom-*).
cmake_minimum_required(VERSION 3.21)
file(MAKE_DIRECTORY "${CORPUS}")
get_filename_component(artifacts "${CORPUS}/.." ABSOLUTE)
execute_process(COMMAND "${FUZZER}" "${CORPUS}" "${SEEDS}" -max_total_time=${SECONDS}
                        -timeout=10 -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1
                        -artifact_prefix=${artifacts}/
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCH "stat::number_of_executed_units: *[0-9]+" runs "${err}")
message(STATUS "${FUZZER}: ${runs}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${FUZZER} failed (exit ${status}):\n${err}")
endif()
