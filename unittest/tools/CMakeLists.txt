# Tests of the project's test tools: mps_dump_compare, mps_period, and mps_add_deck_test with
# tools/run_deck.sh end to end on decks that need no plugin.
include(MPSDeckTest)

# tool_test(NAME TOOL STATUS [EXPECT regex...] ARGS arg...): TOOL run on ARGS in data/ must exit
# with STATUS and print every extended regex.
function(tool_test name tool status)
  cmake_parse_arguments(arg "" "" "EXPECT;ARGS" ${ARGN})
  add_test(NAME tools.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh ${status} ${arg_EXPECT}
                   -- $<TARGET_FILE:${tool}> ${arg_ARGS}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/data)
  set_tests_properties(tools.${name} PROPERTIES LABELS tools)
endfunction()

function(dump_compare_test name status)
  tool_test(dump_compare.${name} mps_dump_compare ${status} ${ARGN})
endfunction()

dump_compare_test(identical 0 EXPECT "PASS: 2 frames match" "max abs/rel error: type 0/0 x 0/0"
                  ARGS ref.dump ref.dump)
dump_compare_test(reordered 0 EXPECT "PASS: 2 frames match" ARGS ref.dump reordered.dump)
dump_compare_test(mismatch 1
                  EXPECT "timestep 100: .* FAIL, 1 of 25 values beyond tolerance"
                         "worst: timestep 100 atom id 4 column y: reference 1.49 test 1.4900012 "
                  ARGS ref.dump mismatch.dump)
# tolerance.dump differs from ref.dump in one value, x of atom 2: 1.5 -> 1.5000015.
dump_compare_test(rtol_within 0 EXPECT "PASS" ARGS --rtol 1.1e-6 ref.dump tolerance.dump)
dump_compare_test(rtol_beyond 1 EXPECT "atom id 2 column x"
                  ARGS --rtol 0.9e-6 ref.dump tolerance.dump)
dump_compare_test(atol_within 0 EXPECT "PASS" ARGS --rtol 0 --atol 1.6e-6 ref.dump tolerance.dump)
dump_compare_test(atol_beyond 1 EXPECT "atom id 2 column x"
                  ARGS --rtol 0 --atol 1.4e-6 ref.dump tolerance.dump)
dump_compare_test(column_tolerance_within 0 EXPECT "PASS"
                  ARGS --col x:0:1.6e-6 ref.dump tolerance.dump)
dump_compare_test(column_tolerance_beyond 1 EXPECT "atom id 2 column x"
                  ARGS --rtol 1e-3 --col x:0:1.4e-6 ref.dump tolerance.dump)
dump_compare_test(columns_subset 0 EXPECT "2 columns" "PASS"
                  ARGS --columns y,z ref.dump tolerance.dump)
dump_compare_test(nan_in_test 1
                  EXPECT "worst: timestep 0 atom id 3 column vx: reference 0 test -?nan"
                  ARGS ref.dump nan.dump)
dump_compare_test(nan_in_both 1 EXPECT "atom id 3 column vx" ARGS nan.dump nan.dump)
dump_compare_test(inf_in_test 1 EXPECT "atom id 5 column z: reference 1.5 test -inf"
                  ARGS ref.dump inf.dump)
dump_compare_test(missing_atom 1
                  EXPECT "atom count differs \\(reference 5, test 4\\)"
                         "missing in test \\(first: id 5\\)"
                  ARGS ref.dump missing_atom.dump)
dump_compare_test(replaced_id 1 EXPECT "missing in test \\(first: id 5\\)"
                  ARGS ref.dump replaced_id.dump)
dump_compare_test(missing_column 1 EXPECT "column vx missing in test"
                  ARGS ref.dump missing_column.dump)
dump_compare_test(timestep_differs 1 EXPECT "frame timesteps differ" ARGS ref.dump timestep.dump)
dump_compare_test(frame_count_differs 1 EXPECT "frame timesteps differ"
                  ARGS ref.dump last_frame.dump)
dump_compare_test(frame_last 0 EXPECT "PASS: 1 frames match"
                  ARGS --frame last ref.dump last_frame.dump)
dump_compare_test(frame_step 0 EXPECT "PASS: 1 frames match"
                  ARGS --frame 100 ref.dump last_frame.dump)
dump_compare_test(frame_step_missing 1 EXPECT "no frame at timestep 0"
                  ARGS --frame 0 ref.dump last_frame.dump)
dump_compare_test(malformed_value 2 EXPECT "malformed_value.dump:12: not a number: 'abc'"
                  ARGS ref.dump malformed_value.dump)
dump_compare_test(truncated 2 EXPECT "truncated.dump:20: unexpected end of file"
                  ARGS ref.dump truncated.dump)
dump_compare_test(missing_file 2 EXPECT "no_such.dump: cannot open" ARGS ref.dump no_such.dump)
dump_compare_test(bad_option 2 EXPECT "unknown option --bogus" ARGS --bogus ref.dump ref.dump)
dump_compare_test(tolerance_for_uncompared_column 2 EXPECT "column is not compared"
                  ARGS --col q:1:1 ref.dump ref.dump)

# period_test(NAME EXPECTED "SETTINGS" [mps_period option...]): see check_period.sh. The signals
# span a non-integer number of periods.
function(period_test name expected settings)
  add_test(NAME tools.period.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_period.sh $<TARGET_FILE:mps_period>
                   ${CMAKE_CURRENT_BINARY_DIR}/period_${name}.txt ${expected} 1e-3 "${settings}"
                   ${ARGN})
  set_tests_properties(tools.period.${name} PROPERTIES LABELS tools)
endfunction()

period_test(damped_noisy 0.2541 "dt=0.002 n=2000 noise=0.1 waves=1:0.2541:3")
period_test(two_frequencies_low_dominant 0.2541
            "dt=0.002 n=2000 noise=0.05 waves=1:0.2541:0,0.4:0.0917:0")
period_test(two_frequencies_high_dominant 0.13
            "dt=0.002 n=2000 noise=0.05 waves=0.3:0.7:0,1:0.13:2")
period_test(column 0.2541 "dt=0.002 n=2000 column=3 waves=1:0.2541:0" --column 3)
period_test(tmin 0.2541 "dt=0.002 n=3000 junk_until=2 waves=1:0.2541:0" --tmin 2)
# Sampled every 10 timesteps, as fix ave/time writes it.
period_test(timestep_units 173.3 "t0=1000 dt=10 n=500 noise=0.1 waves=1:173.3:4000")
tool_test(period.nonuniform mps_period 2 EXPECT "nonuniform.txt:6: spacing" ARGS nonuniform.txt)

# lj decks: the rank counts agree with the np 1 reference to round-off (see decks/in.lj_tiny).
foreach(np 1 2 4)
  mps_add_deck_test(NAME tools.deck.lj_tiny.np${np} DECK decks/in.lj_tiny NP ${np}
                    COMPARE "lj_tiny.dump:decks/lj_tiny.ref.dump:--rtol 1e-8 --atol 1e-10"
                    CHECK_LOG "Loop time of [^ ]+ on ${np} procs for 50 steps with 108 atoms"
                    LABELS tools)
endforeach()
mps_add_deck_test(NAME tools.deck.vars DECK decks/in.vars NP 1 VARS "a=1;b=2"
                  CHECK_LOG "vars: a=1 b=2" "plugin: .*mpsplugin\\.so"
                            "included from the deck folder"
                  LABELS tools)

# run_deck.sh must notice each kind of failure; the message shows it failed for that reason.
mps_add_deck_test(NAME tools.deck.detects_error DECK decks/in.error NP 2 LABELS tools)
mps_add_deck_test(NAME tools.deck.detects_dump_mismatch DECK decks/in.lj_tiny NP 1
                  COMPARE "lj_tiny.dump:data/ref.dump" LABELS tools)
mps_add_deck_test(NAME tools.deck.detects_log_mismatch DECK decks/in.lj_tiny NP 1
                  CHECK_LOG "on 3 procs" LABELS tools)
set_tests_properties(tools.deck.detects_error PROPERTIES
                     PASS_REGULAR_EXPRESSION "run_deck: FAIL: lmp reported an ERROR")
set_tests_properties(tools.deck.detects_dump_mismatch PROPERTIES PASS_REGULAR_EXPRESSION
                     "run_deck: FAIL: lj_tiny.dump differs from [^ ]*ref.dump \\(mps_dump_compare status 1\\)")
set_tests_properties(tools.deck.detects_log_mismatch PROPERTIES
                     PASS_REGULAR_EXPRESSION "run_deck: FAIL: log.lammps does not match /on 3 procs/")

# Launcher stress test: 3 rounds of 24 mpiruns (1 and 2 ranks) started at the same instant, each
# round from an empty temporary base as on a fresh machine; every launch must succeed and leave
# nothing behind (tools/isolate.sh, doc/testing.md). RUN_SERIAL: it loads the machine on purpose.
add_test(NAME tools.mpirun_stress
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpirun_stress.sh
                 ${PROJECT_SOURCE_DIR}/tools/isolate.sh ${MPIEXEC_EXECUTABLE} ${LAMMPS_EXECUTABLE}
                 ${CMAKE_CURRENT_SOURCE_DIR}/decks/in.lj_tiny 3 24)
set_tests_properties(tools.mpirun_stress PROPERTIES LABELS "tools;mpi" TIMEOUT 300 RUN_SERIAL ON
                     PASS_REGULAR_EXPRESSION "mpirun_stress: 72 launches in 3 rounds, 0 failed, 0 rounds left")

# mps_coating on synthetic dumps whose answers hold by construction: spacing 1, a simple-cubic
# substrate (mol 0) 8x8x3 under ZS = 3 in a periodic 8 x 8 box, coating bodies in layers above.
set(coating_args --spacing 1 --top 3 --bonded c_st[2])
function(coating_test name status)
  tool_test(coating.${name} mps_coating ${status} ${ARGN})
endfunction()

# One body, a full 8x8x2 layer: flattening (0.5 (7 + 7) + 1) / (6 128 / pi)^(1/3) = 1.2794.
set(coating_slab_expect
    "box 8 x 8 \\(periodic x y\\)" "bodies present 1, deposited 1, arrived 1"
    "deposition efficiency 1\\.0000" "^thickness 2 m .* 8 x 8 columns of 1 x 1 m"
    "roughness Ra 0 m Rq 0 m" "porosity 0\\.0000 .* 0 of 1024 voxels under the surface empty"
    "flattening mean 1\\.2794 min 1\\.2794 max 1\\.2794 \\(1 splats\\)")
coating_test(slab 0 EXPECT ${coating_slab_expect} "splats: 1 bodies of step 1000 written"
             ARGS ${coating_args} --arrived 1
                  --splats ${CMAKE_CURRENT_BINARY_DIR}/coating_splats.dat coating_slab.dump)
# The same atoms in xu yu zu: the coating's atoms at x = 1.5, 4.5, 7.5 one box length off in +x
# (raw x extent 15), a quarter of the substrate in -y. Wrapping (height map, porosity) and the
# periodic (largest-gap) extent must undo it.
coating_test(unwrapped 0 EXPECT ${coating_slab_expect}
             ARGS ${coating_args} --arrived 1 coating_unwrapped.dump)
# The slab in SI units (l0 = 2.5e-6 m): flattening is scale-free, the lengths scale.
coating_test(slab_si 0
             EXPECT "thickness 5e-06 m .* 8 x 8 columns of 2\\.5e-06 x 2\\.5e-06 m"
                    "roughness Ra 0 m Rq 0 m"
                    "porosity 0\\.0000 \\(voxel 1\\.25e-06 x 1\\.25e-06 x 1\\.25e-06 m, probe 2\\.175e-06"
                    " 0 of 1024 voxels"
                    "flattening mean 1\\.2794"
             ARGS --spacing 2.5e-6 --top 7.5e-6 --bonded c_st[2] coating_slab_si.dump)
# A 2x2x1 hole in the coating's lower layer. At voxel 0.25 the empty voxels (centre farther than
# 0.87 from every atom, counted by brute force) are the inner 6x6 at the hole's two middle voxel
# levels: 72 of 32x32x8.
coating_test(pore 0
             EXPECT "thickness 2 m" "porosity 0\\.0088 .* 72 of 8192 voxels under the surface empty"
             ARGS ${coating_args} --voxel 0.25 coating_pore.dump)
# The same hole at the box edge, x in [0, 2]: the voxels by x = 0 are solid through the atoms at
# x = 7.5 across the periodic boundary only, so the count stays 72.
coating_test(pore_edge 0 EXPECT "porosity 0\\.0088 .* 72 of 8192 voxels under the surface empty"
             ARGS ${coating_args} --voxel 0.25 coating_pore_edge.dump)
# At the default voxel l0/2 a one-layer pore is invisible: every voxel centre lies within
# sqrt(0.75^2 + 2 0.25^2) = 0.83 of an atom of the layer above or below.
coating_test(pore_default_voxel 0 EXPECT "porosity 0\\.0000 .* 0 of 1024 voxels"
             ARGS ${coating_args} coating_pore.dump)
# Substrate jetted up one layer along the row y = 0.5, coated nowhere there, and a 1-layer
# coating on the other rows: those columns take the substrate's height, so the surface is flat.
coating_test(substrate_jet 0 EXPECT "thickness 1 m" "roughness Ra 0 m Rq 0 m"
                                    "porosity 0\\.0000 .* 0 of 512 voxels"
             ARGS ${coating_args} coating_jet.dump)
# Body 1 bonded as a layer, body 2 a cube above it with no bonded pair.
coating_test(de_bonded 0 EXPECT "bodies present 2, deposited 1, arrived 4"
                                "deposition efficiency 0\\.2500" "thickness 1 m"
             ARGS ${coating_args} --arrived 4 coating_de.dump)
coating_test(de_exit 0 EXPECT "bodies present 2, deposited 1, arrived 2"
                              "deposition efficiency 0\\.5000" "thickness 1 m"
             ARGS --spacing 1 --top 3 --exit 6 coating_de.dump)
# Half the footprint 1 layer, half 2 layers (body 2, 4x8x1): flattening 1.6120 (64 atoms, width
# 8) and 1.5232 (32 atoms, width 0.5 (3 + 7) + 1).
coating_test(roughness 0 EXPECT "thickness 1\\.5 m" "roughness Ra 0\\.5 m Rq 0\\.5 m"
                                "flattening mean 1\\.5676 min 1\\.5232 max 1\\.6120 \\(2 splats\\)"
             ARGS ${coating_args} coating_rough.dump)
# A splat wider than half the box: body 1 a 1-layer 7x8 coating (56 atoms) on x = 0.5..6.5, with
# x = 7.5 bare: x extent 6 (8 minus the largest gap, 2), y extent 7, flattening
# (0.5 (6 + 7) + 1) / (6 56 / pi)^(1/3) = 1.5800; thickness 7/8, Ra 0.21875, Rq sqrt(7/64). The
# body's first atom by id is at x = 0.5, so the minimum image from it gave x extent 7 (1.6854).
set(coating_wide_expect
    "^thickness 0\\.875 m" "roughness Ra 0\\.21875 m Rq 0\\.330719 m"
    "porosity 0\\.0000 .* 0 of 448 voxels"
    "flattening mean 1\\.5800 min 1\\.5800 max 1\\.5800 \\(1 splats\\)")
coating_test(wide_splat 0 EXPECT ${coating_wide_expect} "splats: 1 bodies of step 1000 written"
             ARGS ${coating_args}
                  --splats ${CMAKE_CURRENT_BINARY_DIR}/coating_splats_wide.dat coating_wide.dump)
# The same body shifted by 4 across the periodic boundary: x = 4.5..7.5 and 0.5..2.5, x = 3.5
# bare, first atom by id at x = 4.5. The same answers.
coating_test(wide_splat_edge 0 EXPECT ${coating_wide_expect}
             ARGS ${coating_args} coating_wide_edge.dump)
# Step 1000: body 2 in flight above a 1-layer coating; step 2000: it is the second layer.
coating_test(frames_all 0
             EXPECT "step 1000, 320 atoms" "deposited 1, arrived 2" "thickness 1 m"
                    "step 2000, 320 atoms" "deposited 2, arrived 2" "thickness 2 m"
                    "series: 2 snapshots written to .*/coating_series_all\\.dat"
                    "splats: 2 bodies of step 2000 written"
             ARGS ${coating_args} --frame all
                  --series ${CMAKE_CURRENT_BINARY_DIR}/coating_series_all.dat
                  --splats ${CMAKE_CURRENT_BINARY_DIR}/coating_splats_all.dat coating_frames.dump)
coating_test(frames_last 0 EXPECT "^mps_coating: step 2000" "series: 1 snapshot written"
             ARGS ${coating_args} --series ${CMAKE_CURRENT_BINARY_DIR}/coating_series_last.dat
                  coating_frames.dump)

coating_test(missing_mol 2 EXPECT "ERROR: coating_nomol\\.dump:9: no 'mol' column"
             ARGS ${coating_args} coating_nomol.dump)
coating_test(bonded_absent 2
             EXPECT "ERROR: coating_slab\\.dump:9: no 'c_st\\[3\\]' column \\(--bonded\\)"
             ARGS --spacing 1 --top 3 --bonded c_st[3] coating_slab.dump)
coating_test(bad_value 2 EXPECT "ERROR: coating_badvalue\\.dump:12: z: not a number: 'abc'"
             ARGS ${coating_args} coating_badvalue.dump)
coating_test(triclinic 2 EXPECT "ERROR: coating_triclinic\\.dump:5: triclinic box"
             ARGS ${coating_args} coating_triclinic.dump)
coating_test(zero_atoms 2 EXPECT "ERROR: coating_zero\\.dump:4: zero atoms"
             ARGS ${coating_args} coating_zero.dump)
coating_test(missing_file 2 EXPECT "ERROR: no_such\\.dump: cannot open"
             ARGS ${coating_args} no_such.dump)
coating_test(no_spacing 2 EXPECT "ERROR: --spacing L0 is required"
             ARGS --top 3 --bonded c_st[2] coating_slab.dump)
coating_test(no_top 2 EXPECT "ERROR: --top ZS is required"
             ARGS --spacing 1 --bonded c_st[2] coating_slab.dump)
coating_test(no_criterion 2 EXPECT "ERROR: --bonded NAME or --exit Z is required"
             ARGS --spacing 1 --top 3 coating_slab.dump)
coating_test(arrived_too_few 2 EXPECT "ERROR: --arrived 1 is less than the 2 bodies deposited"
             ARGS ${coating_args} --arrived 1 coating_rough.dump)

# tools/vcrit.sh --scan on the axisymmetric deck at its coarsest useful resolution (25 um copper,
# n = 8, runs of about a second): the scan of 4 speeds from 200 to 800 m/s must find a bracket,
# bisect it to 100 m/s and say whether the outcomes were monotonic in the speed.
add_test(NAME tools.vcrit.scan
         COMMAND bash ${PROJECT_SOURCE_DIR}/tools/isolate.sh
                 bash ${PROJECT_SOURCE_DIR}/tools/vcrit.sh --axi --case cu_cu --lo 200 --hi 800
                 --tol 100 --scan 4 --jobs 1 --lmp ${LAMMPS_EXECUTABLE}
                 --plugin $<TARGET_FILE:mpsplugin> -- -var d 25e-6 -var n 8)
set_tests_properties(tools.vcrit.scan PROPERTIES LABELS "tools;coldspray" TIMEOUT 300
                     PASS_REGULAR_EXPRESSION
                     "outcomes (NOT )?monotonic in the speed[^\n]*\nsimulated V_crit \\(cu_cu\\): between [0-9]+ and [0-9]+ m/s")
