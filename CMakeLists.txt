cmake_minimum_required(VERSION 3.21)

# fracsim: dynamic failure of concrete with a lattice of Reissner beams between rigid Voronoi cells.
# Configure with the MPI wrappers (scripts/bootstrap does): CC=mpicc CXX=mpicxx.
project(fracsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# Kokkos refuses GNU extensions; this must precede find_package(Trilinos).
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FRACSIM_WERROR "Treat compiler warnings as errors" OFF)
option(FRACSIM_BENCHMARKS "Build the benchmarks (needs libbenchmark-dev)" ON)
option(FRACSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FRACSIM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; implies the sanitizers)" OFF)
set(FRACSIM_FUZZ_SECONDS 30 CACHE STRING "How long each fuzzing ctest runs [s]")

# scripts/run-sanitized-tests configures a build with both (clang, build-sanitize/).
if(FRACSIM_SANITIZE OR FRACSIM_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FRACSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FRACSIM_FUZZ needs clang (CXX=clang++): libFuzzer is clang's")
  endif()
  # Coverage for libFuzzer in every unit; only the fuzz targets link its main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# GCC 12.2's SLP vectorizer with AVX-512 builds the doubles {0.02, 0.02, 0, 0} as four times 0.02
# (cmake/slp_splat_check.cpp, which says more): where the flags given make the compiler do that,
# the vectorizer is switched off for the whole build, with a warning, instead of reading wrong
# numbers from the deck.
if(NOT CMAKE_CROSSCOMPILING)
  set(CMAKE_TRY_COMPILE_CONFIGURATION ${CMAKE_BUILD_TYPE})
  try_run(slp_splat_run slp_splat_compiled ${CMAKE_BINARY_DIR}/slp_splat_check
          ${PROJECT_SOURCE_DIR}/cmake/slp_splat_check.cpp)
  if(slp_splat_compiled AND NOT slp_splat_run EQUAL 0)
    message(WARNING "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} with the flags "
                    "'${CMAKE_CXX_FLAGS}' miscompiles constant vectors "
                    "(cmake/slp_splat_check.cpp): building with -fno-tree-slp-vectorize")
    add_compile_options(-fno-tree-slp-vectorize)
  endif()
  unset(CMAKE_TRY_COMPILE_CONFIGURATION)
endif()

find_package(MPI REQUIRED COMPONENTS C CXX)
# The deprecated MPI C++ bindings are not used; skipping them silences their warnings.
add_compile_definitions(OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
# Debian's Trilinos (Kokkos Serial), or one that scripts/build-trilinos installed with a threaded
# Kokkos (docs/threads.md): then only that prefix is searched, so that Debian's is never mixed in.
set(FRACSIM_TRILINOS_PREFIX "" CACHE PATH
    "Prefix of a Trilinos 13.2 made by scripts/build-trilinos (empty: the system's)")
set(fracsim_trilinos_components
    Teuchos Kokkos Tpetra Thyra ThyraTpetraAdapters NOX Stratimikos Belos Amesos2 Ifpack2 MueLu
    Zoltan2)
if(FRACSIM_TRILINOS_PREFIX)
  find_package(Trilinos REQUIRED COMPONENTS ${fracsim_trilinos_components}
               PATHS ${FRACSIM_TRILINOS_PREFIX} NO_DEFAULT_PATH)
else()
  find_package(Trilinos REQUIRED COMPONENTS ${fracsim_trilinos_components})
endif()
message(STATUS "fracsim: Trilinos ${Trilinos_VERSION} from ${Trilinos_DIR}")
# Whether its Kokkos runs threads (tests/cli_threads then runs), and with OpenMP, whose compiler
# flag Trilinos' imported targets do not carry.
set(FRACSIM_KOKKOS_THREADED OFF)
set(fracsim_kokkos_openmp OFF)
foreach(dir IN LISTS Trilinos_INCLUDE_DIRS)
  if(EXISTS "${dir}/KokkosCore_config.h")
    file(STRINGS "${dir}/KokkosCore_config.h" threaded REGEX "^#define KOKKOS_ENABLE_(OPENMP|THREADS)")
    file(STRINGS "${dir}/KokkosCore_config.h" openmp REGEX "^#define KOKKOS_ENABLE_OPENMP")
    if(threaded)
      set(FRACSIM_KOKKOS_THREADED ON)
    endif()
    if(openmp)
      set(fracsim_kokkos_openmp ON)
    endif()
    break()
  endif()
endforeach()
message(STATUS "fracsim: Kokkos threaded: ${FRACSIM_KOKKOS_THREADED}")
find_package(CGAL REQUIRED)
# Trilinos was built against the OpenMPI HDF5; without this CMake mixes serial libraries in.
set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "fracsim needs parallel HDF5 (Debian: libhdf5-openmpi-dev)")
endif()
# Cairo draws the crack-pattern pictures (libcairo2-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(GTest REQUIRED)

# Trilinos' imported targets carry no include directories; add them as SYSTEM so that the
# project's warnings are not drowned in Trilinos' own.
add_library(fracsim_trilinos_headers INTERFACE)
target_include_directories(fracsim_trilinos_headers SYSTEM INTERFACE
  ${Trilinos_INCLUDE_DIRS} ${Trilinos_TPL_INCLUDE_DIRS})
if(fracsim_kokkos_openmp)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
  target_link_libraries(fracsim_trilinos_headers INTERFACE OpenMP::OpenMP_CXX)
endif()

add_library(fracsim_warnings INTERFACE)
target_compile_options(fracsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wconversion-null $<$<BOOL:${FRACSIM_WERROR}>:-Werror>)

add_subdirectory(src)

enable_testing()
add_subdirectory(tests)
if(FRACSIM_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
