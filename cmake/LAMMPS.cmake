# Locate (or fetch and build) LAMMPS and define the interface target `lammps_headers` with the
# same MPI, OpenMP and integer-size settings as the `lmp` the plugin is loaded into.
#
#  LAMMPS_SOURCE_DIR  LAMMPS's src/ folder. Given: nothing is downloaded.
#  LAMMPS_BINARY_DIR  the LAMMPS build folder holding lmp, liblammps.so and CMakeCache.txt.
#  MPS_CACHE_DIR      where a fetched LAMMPS tree and its build are kept (outside the clone).
#  MPS_LAMMPS_VERSION the release to fetch when no LAMMPS_SOURCE_DIR is given: 4Feb2025 (default)
#                     or 4Jul2026 (tools/fetch_lammps.sh).
# tools/build.sh fetches and builds LAMMPS itself (with progress on the terminal) and passes
# both folders; a plain `cmake -S . -B build` does the same steps here, quietly.

set(MPS_CACHE_DIR "$ENV{HOME}/.cache/lammps-mps" CACHE PATH "Cache for the fetched LAMMPS tree and build")
set(MPS_LAMMPS_VERSION "4Feb2025" CACHE STRING "LAMMPS release to fetch (4Feb2025 or 4Jul2026)")
set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS src/ folder (empty: fetch MPS_LAMMPS_VERSION)")
set(LAMMPS_BINARY_DIR "" CACHE PATH "LAMMPS build folder (empty: build it in MPS_CACHE_DIR)")

if(NOT LAMMPS_SOURCE_DIR)
  execute_process(COMMAND bash ${PROJECT_SOURCE_DIR}/tools/fetch_lammps.sh ${MPS_CACHE_DIR}
                          ${MPS_LAMMPS_VERSION}
                  OUTPUT_VARIABLE _tree OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "Fetching LAMMPS failed (tools/fetch_lammps.sh); pass -D LAMMPS_SOURCE_DIR=.../src instead")
  endif()
  set(LAMMPS_SOURCE_DIR "${_tree}/src" CACHE PATH "LAMMPS src/ folder" FORCE)
endif()
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/lammpsplugin.h")
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} is not a LAMMPS src/ folder with PLUGIN")
endif()

if(NOT LAMMPS_BINARY_DIR)
  message(STATUS "Building (or reusing the cached build of) LAMMPS in ${MPS_CACHE_DIR}")
  get_filename_component(_tree "${LAMMPS_SOURCE_DIR}/.." ABSOLUTE)
  execute_process(COMMAND bash ${PROJECT_SOURCE_DIR}/tools/build_lammps.sh ${_tree} ${MPS_CACHE_DIR}
                  OUTPUT_VARIABLE _build OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "Building LAMMPS failed (tools/build_lammps.sh)")
  endif()
  set(LAMMPS_BINARY_DIR "${_build}" CACHE PATH "LAMMPS build folder" FORCE)
endif()

# Another LAMMPS than at the last configure (a version switch): find lmp and liblammps anew.
if(NOT "${LAMMPS_BINARY_DIR}" STREQUAL "${_MPS_LAMMPS_BINARY_DIR_FOUND}")
  unset(LAMMPS_EXECUTABLE CACHE)
  unset(LAMMPS_LIBRARY CACHE)
endif()
set(_MPS_LAMMPS_BINARY_DIR_FOUND "${LAMMPS_BINARY_DIR}" CACHE INTERNAL "")
find_program(LAMMPS_EXECUTABLE lmp PATHS ${LAMMPS_BINARY_DIR} NO_DEFAULT_PATH REQUIRED)
find_library(LAMMPS_LIBRARY lammps PATHS ${LAMMPS_BINARY_DIR} NO_DEFAULT_PATH REQUIRED)

# Take the ABI-relevant settings from the LAMMPS build itself: there is no ABI check at load.
load_cache(${LAMMPS_BINARY_DIR} READ_WITH_PREFIX LMP_ BUILD_MPI BUILD_OMP LAMMPS_SIZES PKG_PLUGIN)
if(NOT LMP_PKG_PLUGIN)
  message(FATAL_ERROR "The LAMMPS build in ${LAMMPS_BINARY_DIR} has no PLUGIN package")
endif()
if(NOT LMP_BUILD_MPI)
  message(FATAL_ERROR "The LAMMPS build in ${LAMMPS_BINARY_DIR} is not an MPI build")
endif()
string(TOUPPER "${LMP_LAMMPS_SIZES}" _sizes)
if(NOT _sizes)
  set(_sizes SMALLBIG)
endif()

find_package(MPI REQUIRED COMPONENTS CXX)
add_library(lammps_headers INTERFACE)
target_include_directories(lammps_headers SYSTEM INTERFACE ${LAMMPS_SOURCE_DIR})
target_compile_definitions(lammps_headers INTERFACE LAMMPS_${_sizes})
target_link_libraries(lammps_headers INTERFACE MPI::MPI_CXX)
if(LMP_BUILD_OMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
  target_compile_definitions(lammps_headers INTERFACE LAMMPS_OMP_COMPAT=4)
  target_link_libraries(lammps_headers INTERFACE OpenMP::OpenMP_CXX)
endif()
file(STRINGS "${LAMMPS_SOURCE_DIR}/version.h" _version REGEX "LAMMPS_VERSION")
string(REGEX REPLACE ".*\"(.*)\".*" "\\1" LAMMPS_VERSION_STRING "${_version}")
message(STATUS "LAMMPS ${LAMMPS_VERSION_STRING}: ${LAMMPS_EXECUTABLE} (sizes ${_sizes}, OpenMP ${LMP_BUILD_OMP})")
