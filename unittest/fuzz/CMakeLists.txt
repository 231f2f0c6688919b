# Fuzzing of the material-file parser (src/kernel/material/material_file.h, no LAMMPS dependency).
#
# Always: mps_fuzz_replay, the fuzz target with a plain main() (replay.cpp) built by the normal
# compiler, and the ctest test fuzz.material_file.replay that runs the seed corpus (corpus/)
# through it, so that the target's checks run in every ctest run.
#
# -D MPS_FUZZ=ON (clang only): the libFuzzer binary fuzz_material_file, built with
# -fsanitize=fuzzer,address,undefined; tools/fuzz.sh configures build-fuzz/ and runs it.
option(MPS_FUZZ "Build the libFuzzer target of the material-file parser (clang)" OFF)

add_executable(mps_fuzz_replay replay.cpp fuzz_material_file.cpp)
target_link_libraries(mps_fuzz_replay PRIVATE mps_kernel mps_warnings)
add_test(NAME fuzz.material_file.replay
         COMMAND mps_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set_tests_properties(fuzz.material_file.replay PROPERTIES LABELS fuzz TIMEOUT 60)

if(MPS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MPS_FUZZ needs clang (libFuzzer): configure with "
                        "-D CMAKE_CXX_COMPILER=clang++ (tools/fuzz.sh does)")
  endif()
  set(_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  add_executable(fuzz_material_file fuzz_material_file.cpp)
  target_link_libraries(fuzz_material_file PRIVATE mps_kernel)
  target_compile_options(fuzz_material_file PRIVATE ${_fuzz_flags} -g -O1
                         -fno-omit-frame-pointer)
  target_link_options(fuzz_material_file PRIVATE ${_fuzz_flags})
  set_target_properties(fuzz_material_file PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
