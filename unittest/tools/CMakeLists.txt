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
