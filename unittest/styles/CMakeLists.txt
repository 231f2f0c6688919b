# Tests of the LAMMPS styles of the plugin: LAMMPS instances created in-process, the plugin
# loaded with `plugin load`, decks issued command by command. One executable, run serially
# (one ctest test per GoogleTest test, label "styles") and as a whole under mpirun with 2 and 4
# ranks (styles.mpi.np2, styles.mpi.np4).
#
# Tests of the suite MPSCollectiveErrors raise an error on one rank only (the rank owning a
# particular atom); the others must raise it too and not hang in the next collective call. Under
# MPI they run in their own ctest tests (styles.mpi.np2.collective_errors, ...), so that a hang
# (ended by the TIMEOUT) shows up there and does not take the other tests down with it.

add_executable(test_mps_styles
  main.cpp
  mps_fixture.h
  mps_fixture.cpp
  test_plugin.cpp
  test_errors.cpp
  test_physics.cpp
  test_restart_log.cpp)
target_link_libraries(test_mps_styles PRIVATE lammps_headers ${LAMMPS_LIBRARY} GTest::gtest
                      GTest::gmock mps_warnings)
target_compile_definitions(test_mps_styles PRIVATE
  MPS_PLUGIN_PATH="$<TARGET_FILE:mpsplugin>"
  MPS_PLUGIN_DIR="$<TARGET_FILE_DIR:mpsplugin>"
  MPS_POTENTIALS_DIR="${PROJECT_SOURCE_DIR}/potentials")
set_target_properties(test_mps_styles PROPERTIES BUILD_RPATH "${LAMMPS_BINARY_DIR}")
add_dependencies(test_mps_styles mpsplugin)

# As root, Open MPI refuses to start without these; harmless otherwise.
set(MPS_MPI_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1)

gtest_discover_tests(test_mps_styles
  TEST_PREFIX "styles."
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS styles TIMEOUT 120)

set(MPS_COLLECTIVE_SUITE "MPSCollectiveErrors.*")
foreach(np 2 4)
  set(extra)
  if(np GREATER 2)
    set(extra --oversubscribe)
  endif()
  set(run ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} ${extra} ${MPIEXEC_PREFLAGS}
      $<TARGET_FILE:test_mps_styles> ${MPIEXEC_POSTFLAGS})
  add_test(NAME styles.mpi.np${np} COMMAND ${run} --gtest_filter=-${MPS_COLLECTIVE_SUITE})
  add_test(NAME styles.mpi.np${np}.collective_errors
           COMMAND ${run} --gtest_filter=${MPS_COLLECTIVE_SUITE})
  set_tests_properties(styles.mpi.np${np} styles.mpi.np${np}.collective_errors PROPERTIES
    LABELS "styles;mpi" TIMEOUT 120 PROCESSORS ${np} ENVIRONMENT "${MPS_MPI_ENV}")
endforeach()
