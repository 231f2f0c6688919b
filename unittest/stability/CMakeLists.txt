# Stability decks (issue 8), run by lmp under mpirun through the loaded plugin
# (cmake/MPSDeckTest.cmake). The time-step matrix and the 1,000,000-step free vibration are
# benchmarks, not tests: bench/stability/run.sh and bench/stability/in.long_vibration
# (doc/stability.md). Free vibration of a lattice jittered by 10 % of the spacing, for
# nu = 0, 0.3, 0.49, both formulations, 2D and 3D, is tested in unittest/decks (in.stability,
# tests stability.jitter*) and not repeated here.
include(MPSDeckTest)

# Tensile instability and hourglass modes: the colliding rings of Gray, Monaghan & Swift (2001),
# coarse (5 particles across the ring wall, 1096 particles): they must rebound (relative velocity
# reversed) without fragmenting. examples/rings/in.rings at the default res 10 is the full case.
mps_add_deck_test(NAME stability.rings.coarse DECK ${PROJECT_SOURCE_DIR}/examples/rings/in.rings
                  NP 1 VARS "res=5;expect=yes" CHECK_LOG "MPS CHECK PASS rings"
                  LABELS stability)

# Same outcome on 1, 2, 3 and 4 ranks for a 1200 m/s impact whose particle, jet and crater cross
# the ranks' domain boundaries: every run must print its PASS line (ran to the end, no atom
# lost, bounded energy, no interpenetration), and the 2-, 3- and 4-rank dumps (start, middle,
# end) must match the 1-rank run of the same build. The forces do not depend on the
# decomposition (atom-ID order sums), so the runs agree bitwise; the tolerance is that of the
# decks regression (unittest/decks/CMakeLists.txt).
set(ranks_out ${CMAKE_CURRENT_BINARY_DIR}/out/stability.impact_ranks.np1/impact.dump)
set(ranks_tol "--rtol 1e-9 --atol 1e-13 --col vx:0:1e-8 --col vy:0:1e-8")
foreach(np 1 2 3 4)
  set(args NAME stability.impact_ranks.np${np} DECK in.impact_ranks NP ${np} VARS "np=${np}"
      CHECK_LOG "MPS CHECK PASS impact_ranks" LABELS stability decomposition)
  if(np GREATER 1)
    list(APPEND args COMPARE "impact.dump:${ranks_out}:${ranks_tol}")
  endif()
  mps_add_deck_test(${args})
  if(np EQUAL 1)
    set_tests_properties(stability.impact_ranks.np1 PROPERTIES FIXTURES_SETUP stability_ranks_ref)
  else()
    set_tests_properties(stability.impact_ranks.np${np} PROPERTIES
                         FIXTURES_REQUIRED stability_ranks_ref)
  endif()
endforeach()

# Fast corners of the time-step matrix (bench/stability/run.sh, doc/stability.md), on the
# matrix's own deck with the estimate read in the deck (dt_est -1). The hardest cells, J2
# impacts at 1500 m/s, whose particles at the contact are squeezed to stretches of ~0.2: with
# fix mps/dt at 0.8 of the estimate they must run clean (every check of the deck passed to the
# end: bounded energy, no NaN, no lost atom, no interpenetration), on 1 and 2 ranks with the same
# final state (the estimate is a global minimum, so the time steps agree bitwise; tolerance that
# of the rank tests above). At a fixed step of 0.8 of the setup estimate the 3D cell at 600 m/s
# is not clean (doc/stability.md): the style must warn, naming the step, before it goes wrong.
set(matrix_3d "dim=3;form=tensor;plastic=on;mat=nu30;dt_est=-1;dump=yes")
set(matrix_ref ${CMAKE_CURRENT_BINARY_DIR}/out/stability.matrix.adaptive.3d.j2.v1500.np1/final.dump)
foreach(np 1 2)
  set(args NAME stability.matrix.adaptive.3d.j2.v1500.np${np}
      DECK ${PROJECT_SOURCE_DIR}/bench/stability/in.impact NP ${np}
      VARS "${matrix_3d};v=1500;dtf=0.8;step=adaptive"
      CHECK_LOG "MPS STABILITY CLEAN" LABELS stability)
  if(np GREATER 1)
    list(APPEND args COMPARE "final.dump:${matrix_ref}:${ranks_tol}")
  endif()
  mps_add_deck_test(${args})
endforeach()
set_tests_properties(stability.matrix.adaptive.3d.j2.v1500.np1 PROPERTIES
                     FIXTURES_SETUP stability_matrix_ref)
set_tests_properties(stability.matrix.adaptive.3d.j2.v1500.np2 PROPERTIES
                     FIXTURES_REQUIRED stability_matrix_ref)
mps_add_deck_test(NAME stability.matrix.adaptive.2d.j2.nu45.v1500
                  DECK ${PROJECT_SOURCE_DIR}/bench/stability/in.impact NP 1
                  VARS "dim=2;form=tensor;plastic=on;mat=nu45;dt_est=-1;v=1500;dtf=0.8;step=adaptive"
                  CHECK_LOG "MPS STABILITY CLEAN" LABELS stability)
mps_add_deck_test(NAME stability.matrix.fixed.3d.j2.v600.warns
                  DECK ${PROJECT_SOURCE_DIR}/bench/stability/in.impact NP 1
                  VARS "${matrix_3d};v=600;dtf=0.8;step=fixed"
                  CHECK_LOG "WARNING: Step [0-9]+: the time step [0-9.e-]+ exceeds the mps/elastoplastic stable estimate [0-9.e-]+ set by atom [0-9]+"
                  LABELS stability)
