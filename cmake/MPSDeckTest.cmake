# mps_add_deck_test: register a ctest test that runs an lmp input deck under mpirun and checks
# what it produced (tools/run_deck.sh does the work).
#
#   mps_add_deck_test(NAME name DECK path/in.deck NP n
#                     [VARS "a=1;b=2"]
#                     [COMPARE "out.dump:ref.dump[:mps_dump_compare options]"]...
#                     [CHECK_LOG "regex"]...
#                     [LABELS label...] [TIMEOUT seconds])
#
# The deck runs as `mpirun --oversubscribe -np n lmp -in DECK -var plugin <mpsplugin.so>
# -var src <deck folder> -var a 1 -var b 2 -log log.lammps -echo screen` in the fresh scratch
# folder ${CMAKE_CURRENT_BINARY_DIR}/out/<name>, so decks open their input files as ${src}/file
# and must not use the log or processors commands. The test fails if lmp exits non-zero or
# prints an ERROR, if a COMPARE fails (OUT in the scratch folder against the reference, via
# mps_dump_compare) or if log.lammps does not match a CHECK_LOG extended regex. Relative DECK
# and reference paths are relative to CMAKE_CURRENT_SOURCE_DIR. Labels: "deck" plus LABELS;
# TIMEOUT defaults to 300 s, which catches a hung mpirun.
include_guard(GLOBAL)

get_filename_component(_run_deck ${CMAKE_CURRENT_LIST_DIR}/../tools/run_deck.sh ABSOLUTE)
# cached: include_guard skips this file in later directories, whose scope must still see it
set(_MPS_RUN_DECK ${_run_deck} CACHE INTERNAL "tools/run_deck.sh")

function(mps_add_deck_test)
  cmake_parse_arguments(arg "" "NAME;DECK;NP;TIMEOUT" "VARS;COMPARE;CHECK_LOG;LABELS" ${ARGN})
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "mps_add_deck_test: unexpected arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  foreach(required NAME DECK NP)
    if(NOT arg_${required})
      message(FATAL_ERROR "mps_add_deck_test: ${required} is required")
    endif()
  endforeach()
  if(NOT arg_NP MATCHES "^[1-9][0-9]*$")
    message(FATAL_ERROR "mps_add_deck_test(${arg_NAME}): NP must be a positive integer")
  endif()
  get_filename_component(deck ${arg_DECK} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
  if(NOT EXISTS ${deck})
    message(FATAL_ERROR "mps_add_deck_test(${arg_NAME}): no deck ${deck}")
  endif()
  if(NOT MPIEXEC_EXECUTABLE)
    message(FATAL_ERROR "mps_add_deck_test: MPIEXEC_EXECUTABLE is not set (find_package(MPI))")
  endif()
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 300)
  endif()

  set(cmd bash ${_MPS_RUN_DECK}
      --scratch ${CMAKE_CURRENT_BINARY_DIR}/out/${arg_NAME}
      --deck ${deck} --np ${arg_NP}
      --lmp ${LAMMPS_EXECUTABLE} --mpiexec ${MPIEXEC_EXECUTABLE}
      --plugin $<TARGET_FILE:mpsplugin> --compare-tool $<TARGET_FILE:mps_dump_compare>)
  foreach(var IN LISTS arg_VARS)
    list(APPEND cmd --var ${var})
  endforeach()
  foreach(compare IN LISTS arg_COMPARE)
    if(NOT compare MATCHES "^([^:]+):([^:]+)(:.*)?$")
      message(FATAL_ERROR
              "mps_add_deck_test(${arg_NAME}): COMPARE '${compare}' is not OUT:REF[:OPTIONS]")
    endif()
    set(out ${CMAKE_MATCH_1})
    set(options "${CMAKE_MATCH_3}")
    get_filename_component(ref ${CMAKE_MATCH_2} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    list(APPEND cmd --compare "${out}:${ref}${options}")
  endforeach()
  foreach(regex IN LISTS arg_CHECK_LOG)
    list(APPEND cmd --check-log "${regex}")
  endforeach()

  add_test(NAME ${arg_NAME} COMMAND ${cmd})
  set(labels deck ${arg_LABELS})
  set_tests_properties(${arg_NAME} PROPERTIES
    LABELS "${labels}" PROCESSORS ${arg_NP} TIMEOUT ${arg_TIMEOUT})
endfunction()
