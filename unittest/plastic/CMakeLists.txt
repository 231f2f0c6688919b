# Plasticity decks (fix mps/plastic) run by lmp under mpirun (see cmake/MPSDeckTest.cmake).
include(MPSDeckTest)

# --- Homogeneous uniaxial stress against the material file's curve (in.uniaxial) ------------
# Load past yield to axial strain 0.06 (curve points 1-4 of potentials/copper.mps on the path),
# unload to zero stress; bounds: stress at every curve point 1%, unloading slope against E 1%,
# residual strain against eps_max - sigma_max/E 2%. The deck reads E and the curve from the
# material file and prints "MPS CHECK PASS|FAIL uniaxial FORM DIMd MEASURE: ...".
#   tensor, 3d: log strain, Cauchy stress (the measures of the Hencky/J2 update)
mps_add_deck_test(NAME plastic.uniaxial.tensor3d DECK in.uniaxial NP 1
                  VARS "form=tensor;dim=3" CHECK_LOG "MPS CHECK PASS uniaxial tensor 3d true"
                  LABELS validation plastic)
#   the same with an updated reference (pair_style ... update 0.01, five updates on the way):
#   the deformation is affine, so F fref is exact and the path is the same to round-off
mps_add_deck_test(NAME plastic.uniaxial.tensor3d.update DECK in.uniaxial NP 1
                  VARS "form=tensor;dim=3;update=0.01"
                  CHECK_LOG "MPS CHECK PASS uniaxial tensor 3d true"
                  CHECK_LOG "force evaluations, [1-9][0-9]* reference updates"
                  LABELS validation plastic)
#   pairwise, 2d plane stress on the hexagonal lattice: the same bounds in the measures the
#   pairwise model is built on, engineering strain and nominal stress (doc/validation.md,
#   section 6.1)
mps_add_deck_test(NAME plastic.uniaxial.pairwise2d_hex.engineering DECK in.uniaxial NP 1
                  VARS "form=pairwise;dim=2;measure=engineering"
                  CHECK_LOG "MPS CHECK PASS uniaxial pairwise 2d engineering"
                  LABELS validation plastic)
# Known limitations of the pairwise model, measured and explained in doc/validation.md (6.1):
# in log strain and Cauchy stress its stress runs ahead of the curve by about the strain (6.0%
# at curve point 4) and its unloading slope by about twice the strain (13% at 0.06); on the
# cubic lattice in 3d the fourth moments of the family are not isotropic and the response along
# [100] is 49-66% stiffer and stronger. These tests pass while the deck reports exactly that
# failure, so that a change of the model shows up here and in the page.
mps_add_deck_test(NAME plastic.uniaxial.pairwise2d_hex.true_known_deviation DECK in.uniaxial NP 1
                  VARS "form=pairwise;dim=2"
                  CHECK_LOG "MPS CHECK FAIL uniaxial pairwise 2d true: curve 6\\.0[0-9]+% \\(4 points"
                  LABELS validation plastic known_limitation)
mps_add_deck_test(NAME plastic.uniaxial.pairwise3d_sc.known_deviation DECK in.uniaxial NP 1
                  VARS "form=pairwise;dim=3"
                  CHECK_LOG "MPS CHECK FAIL uniaxial pairwise 3d true: curve 65\\.[0-9]+% \\(4 points"
                  LABELS validation plastic known_limitation)

# --- Plastic regression, decomposition and restart (in.plastic) -----------------------------
# Head-on impact of the two halves of a copper block (2 x 50 m/s), 1000 steps: tensor with
# Johnson-Cook hardening and heating, pairwise with the curve; 2D plane strain (231 particles)
# and 3D (343). References: phase straight on 1 rank, run inside reference/:
#   lmp -in ../in.plastic -var src .. -var plugin mpsplugin.so -var dim D -var form F \
#       -var out plastic.D.F.dump
# Tolerances as in unittest/decks: positions rtol 1e-9 with atol 1e-13 m; velocities, forces and
# plastic strains 1e-8 of their scale as an absolute bound (50 m/s; 2.5e5 N in 2D, 600 N in 3D;
# plastic strain 0.1), temperatures rtol 1e-9. In fact 1, 2 and 4 ranks agree bitwise.
# The dump tolerance of the in.plastic decks (explained below), forces by dimension.
function(plastic_tolerance dim out)
  if(dim EQUAL 2)
    set(ftol 2e-3)
  else()
    set(ftol 6e-6)
  endif()
  set(${out} "--rtol 1e-9 --atol 1e-13 --col vx:0:5e-7 --col vy:0:5e-7 --col vz:0:5e-7 --col fx:0:${ftol} --col fy:0:${ftol} --col fz:0:${ftol} --col f_plast[1]:1e-9:1e-9 --col f_plast[2]:1e-9:0" PARENT_SCOPE)
endfunction()
foreach(dim 2 3)
  plastic_tolerance(${dim} tol)
  foreach(form tensor pairwise)
    set(ref reference/plastic.${dim}.${form}.dump)
    set(cmp "mps.dump:${ref}:${tol}")
    set(vars "dim=${dim};form=${form}")
    set(base plastic.impact${dim}d.${form})
    foreach(np 1 2 4)
      mps_add_deck_test(NAME ${base}.np${np} DECK in.plastic NP ${np} VARS "${vars}"
                        COMPARE "${cmp}" LABELS regression plastic)
    endforeach()
    # The restart file carries the whole plastic history: the run continued from it equals, at
    # step 1000, the same two runs made in one process (split.dump, written by the same deck
    # before the restart run).
    set(name ${base}.restart_vs_split.np4)
    mps_add_deck_test(NAME ${name} DECK in.plastic NP 4 VARS "${vars};phase=restart"
                      COMPARE "mps.dump:${CMAKE_CURRENT_BINARY_DIR}/out/${name}/split.dump:${tol} --frame last"
                      LABELS regression plastic restart)
    # A run boundary, with or without a restart file, must not change the trajectory: the fix
    # commits a step's plastic update when the next step starts, so the setup of the next run
    # re-evaluates the return from the same committed state as the step did. (Committing at the
    # end of the step made this fail for Johnson-Cook, whose return is rate dependent, and for
    # the pairwise bond return: positions off by up to 1e-5 relative at step 1000.)
    foreach(np 1 4)
      set(name ${base}.restart.np${np})
      mps_add_deck_test(NAME ${name} DECK in.plastic NP ${np} VARS "${vars};phase=restart"
                        COMPARE "mps.dump:${ref}:${tol} --frame last"
                        LABELS regression plastic restart)
    endforeach()
  endforeach()
endforeach()

# Control: the rate-independent J2 path (tensor with the curve, 2D) does survive a run boundary
# and a restart within the tolerance (round-off: positions 1e-14 relative at step 1000), so the
# restart file does restore C_p^-1, the plastic strain and the temperature exactly. Reference:
#   lmp -in ../in.plastic -var src .. -var plugin mpsplugin.so -var dim 2 -var form tensor \
#       -var hard curve -var out plastic.2.tensor_curve.dump
plastic_tolerance(2 tol)
set(ref reference/plastic.2.tensor_curve.dump)
set(vars "dim=2;form=tensor;hard=curve")
mps_add_deck_test(NAME plastic.impact2d.tensor_curve.np4 DECK in.plastic NP 4 VARS "${vars}"
                  COMPARE "mps.dump:${ref}:${tol}" LABELS regression plastic)
foreach(np 1 4)
  mps_add_deck_test(NAME plastic.impact2d.tensor_curve.restart.np${np} DECK in.plastic NP ${np}
                    VARS "${vars};phase=restart" COMPARE "mps.dump:${ref}:${tol} --frame last"
                    LABELS regression plastic restart)
endforeach()
# Updated reference configuration (pair_style ... update 0.02: 5 updates in 2D, 3 in 3D, each
# rebuilding the families on the current positions): 1, 2 and 4 ranks and a restart, against
#   lmp -in ../in.plastic -var src .. -var plugin mpsplugin.so -var dim D -var form tensor \
#       -var update 0.02 -var out plastic.D.tensor_update.dump
# with the tolerances above; 1 and 4 ranks and the restart agree bitwise.
# plastic.2.tensor_update.dump and plastic.3.tensor_update.dump were made again on 18 Dec 2026
# (commit 1423628) with that command, because the physics of an update changed, not to make a
# refactor pass: the families are now chosen and weighted by the smaller of the two ends'
# pulled-back distances instead of their mean (which dropped real neighbours in the plane-strain
# strip, doc/validation.md 6.3). Against the old references the velocities move by up to 0.8 m/s
# of the 50 m/s impact (2D) and 4 m/s (3D, at single particles), the plastic strain by 2e-4 of
# 0.097. They were made again, with the same command, when an update began to hand the
# hourglass energy of the replaced reference to fix mps/plastic as plastic work and heat (it
# used to leave the run): the temperatures rise by up to 0.5 K (2D) and 0.7 K (3D) of about
# 300 K, the velocities move by up to 3 mm/s of the 50 m/s impact, the plastic strain by 1e-5.
foreach(dim 2 3)
  plastic_tolerance(${dim} tol)
  set(ref reference/plastic.${dim}.tensor_update.dump)
  set(vars "dim=${dim};form=tensor;update=0.02")
  foreach(np 1 2 4)
    mps_add_deck_test(NAME plastic.impact${dim}d.tensor_update.np${np} DECK in.plastic NP ${np}
                      VARS "${vars}" COMPARE "mps.dump:${ref}:${tol}"
                      CHECK_LOG "reference updates [1-9]" LABELS regression plastic)
  endforeach()
  foreach(np 1 4)
    mps_add_deck_test(NAME plastic.impact${dim}d.tensor_update.restart.np${np} DECK in.plastic
                      NP ${np} VARS "${vars};phase=restart"
                      COMPARE "mps.dump:${ref}:${tol} --frame last" LABELS regression plastic restart)
  endforeach()
endforeach()
