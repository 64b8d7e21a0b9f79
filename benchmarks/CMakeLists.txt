# Benchmarks (Google Benchmark). Run them all with scripts/run-benchmarks; results go to
# build/benchmarks/*.json and docs/performance.md quotes them with the machine, backend and ranks.
find_package(benchmark REQUIRED)
add_executable(lattice_generation_benchmark lattice_generation_benchmark.cpp)
target_link_libraries(lattice_generation_benchmark PRIVATE fracsim_core benchmark::benchmark fracsim_warnings)

add_executable(assembly_benchmark assembly_benchmark.cpp)
target_link_libraries(assembly_benchmark PRIVATE fracsim_core benchmark::benchmark fracsim_warnings
  trilinos_stratimikos trilinos_stratimikosbelos trilinos_stratimikosamesos2
  trilinos_ifpack2-adapters trilinos_muelu-adapters trilinos_thyratpetra)

add_executable(time_step_benchmark time_step_benchmark.cpp)
target_link_libraries(time_step_benchmark PRIVATE fracsim_core benchmark::benchmark fracsim_warnings)

add_executable(contact_benchmark contact_benchmark.cpp)
target_link_libraries(contact_benchmark PRIVATE fracsim_core benchmark::benchmark fracsim_warnings)

add_executable(output_benchmark output_benchmark.cpp)
target_link_libraries(output_benchmark PRIVATE fracsim_core benchmark::benchmark fracsim_warnings)
