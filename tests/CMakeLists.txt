find_package(Catch2 REQUIRED)
find_package(rapidcheck REQUIRED)
include(Catch)

add_executable(granref_tests
  main.cpp
  unit/test_contact.cpp
  unit/test_contact_models.cpp
  unit/test_pinned.cpp
  unit/test_validate_power.cpp
  property/test_restitution.cpp
  unit/test_ledger.cpp
  differential/test_engines_agree.cpp
  unit/test_plates.cpp
  unit/test_polydisperse.cpp
  unit/test_walls.cpp
  unit/test_lammps_deck.cpp
  unit/test_case_file.cpp
  unit/test_slip_detector.cpp
  unit/test_drive.cpp
  unit/test_resumable_run.cpp
  unit/test_checkpoint.cpp
  unit/test_periodic_z.cpp
  unit/test_scene.cpp
  unit/test_rattlers.cpp
  unit/test_log_bins.cpp
  unit/test_replica.cpp
  unit/test_cages.cpp
  unit/test_tools.cpp
  unit/test_validate.cpp
  unit/test_lammps_import.cpp
  unit/test_campaign.cpp
  analysis/test_fits.cpp
  analysis/test_running_exponent.cpp
  unit/test_tsv_reader.cpp
  toy/test_toy.cpp
  unit/test_friction.cpp
  unit/test_integrators.cpp
  unit/test_threads.cpp
  unit/test_cell_grid.cpp
  unit/test_tile.cpp
)
target_include_directories(granref_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(granref_tests PRIVATE granref_lib Catch2::Catch2 rapidcheck rapidcheck_catch)

# RapidCheck's seed is pinned so every CI run checks the same cases.
set(GRANREF_RC_ENV "RC_PARAMS=seed=20261214")
catch_discover_tests(granref_tests
  TEST_SPEC "~[slow]~[e2e]"
  EXTRA_ARGS --warn NoTests
  PROPERTIES ENVIRONMENT "${GRANREF_RC_ENV}" LABELS "fast")
# The reduced end-to-end campaign: part of the default suite (the presets
# exclude only `slow`; it takes seconds) and selectable alone with ctest -L e2e.
# (One label only: catch_discover_tests splits a list of labels into properties.)
catch_discover_tests(granref_tests
  TEST_SPEC "[e2e]"
  EXTRA_ARGS --warn NoTests
  TEST_PREFIX "e2e: "
  PROPERTIES ENVIRONMENT "${GRANREF_RC_ENV}" LABELS "e2e")
# Slow properties run 10 cases (each case of the toy-model property is six
# simulations of ~1e6 steps).
catch_discover_tests(granref_tests
  TEST_SPEC "[slow]"
  EXTRA_ARGS --warn NoTests
  TEST_PREFIX "slow: "
  PROPERTIES ENVIRONMENT "RC_PARAMS=seed=20261214 max_success=10" LABELS "slow")

# The granref program: bad case files are refused before any work, with the
# key and its range on stderr and a non-zero exit; an unstable run says why.
set(CASES ${CMAKE_CURRENT_SOURCE_DIR}/data/cases)
function(granref_cli_failure name expect)
  add_test(NAME cli_${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:granref>;run;${CASES}/${name}.toml;-o;${CMAKE_CURRENT_BINARY_DIR}/cli-${name}"
            "-DEXPECT=${expect}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_failure.cmake)
  set_tests_properties(cli_${name} PROPERTIES LABELS "fast;cli")
endfunction()
granref_cli_failure(bad_e "contact\\.e. = 1.5 is out of range: accepted \\(0, 1\\]")
granref_cli_failure(bad_dt "integrate\\.dt. = 0 is out of range: accepted \\(0, inf\\)")
granref_cli_failure(bad_N "scene\\.N. = 0 is out of range: accepted \\[1, 10000000\\]")
granref_cli_failure(unknown_key "unknown key .contact\\.restitution.")
granref_cli_failure(wrong_type "scene\\.N. must be an integer")
granref_cli_failure(bad_method "integrate\\.method. = \"leapfrog\" is not accepted: one of \"velocity_verlet\"")
granref_cli_failure(unstable "unstable at step [0-9]+.*too large for k_n")
granref_cli_failure(coarse_dt "integrate\\.dt = 0\\.5 resolves the grain-grain contact .* in 0\\.141 steps: accepted dt <= t_c / 10")
add_test(NAME cli_tiny_run
  COMMAND ${CMAKE_COMMAND} -DGRANREF=$<TARGET_FILE:granref> -DCASE=${CASES}/tiny.toml
          -DDIR=${CMAKE_CURRENT_BINARY_DIR}/cli-tiny -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/tiny_run.cmake)
set_tests_properties(cli_tiny_run PROPERTIES LABELS "fast;cli")
add_test(NAME cli_defaults COMMAND granref defaults)
set_tests_properties(cli_defaults PROPERTIES LABELS "fast;cli" PASS_REGULAR_EXPRESSION "\\[contact\\].*e = 0\\.88")

granref_cli_failure(bad_campaign_key "unknown key .campaign\\.set\\[0\\]\\.delta.")
# The documented campaign command on a reduced case, from an empty folder.
add_test(NAME cli_campaign_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_CURRENT_BINARY_DIR}/cli-campaign)
set_tests_properties(cli_campaign_clean PROPERTIES FIXTURES_SETUP cli_campaign LABELS "e2e")
add_test(NAME cli_campaign_small
  COMMAND granref campaign ${CASES}/campaign_small.toml -o ${CMAKE_CURRENT_BINARY_DIR}/cli-campaign -j 2)
set_tests_properties(cli_campaign_small PROPERTIES LABELS "e2e" FIXTURES_REQUIRED cli_campaign
  FIXTURES_SETUP cli_campaign_done
  PASS_REGULAR_EXPRESSION "campaign: 2 slips, 2 replicas \\(2 run now")
# A file that is not a checkpoint is refused with the reason, exit 2.
add_test(NAME cli_replica_not_a_checkpoint
  COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:granref>;replica;${CASES}/tiny.toml"
          "-DEXPECT=not a usable granref checkpoint: .*wrong magic" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_failure.cmake)
set_tests_properties(cli_replica_not_a_checkpoint PROPERTIES LABELS "cli")
add_test(NAME cli_resume_not_a_checkpoint
  COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:granref>;resume;${CASES}/tiny.toml"
          "-DEXPECT=not a usable granref checkpoint" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_failure.cmake)
set_tests_properties(cli_resume_not_a_checkpoint PROPERTIES LABELS "cli")
# granref analyze on that folder: the table, analysis.json (figures skipped here: see docs/analysis.md).
add_test(NAME cli_analyze_small COMMAND granref analyze ${CMAKE_CURRENT_BINARY_DIR}/cli-campaign --no-plots --tau-min 2)
set_tests_properties(cli_analyze_small PROPERTIES LABELS "e2e" FIXTURES_REQUIRED cli_campaign_done
  PASS_REGULAR_EXPRESSION "s0001-d1-q1.*wrote .*analysis\\.json")
# The exported LAMMPS deck runs with Debian's lmp (tiny case: 60 grains + 2 x 32 plate grains).
add_test(NAME cli_export_lammps_runs
  COMMAND ${CMAKE_COMMAND} -DGRANREF=$<TARGET_FILE:granref> -DCASE=${CASES}/tiny.toml
          -DDIR=${CMAKE_CURRENT_BINARY_DIR}/cli-lammps -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/lammps_deck_runs.cmake)
set_tests_properties(cli_export_lammps_runs PROPERTIES LABELS "cli")

# The paper campaigns' committed outputs (validation/campaign/paper: frictionless,
# paper-friction: frictional, screen-closest: the early-regime screen's closest
# variant's Fig. 5 set; docs/validation.md): the analysis re-run on them
# reports the numbers of docs/validation.md (expected-analysis.json, within
# their error bars: check_analysis.py), and one replica of each re-simulated
# from its committed start to tau = 100 reproduces its committed bins digit for
# digit (engine drift: the pile is chaotic, any change of arithmetic shows).
foreach(pair "paper:s0003-d10-q1" "paper-friction:s0013-d2-q1" "screen-closest:s0001-d10-q1")
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 name)
  list(GET pair 1 drift)
  set(dir ${PROJECT_SOURCE_DIR}/validation/campaign/${name})
  set(tag ${name})
  string(REPLACE "-" "_" tag "${tag}")
  add_test(NAME campaign_${tag}_copy COMMAND ${CMAKE_COMMAND} -E copy_directory ${dir} ${CMAKE_CURRENT_BINARY_DIR}/campaign-${name})
  set_tests_properties(campaign_${tag}_copy PROPERTIES FIXTURES_SETUP campaign_${tag} LABELS "campaign")
  add_test(NAME campaign_${tag}_analyze COMMAND granref analyze ${CMAKE_CURRENT_BINARY_DIR}/campaign-${name} --no-plots)
  set_tests_properties(campaign_${tag}_analyze PROPERTIES FIXTURES_REQUIRED campaign_${tag}
    FIXTURES_SETUP campaign_${tag}_analysed LABELS "campaign")
  add_test(NAME campaign_${tag}_analysis_regression
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/validation/campaign/check_analysis.py
            ${dir}/expected-analysis.json ${CMAKE_CURRENT_BINARY_DIR}/campaign-${name}/analysis.json)
  set_tests_properties(campaign_${tag}_analysis_regression PROPERTIES FIXTURES_REQUIRED campaign_${tag}_analysed
    LABELS "campaign")
  add_test(NAME campaign_${tag}_replica_rerun_run
    COMMAND granref replica ${dir}/replicas/${drift}.start.ckpt --tau-max 110
            -o ${CMAKE_CURRENT_BINARY_DIR}/campaign-rerun-${name} --prefix ${drift})
  set_tests_properties(campaign_${tag}_replica_rerun_run PROPERTIES FIXTURES_SETUP campaign_${tag}_rerun LABELS "campaign")
  add_test(NAME campaign_${tag}_replica_rerun
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/validation/campaign/check_replica_prefix.py
            ${dir}/replicas/${drift}.bins.tsv ${CMAKE_CURRENT_BINARY_DIR}/campaign-rerun-${name}/${drift}.bins.tsv 100)
  set_tests_properties(campaign_${tag}_replica_rerun PROPERTIES FIXTURES_REQUIRED campaign_${tag}_rerun LABELS "campaign")
endforeach()
# The tau_c collapse of Eq. 2 across slips (docs/analysis.md "The collapse
# test"), recomputed from the committed bins: it fails unless the data show the
# verdict recorded here and the joint psi1, psi2 are those recorded
# (docs/validation.md):
# - frictionless: no collapse with alpha derived from its psi1;
# - frictional (Fig. 5 set, Delta = 10, to tau = 1e5): the joint Eq. 1 fit does
#   not converge and no tau_c is determined (one power law to 1e5), so Eq. 2
#   cannot be tested; the raw curves agree within the replica noise, with the
#   shared psi;
# - the early-regime screen's closest variant (mu = 0.1, its Fig. 5 set to
#   1e5): the joint fit converges (psi1 near the paper's 1.3, but tau_c of
#   17-315), and Eq. 2 with the derived alpha leaves the rescaled spread beyond
#   the noise bound.
set(collapse_verdict_paper "no collapse")
set(collapse_verdict_paper-friction "tau_c not determined: raw curves agree within noise")
set(collapse_verdict_screen-closest "no collapse")
foreach(name paper paper-friction screen-closest)
  string(REPLACE "-" "_" tag "${name}")
  add_test(NAME campaign_${tag}_collapse
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/validation/campaign/check_collapse.py
            ${CMAKE_CURRENT_BINARY_DIR}/campaign-${name}
            ${PROJECT_SOURCE_DIR}/validation/campaign/${name}/expected-analysis.json
            --expect "${collapse_verdict_${name}}")
  set_tests_properties(campaign_${tag}_collapse PROPERTIES FIXTURES_REQUIRED campaign_${tag}_analysed LABELS "campaign")
endforeach()
# Eq. 2 without fits (docs/validation.md "The frictional campaign (mu = 0.5)",
# its "Eq. 2 without fits"), recomputed from the bins by
# validation/campaign/check_fit_free.py: each asserts the verdict the data
# show and whether the curves' own time scales beat shuffled ones (p < 0.05).
# A curve without a measured time scale (no crossing, or psi past midway at
# the first centre: tau_x only a bound) is left out and named in analysis.json.
# The one claim that they do (the frictional Q sweep by tau_x, Q = 10 left
# out: the spread falls 0.144 -> 0.126, p = 0.025) must fail, naming the control, when the
# time scales are assigned to the wrong curves (_rotated_*); a "no collapse"
# with p >= 0.05 is what shuffled scales give too, so it has no such control
# and is held as it is.
function(campaign_fit_free name group index scale verdict control)
  string(REPLACE "-" "_" tag "${name}")
  add_test(NAME campaign_${tag}_fit_free_${group}_${index}_${scale}
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/validation/campaign/check_fit_free.py
            ${CMAKE_CURRENT_BINARY_DIR}/campaign-${name} ${group} ${index} ${scale} --expect "${verdict}" --control ${control}
            ${ARGN})
  set_tests_properties(campaign_${tag}_fit_free_${group}_${index}_${scale} PROPERTIES
    FIXTURES_REQUIRED campaign_${tag}_analysed LABELS "campaign")
endfunction()
campaign_fit_free(paper-friction across_Q 0 tau_x "raw curves agree within noise" better)
campaign_fit_free(paper-friction across_Q 0 tau_b "no collapse" not-better)
campaign_fit_free(paper-friction across_slips 1 tau_x "no collapse" not-better)
campaign_fit_free(paper-friction across_slips 1 tau_b "no collapse" not-better)
campaign_fit_free(screen-closest across_slips 0 tau_x "no collapse" not-better)
campaign_fit_free(screen-closest across_slips 0 tau_b "no collapse" not-better)
foreach(rotate 1 3)
  add_test(NAME campaign_paper_friction_fit_free_across_Q_0_tau_x_rotated_${rotate}
    COMMAND ${CMAKE_COMMAND} "-DCMD=/usr/bin/python3;${PROJECT_SOURCE_DIR}/validation/campaign/check_fit_free.py;${CMAKE_CURRENT_BINARY_DIR}/campaign-paper-friction;across_Q;0;tau_x;--expect;raw curves agree within noise;--control;better;--rotate;${rotate}"
            "-DEXPECT=FAIL p_shuffled = [0-9.]+: the assignment is not better than shuffled ones"
            -DSTREAM=stdout -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_failure.cmake)
  set_tests_properties(campaign_paper_friction_fit_free_across_Q_0_tau_x_rotated_${rotate} PROPERTIES
    FIXTURES_REQUIRED campaign_paper_friction_analysed LABELS "campaign")
endforeach()
# granref tile and the interleaved granref bench of two checkpoints (the scaling harness's tools).
add_test(NAME cli_tile_and_bench
  COMMAND ${CMAKE_COMMAND} -DGRANREF=$<TARGET_FILE:granref> -DCASE=${CASES}/tiny.toml
          -DDIR=${CMAKE_CURRENT_BINARY_DIR}/cli-tile -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/tile_and_bench.cmake)
set_tests_properties(cli_tile_and_bench PROPERTIES LABELS "cli")
# granref and LAMMPS, force by force over 40 steps: with friction (gran/hooke/history,
# gran/hertz/history for Silbert's model H, pair granular for the rolling model;
# LAMMPS' damping convention, tangential dashpot on) and without (gran/hooke).
foreach(kind tiny_friction tiny_lammps_damping tiny_hertz tiny_rolling)
  add_test(NAME cli_lammps_forces_agree_${kind}
    COMMAND ${CMAKE_COMMAND} -DGRANREF=$<TARGET_FILE:granref> -DCASE=${CASES}/${kind}.toml
            -DDIR=${CMAKE_CURRENT_BINARY_DIR}/cli-lammps-forces-${kind}
            -DCOMPARE=${PROJECT_SOURCE_DIR}/validation/lammps/compare_forces.py
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/lammps_forces_agree.cmake)
  set_tests_properties(cli_lammps_forces_agree_${kind} PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "agree on 3 frames")
endforeach()
# granref toy --seeds reports psi over an ensemble with its interval, and labels one fit's error as what it is.
add_test(NAME cli_toy_seeds COMMAND granref toy --t-max 1500 --seeds 3 -o ${CMAKE_CURRENT_BINARY_DIR}/cli-toy)
set_tests_properties(cli_toy_seeds PROPERTIES LABELS "cli"
  PASS_REGULAR_EXPRESSION "fit s\\.e\\. [0-9.]+ on this one trajectory.*psi over 3 seeds \\(1\\.\\.3\\): [0-9.]+ \\+- [0-9.]+ \\(95% Student-t")

# Tables in the docs that a program computes are checked against a fresh run
# where it is cheap (tests/docs/check_doc_table.py): the restitution table of
# docs/design.md (2 s).
add_test(NAME docs_restitution_table
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_doc_table.py ${PROJECT_SOURCE_DIR}/docs/design.md
          -- $<TARGET_FILE:restitution_convergence>)
set_tests_properties(docs_restitution_table PROPERTIES LABELS "docs")
add_test(NAME docs_tsuji_table
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_doc_table.py ${PROJECT_SOURCE_DIR}/docs/model.md
          -- $<TARGET_FILE:tsuji_restitution>)
set_tests_properties(docs_tsuji_table PROPERTIES LABELS "docs")
# docs/model.md's parameter tables say what `granref defaults` says (every key,
# default and range), and every pointer in the repository leads inside it (a
# cited section exists; nothing points outside or to issue numbers).
add_test(NAME docs_parameter_table
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_parameter_table.py ${PROJECT_SOURCE_DIR}/docs/model.md
          $<TARGET_FILE:granref>)
add_test(NAME docs_references
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_doc_references.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_parameter_table docs_references PROPERTIES LABELS "docs")

# granref validate (docs/validation-of-other-codes.md), label crosscode:
# granref's own engines pass every case; Debian's lmp and liggghts show exactly
# the findings recorded in validation/crosscode/check_findings.py; a missing,
# crashing or garbage-writing program is a failure naming the case, never a pass.
add_test(NAME crosscode_validate_granref COMMAND granref validate --code granref -o ${CMAKE_CURRENT_BINARY_DIR}/validate-granref)
set_tests_properties(crosscode_validate_granref PROPERTIES FIXTURES_SETUP validate_granref)
# LAMMPS: exactly the CI line of docs/validation-of-other-codes.md, which must
# pass (exit 0); LIGGGHTS fails its documented differences (exit 1).
add_test(NAME crosscode_validate_lammps_run
  COMMAND granref validate --code lammps -o ${CMAKE_CURRENT_BINARY_DIR}/validate-lammps)
set_tests_properties(crosscode_validate_lammps_run PROPERTIES FIXTURES_SETUP validate_lammps LABELS "crosscode")
add_test(NAME crosscode_validate_liggghts_run
  COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:granref>;validate;--code;liggghts;-o;${CMAKE_CURRENT_BINARY_DIR}/validate-liggghts"
          "-DEXPECT=of [0-9]+ checks pass; failed cases: .*FAIL \\(documented: LIGGGHTS applies|FAIL \\(documented: LIGGGHTS applies.*failed cases:"
          -DSTREAM=stdout -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_failure.cmake)
set_tests_properties(crosscode_validate_liggghts_run PROPERTIES FIXTURES_SETUP validate_liggghts LABELS "crosscode")
foreach(code lammps liggghts)
  add_test(NAME crosscode_validate_${code}_findings
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/validation/crosscode/check_findings.py
            ${CMAKE_CURRENT_BINARY_DIR}/validate-${code}/validate.json ${CMAKE_CURRENT_BINARY_DIR}/validate-granref/validate.json)
  set_tests_properties(crosscode_validate_${code}_findings PROPERTIES FIXTURES_REQUIRED "validate_${code};validate_granref"
    LABELS "crosscode")
endforeach()
# The adapter protocol (docs/validation-of-other-codes.md "Bringing your own
# code"): LAMMPS behind validation/adapters/lammps.py, its deck built from
# case.json alone, gives the built-in runner's table to the last digit; a case
# the adapter cannot express is NOT RUN with its reason; a failing adapter is
# a failure naming it.
set(ADAPTER_LAMMPS "/usr/bin/python3 ${PROJECT_SOURCE_DIR}/validation/adapters/lammps.py {case_dir}")
add_test(NAME crosscode_adapter_lammps_run
  COMMAND granref validate --code cmd --damping-convention mass_velocity --run ${ADAPTER_LAMMPS}
          -o ${CMAKE_CURRENT_BINARY_DIR}/validate-adapter-lammps)
set_tests_properties(crosscode_adapter_lammps_run PROPERTIES FIXTURES_SETUP validate_adapter_lammps)
add_test(NAME crosscode_adapter_lammps_table
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/validation/adapters/same_table.py
          ${CMAKE_CURRENT_BINARY_DIR}/validate-adapter-lammps/validate.json ${CMAKE_CURRENT_BINARY_DIR}/validate-lammps/validate.json)
set_tests_properties(crosscode_adapter_lammps_table PROPERTIES FIXTURES_REQUIRED "validate_adapter_lammps;validate_lammps")
add_test(NAME crosscode_adapter_not_run
  COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:granref>;validate;--code;cmd;--run;${ADAPTER_LAMMPS};--only;normal_impact_grain_wall;normal_impact_grain_grain;-o;${CMAKE_CURRENT_BINARY_DIR}/validate-adapter-not-run"
          "-DEXPECT=normal_impact_grain_wall +\\(not run\\) +NOT RUN: adapter: every pair has its own eta.*6 of 6 checks pass"
          -DSTREAM=stdout -DRC=0 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_failure.cmake)
add_test(NAME crosscode_adapter_failing
  COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:granref>;validate;--code;cmd;--run;false {case_dir};--only;packing_forces;-o;${CMAKE_CURRENT_BINARY_DIR}/validate-adapter-failing"
          "-DEXPECT=packing_forces +\\(did not run\\) +FAIL: cmd: the adapter 'false {case_dir}' failed \\(exit status 1\\)"
          -DSTREAM=stdout -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_failure.cmake)
set_tests_properties(crosscode_adapter_lammps_run crosscode_adapter_lammps_table crosscode_adapter_not_run
  crosscode_adapter_failing PROPERTIES LABELS "crosscode")
# Yade through validation/adapters/yade.py, the protocol's second adapter
# (`granref validate --code yade`; docs/validation-of-other-codes.md "Yade"):
# its findings, held to the recorded set of failing checks
# (validation/adapters/yade_findings.txt). The default suite runs the normal
# impacts (tests 1, 3), the oblique ones on a plane at constant v_n (test 5),
# the hooke cases the linear law runs (the clamped normal and sliding
# impacts, the sticking one) and one it cannot express (NOT RUN);
# crosscode_adapter_yade_all (slow) runs every case.
foreach(set quick all)
  if(set STREQUAL "quick")
    set(only "--only;chung_ooi_1;chung_ooi_3;chung_ooi_5;normal_impact_clamped;oblique_impact_sliding_clamped;oblique_impact_sticking;normal_impact_grain_grain;")
  else()
    set(only "")
  endif()
  add_test(NAME crosscode_adapter_yade_${set}_run
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:granref>;validate;--code;yade;${only}-o;${CMAKE_CURRENT_BINARY_DIR}/validate-adapter-yade-${set}"
            "-DEXPECT=chung_ooi_1 .* pass.*failed cases: .*chung_ooi_5"
            -DSTREAM=stdout -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_failure.cmake)
  set_tests_properties(crosscode_adapter_yade_${set}_run PROPERTIES FIXTURES_SETUP validate_adapter_yade_${set})
  add_test(NAME crosscode_adapter_yade_${set}_findings
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/validation/crosscode/check_findings.py --as-yade
            ${CMAKE_CURRENT_BINARY_DIR}/validate-adapter-yade-${set}/validate.json
            ${PROJECT_SOURCE_DIR}/validation/adapters/yade_findings.txt)
  set_tests_properties(crosscode_adapter_yade_${set}_findings PROPERTIES FIXTURES_REQUIRED validate_adapter_yade_${set})
endforeach()
set_tests_properties(crosscode_adapter_yade_quick_run crosscode_adapter_yade_quick_findings PROPERTIES LABELS "crosscode")
set_tests_properties(crosscode_adapter_yade_all_run crosscode_adapter_yade_all_findings PROPERTIES LABELS "crosscode;slow")
# LIGGGHTS' packing difference isolated: on two grains at a new contact the
# dashpot above mu |f_n| is zeroed by granref and LAMMPS and kept whole by
# LIGGGHTS (deviations as predicted, to 1e-9); a plain model of LIGGGHTS' rule
# reproduces its packing forces to 1e-10, granref's rule gives the 7% and 47%.
add_test(NAME crosscode_liggghts_coulomb
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/validation/crosscode/liggghts_coulomb.py $<TARGET_FILE:granref>
          ${CMAKE_CURRENT_BINARY_DIR}/liggghts-coulomb)
add_test(NAME crosscode_validate_liggghts_packing_model
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/validation/crosscode/liggghts_packing_model.py
          ${CMAKE_CURRENT_BINARY_DIR}/validate-liggghts/work/packing_forces)
set_tests_properties(crosscode_validate_liggghts_packing_model PROPERTIES FIXTURES_REQUIRED validate_liggghts)
set_tests_properties(crosscode_liggghts_coulomb crosscode_validate_liggghts_packing_model PROPERTIES LABELS "crosscode")
# A failing `granref validate --code lammps ARGN...`: non-zero exit and `stream`
# (stderr or stdout) matching `expect`.
function(granref_validate_failure name stream expect)
  add_test(NAME crosscode_validate_${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:granref>;validate;--code;lammps;${ARGN};-o;${CMAKE_CURRENT_BINARY_DIR}/validate-${name}"
            "-DEXPECT=${expect}" -DSTREAM=${stream} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_failure.cmake)
  set_tests_properties(crosscode_validate_${name} PROPERTIES LABELS "crosscode")
endfunction()
set(FAKE_LMP ${CMAKE_CURRENT_SOURCE_DIR}/data/fake-lmp)
granref_validate_failure(no_such_bin stderr "--bin /nonexistent/lmp: not an executable file" --bin /nonexistent/lmp)
granref_validate_failure(crashing_bin stdout
  "normal_impact_grain_grain +\\(did not run\\) +FAIL: lammps: /bin/false failed \\(exit status 1\\)"
  --bin /bin/false --only normal_impact_grain_grain)
granref_validate_failure(garbage_output stdout
  "normal_impact_grain_wall +\\(did not run\\) +FAIL: .*dump.forces: step 16: 'nan' is not a finite number"
  --bin ${FAKE_LMP}/garbage.sh --only normal_impact_grain_wall)
granref_validate_failure(missing_output stdout "packing_forces +\\(did not run\\) +FAIL: .*dump.forces: no dump written"
  --bin ${FAKE_LMP}/silent.sh --only packing_forces)
granref_validate_failure(missing_series stdout
  "stick_slip_short +\\(did not run\\) +FAIL: .*plate.series: no plate series written"
  --bin ${FAKE_LMP}/silent.sh --only stick_slip_short)
# --code yade's own flags: a yade program that is none, and a damping
# convention named for a code whose convention is its own, are refused
# before any case runs (exit 2).
add_test(NAME cli_validate_yade_no_such_bin
  COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:granref>;validate;--code;yade;--bin;/nonexistent/yade;-o;${CMAKE_CURRENT_BINARY_DIR}/validate-yade-no-bin"
          "-DEXPECT=validate --code yade: --bin /nonexistent/yade: not an executable file" -DRC=2
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_failure.cmake)
add_test(NAME cli_validate_convention_not_adapter
  COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:granref>;validate;--code;lammps;--damping-convention;mass_velocity;-o;${CMAKE_CURRENT_BINARY_DIR}/validate-convention"
          "-DEXPECT=validate --damping-convention: only with --code cmd or yade" -DRC=2
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_failure.cmake)
set_tests_properties(cli_validate_yade_no_such_bin cli_validate_convention_not_adapter PROPERTIES LABELS "fast;cli")
set_tests_properties(crosscode_validate_granref PROPERTIES LABELS "crosscode")
# A case NOT RUN (its law not exported to the code) does not decide the exit
# status: LIGGGHTS on model H (not exported) and a hooke impact (passes) exits 0,
# the table naming the case not run and why.
add_test(NAME crosscode_validate_not_run
  COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:granref>;validate;--code;liggghts;--only;hertz_normal_impact;normal_impact_grain_grain;-o;${CMAKE_CURRENT_BINARY_DIR}/validate-not-run"
          "-DEXPECT=hertz_normal_impact +\\(not run\\) +NOT RUN: export-liggghts: only the hooke normal model.*6 of 6 checks pass; not run \\(law not exported to this code\\): hertz_normal_impact"
          -DSTREAM=stdout -DRC=0 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_failure.cmake)
set_tests_properties(crosscode_validate_not_run PROPERTIES LABELS "crosscode")
# The cases on a state the user brings (--state): granref on the committed
# frictional replica start (1200 particles, plates, spins), every check passing;
# a state case without --state, and a state that is no checkpoint, refused.
add_test(NAME crosscode_validate_state
  COMMAND granref validate --code granref --only state_forces state_trajectory -o ${CMAKE_CURRENT_BINARY_DIR}/validate-state
          --state ${PROJECT_SOURCE_DIR}/validation/campaign/paper-friction/replicas/s0013-d2-q1.start.ckpt)
set_tests_properties(crosscode_validate_state PROPERTIES LABELS "crosscode")
granref_validate_failure(state_case_without_state stderr "--only state_forces: no such case .*give --state CKPT for it"
  --only state_forces)
granref_validate_failure(state_not_a_checkpoint stderr "--state: .*not a usable granref checkpoint"
  --state ${CMAKE_CURRENT_SOURCE_DIR}/data/fake-lmp/silent.sh)

# cmake --install puts granref and its plotting scripts under a prefix; the
# installed program finds the scripts relative to itself (io/resources.hpp),
# not in this source tree.
add_test(NAME install_prefix COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${CMAKE_CURRENT_BINARY_DIR}/installed)
set_tests_properties(install_prefix PROPERTIES FIXTURES_SETUP installed LABELS "e2e")
add_test(NAME install_copy_campaign
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_BINARY_DIR}/cli-campaign ${CMAKE_CURRENT_BINARY_DIR}/installed-campaign)
set_tests_properties(install_copy_campaign PROPERTIES FIXTURES_REQUIRED cli_campaign_done FIXTURES_SETUP installed_campaign
  LABELS "e2e")
# ... and the Yade adapter (stderr names it): a case it cannot express is
# NOT RUN by the installed script (nothing checked: exit 6, where a failing
# adapter would be 1), no yade started.
add_test(NAME install_validate_yade_adapter
  COMMAND ${CMAKE_COMMAND} "-DCMD=${CMAKE_CURRENT_BINARY_DIR}/installed/bin/granref;validate;--code;yade;--only;hertz_normal_impact;-o;${CMAKE_CURRENT_BINARY_DIR}/installed-validate-yade"
          "-DEXPECT=validate yade: each case through /usr/bin/python3 '[^']*/installed/share/granref/adapters/yade.py' {case_dir}"
          -DRC=6 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_failure.cmake)
set_tests_properties(install_validate_yade_adapter PROPERTIES FIXTURES_REQUIRED installed LABELS "e2e")
add_test(NAME install_analyze_with_figures
  COMMAND ${CMAKE_CURRENT_BINARY_DIR}/installed/bin/granref analyze ${CMAKE_CURRENT_BINARY_DIR}/installed-campaign --tau-min 2)
set_tests_properties(install_analyze_with_figures PROPERTIES FIXTURES_REQUIRED "installed;installed_campaign" LABELS "e2e"
  PASS_REGULAR_EXPRESSION "figures by [^\n]*/installed/share/granref/plots/plot_campaign\\.py.*wrote [^\n]*fig3_rattlers_backbone\\.png")
# granref import-lammps: export-lammps' data file read back gives the same forces and trajectory.
add_test(NAME cli_import_lammps_roundtrip
  COMMAND ${CMAKE_COMMAND} -DGRANREF=$<TARGET_FILE:granref> -DCASE=${CASES}/tiny_friction.toml
          -DDIR=${CMAKE_CURRENT_BINARY_DIR}/cli-import -DCOMPARE=${PROJECT_SOURCE_DIR}/validation/lammps/compare_forces.py
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/import_roundtrip.cmake)
set_tests_properties(cli_import_lammps_roundtrip PROPERTIES LABELS "cli")
# docs/validation.md's four-column table (paper | frictionless | frictional |
# the screen's closest variant) is what report.py prints from the analyses the campaign tests just ran.
add_test(NAME docs_validation_table
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_doc_table.py ${PROJECT_SOURCE_DIR}/docs/validation.md
          --block 1 -- /usr/bin/python3 ${PROJECT_SOURCE_DIR}/validation/campaign/report.py
          --friction ${CMAKE_CURRENT_BINARY_DIR}/campaign-paper-friction
          --closest ${CMAKE_CURRENT_BINARY_DIR}/campaign-screen-closest ${CMAKE_CURRENT_BINARY_DIR}/campaign-paper)
set_tests_properties(docs_validation_table PROPERTIES LABELS "docs"
  FIXTURES_REQUIRED "campaign_paper_analysed;campaign_paper_friction_analysed;campaign_screen_closest_analysed")

# docs/validation.md's early-regime screen table is what report.py prints from
# the committed variants' outputs (validation/screen/<variant>/) analysed now.
add_test(NAME docs_screen_table
  COMMAND bash ${PROJECT_SOURCE_DIR}/validation/screen/regenerate.sh --check $<TARGET_FILE:granref>
          ${CMAKE_CURRENT_BINARY_DIR}/screen-table)
set_tests_properties(docs_screen_table PROPERTIES LABELS "docs")
# The steep passage's detector (validation/screen/passage.py) on curves whose
# answer is known: Eq. 1 has none, an overshoot has one, noise hides it.
add_test(NAME screen_passage_detector
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/validation/screen/test_passage.py)
set_tests_properties(screen_passage_detector PROPERTIES LABELS "docs")
# docs/validation.md "The rattlers' K from their cages": the committed
# per-replica table is what validation/campaign/cage_model.py writes now
# (deterministic: seeded Monte Carlo, the toy, the committed replicas; 54 s).
add_test(NAME docs_cage_model_run
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/validation/campaign/cage_model.py $<TARGET_FILE:granref>
          ${CMAKE_CURRENT_BINARY_DIR}/cage-model)
set_tests_properties(docs_cage_model_run PROPERTIES LABELS "docs;slow" FIXTURES_SETUP cage_model)
add_test(NAME docs_cage_model_table
  COMMAND ${CMAKE_COMMAND} -E compare_files ${CMAKE_CURRENT_BINARY_DIR}/cage-model/cage_model.tsv
          ${PROJECT_SOURCE_DIR}/docs/figures/cage_model.tsv)
set_tests_properties(docs_cage_model_table PROPERTIES LABELS "docs;slow" FIXTURES_REQUIRED cage_model)

# One exit-code policy for every command (README "Exit codes"): each command's
# outcomes provoked, the codes checked, and the README's table against them.
add_test(NAME cli_exit_codes
  COMMAND ${CMAKE_COMMAND} -DGRANREF=$<TARGET_FILE:granref> -DCASES=${CASES}
          -DFAKE=${CMAKE_CURRENT_SOURCE_DIR}/data/fake-lmp/garbage.sh
          -DINTERRUPT=${CMAKE_CURRENT_SOURCE_DIR}/cli/interrupt_when.sh -DREADME=${PROJECT_SOURCE_DIR}/README.md
          -DDIR=${CMAKE_CURRENT_BINARY_DIR}/cli-exit-codes -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/exit_codes.cmake)
set_tests_properties(cli_exit_codes PROPERTIES LABELS "cli")
# validate --junit: the file's structure against validate.json, on a passing
# run (granref) and on a failing one (a fake lmp that writes garbage).
add_test(NAME cli_validate_junit
  COMMAND sh -c "rm -rf '${CMAKE_CURRENT_BINARY_DIR}/cli-junit' && \
    $<TARGET_FILE:granref> validate --code granref --only normal_impact_grain_grain oblique_impact_sliding \
      -o '${CMAKE_CURRENT_BINARY_DIR}/cli-junit/pass' --junit '${CMAKE_CURRENT_BINARY_DIR}/cli-junit/pass.xml' && \
    /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/cli/check_junit.py' '${CMAKE_CURRENT_BINARY_DIR}/cli-junit/pass.xml' \
      '${CMAKE_CURRENT_BINARY_DIR}/cli-junit/pass/validate.json' && \
    { $<TARGET_FILE:granref> validate --code lammps --bin '${CMAKE_CURRENT_SOURCE_DIR}/data/fake-lmp/garbage.sh' \
      --only normal_impact_grain_grain -o '${CMAKE_CURRENT_BINARY_DIR}/cli-junit/error' \
      --junit '${CMAKE_CURRENT_BINARY_DIR}/cli-junit/error.xml'; test $? -eq 1; } && \
    /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/cli/check_junit.py' '${CMAKE_CURRENT_BINARY_DIR}/cli-junit/error.xml' \
      '${CMAKE_CURRENT_BINARY_DIR}/cli-junit/error/validate.json' && \
    { $<TARGET_FILE:granref> validate --code liggghts --only packing_trajectory hertz_normal_impact \
      -o '${CMAKE_CURRENT_BINARY_DIR}/cli-junit/fail' --junit '${CMAKE_CURRENT_BINARY_DIR}/cli-junit/fail.xml'; test $? -eq 1; } && \
    /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/cli/check_junit.py' '${CMAKE_CURRENT_BINARY_DIR}/cli-junit/fail.xml' \
      '${CMAKE_CURRENT_BINARY_DIR}/cli-junit/fail/validate.json'")
# (the failing run: LIGGGHTS' documented packing differences, failures with
# their values; its hertz case NOT RUN, a skipped testcase; the fake lmp's
# garbage, a case that could not run, an error)
set_tests_properties(cli_validate_junit PROPERTIES LABELS "crosscode"
  PASS_REGULAR_EXPRESSION "fail.xml: [0-9]+ testcases \\([1-9][0-9]* failed, 1 skipped\\)")

# The DEM developer's path (docs/validation-of-other-codes.md "The DEM
# developer's path"): a pour-like LAMMPS deck's data file imported, and the
# LAMMPS replay the import prints agreeing force for force.
add_test(NAME cli_pour_recipe
  COMMAND ${CMAKE_COMMAND} -DGRANREF=$<TARGET_FILE:granref> -DDATA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/lammps
          -DCOMPARE=${PROJECT_SOURCE_DIR}/validation/lammps/compare_forces.py -DDIR=${CMAKE_CURRENT_BINARY_DIR}/cli-pour
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/pour_recipe.cmake)
set_tests_properties(cli_pour_recipe PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "agree on 3 frames of 972 atoms")
# The user's own deck replayed (granref replay-deck), the law read from it
# (import-lammps --deck): they agree; with a mistyped law from a case file
# instead, the replay of the user's deck must disagree.
foreach(mode deck wrong_law)
  set(extra "")
  if(mode STREQUAL "wrong_law")
    set(extra -DCASE=pour-poly-wrong.toml)
  endif()
  add_test(NAME crosscode_lammps_user_deck_${mode}
    COMMAND ${CMAKE_COMMAND} -DGRANREF=$<TARGET_FILE:granref> -DDATA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/lammps
            -DDECK=pour-poly.in -DDATA=pour-poly.data ${extra}
            -DCOMPARE=${PROJECT_SOURCE_DIR}/validation/lammps/compare_forces.py
            -DDIR=${CMAKE_CURRENT_BINARY_DIR}/crosscode-user-deck-${mode} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/pour_user_deck.cmake)
endforeach()
set_tests_properties(crosscode_lammps_user_deck_deck PROPERTIES LABELS "crosscode"
  PASS_REGULAR_EXPRESSION "agree on 3 frames of 441 atoms")
set_tests_properties(crosscode_lammps_user_deck_wrong_law PROPERTIES LABELS "crosscode"
  PASS_REGULAR_EXPRESSION "granref and the user's deck disagree")
# Grains of many sizes (0.8-1.2) poured on a floor under gravity, replayed in
# granref and LAMMPS with the state's law, floor and gravity: hooke
# (gran/hooke/history), Silbert's model H (gran/hertz/history, its
# coefficients given as LAMMPS takes them) and Hertz-Mindlin from material
# constants (pair granular hertz/material, tsuji, mindlin; two materials and
# a floor of the second, on the hooke pour's state).
foreach(spec "hooke;pour-poly.in;pour-poly.data;pour-poly.toml"
             "hertz;pour-poly-hertz.in;pour-poly-hertz.data;pour-poly-hertz.toml"
             "material;pour-poly.in;pour-poly.data;pour-poly-material.toml")
  list(GET spec 0 law)
  list(GET spec 1 deck)
  list(GET spec 2 data)
  list(GET spec 3 case)
  add_test(NAME crosscode_lammps_pour_${law}
    COMMAND ${CMAKE_COMMAND} -DGRANREF=$<TARGET_FILE:granref> -DDATA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/lammps
            -DDECK=${deck} -DDATA=${data} -DCASE=${case} -DATOMS=441
            -DCOMPARE=${PROJECT_SOURCE_DIR}/validation/lammps/compare_forces.py
            -DDIR=${CMAKE_CURRENT_BINARY_DIR}/crosscode-pour-${law} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/pour_replay.cmake)
  set_tests_properties(crosscode_lammps_pour_${law} PROPERTIES LABELS "crosscode"
    PASS_REGULAR_EXPRESSION "agree on 3 frames of 441 atoms")
endforeach()

# docs/protocol.md "Output files": every column and key the program writes is
# documented, and every documented one is written (a frictional campaign for
# the frictional bins' columns, the small one for the rest).
add_test(NAME docs_output_columns_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_CURRENT_BINARY_DIR}/docs-columns-friction)
set_tests_properties(docs_output_columns_clean PROPERTIES LABELS "docs" FIXTURES_SETUP docs_columns_clean)
add_test(NAME docs_output_columns_campaign
  COMMAND granref campaign ${CASES}/campaign_small_friction.toml -o ${CMAKE_CURRENT_BINARY_DIR}/docs-columns-friction -j 1)
set_tests_properties(docs_output_columns_campaign PROPERTIES LABELS "docs" FIXTURES_SETUP docs_columns
  FIXTURES_REQUIRED docs_columns_clean)
add_test(NAME docs_output_columns
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_output_columns.py ${PROJECT_SOURCE_DIR}/docs/protocol.md
          ${CMAKE_CURRENT_BINARY_DIR}/cli-campaign ${CMAKE_CURRENT_BINARY_DIR}/docs-columns-friction)
set_tests_properties(docs_output_columns PROPERTIES LABELS "docs" FIXTURES_REQUIRED "docs_columns;cli_campaign_done")

# Outputs that explain themselves: with stderr no terminal (as under ctest) the
# driven run prints whole progress lines (every 10% or 30 s), and its end says
# in one line why it stopped.
add_test(NAME cli_progress_and_stop_reason COMMAND granref run ${CASES}/tiny.toml -o ${CMAKE_CURRENT_BINARY_DIR}/cli-progress)
set_tests_properties(cli_progress_and_stop_reason PROPERTIES LABELS "cli"
  PASS_REGULAR_EXPRESSION "\\[drive\\] t = 5 / 5 \\(100%\\).*stopped at t = 5.00 \\(run.t_max = 5\\)|stopped at t = 5.00 \\(run.t_max = 5\\).*\\[drive\\] t = 5 / 5 \\(100%\\)")

# docs/design.md "Layers" against the build's layers, their dependencies and the headers on disk.
add_test(NAME docs_design_layers
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_design_layers.py ${PROJECT_SOURCE_DIR}/docs/design.md
          ${PROJECT_SOURCE_DIR}/reference)
set_tests_properties(docs_design_layers PROPERTIES LABELS "docs")

# Every fuzz target's committed corpus replayed through its parser (label fuzz).
add_subdirectory(fuzz)

# A campaign as a job array (docs/protocol.md "Campaigns on a cluster"): --plan,
# the tasks shuffled on 2 slots, the gather; the same bytes as one process; two
# processes on one task, a task killed by SIGKILL and resumed, a truncated output.
add_test(NAME cli_campaign_job_array
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/campaign_tasks.sh $<TARGET_FILE:granref>
          ${CMAKE_CURRENT_BINARY_DIR}/cli-campaign-tasks)
set_tests_properties(cli_campaign_job_array PROPERTIES LABELS "distributed;cli")

# A campaign over MPI ranks (docs/protocol.md "Campaigns on a cluster"):
# mpirun -np 3 against one process, and a rank killed by SIGKILL, resumed.
# Without MPI in the program (GRANREF_MPI=OFF, as the asan preset builds it:
# LeakSanitizer reports Open MPI's own allocations at MPI_Init as leaks),
# mpirun still starts it: it must refuse, naming what to do instead.
find_program(GRANREF_MPIRUN mpirun)
if(GRANREF_HAVE_MPI)
  add_test(NAME cli_campaign_mpi
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/campaign_mpi.sh $<TARGET_FILE:granref>
            ${CMAKE_CURRENT_BINARY_DIR}/cli-campaign-mpi)
  set_tests_properties(cli_campaign_mpi PROPERTIES LABELS "distributed;cli")
elseif(GRANREF_MPIRUN)
  add_test(NAME cli_campaign_mpi_absent
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/campaign_mpi_absent.sh ${GRANREF_MPIRUN} $<TARGET_FILE:granref>
            ${CMAKE_CURRENT_BINARY_DIR}/cli-campaign-mpi-absent)
  set_tests_properties(cli_campaign_mpi_absent PROPERTIES LABELS "distributed;cli")
endif()

# The cluster projection of docs/performance.md "Campaigns on nodes": its list
# schedule against one core and against a core per job, and the docs' row.
add_test(NAME docs_project_cluster
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench/check_project_cluster.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_project_cluster PROPERTIES LABELS "docs")

# Both cluster modes through a real one-node Slurm that the test starts and
# stops (needs root, slurm-wlm and munge: skipped without them).
add_test(NAME cli_campaign_slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/campaign_slurm.sh $<TARGET_FILE:granref> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/cli-campaign-slurm)
set_tests_properties(cli_campaign_slurm PROPERTIES LABELS "distributed;cli" SKIP_RETURN_CODE 77)

# A stop request (SIGINT) during a campaign's replica and during `granref
# replica`: exit 1, a rolling checkpoint, and the resume to the same bytes.
add_test(NAME cli_campaign_interrupt
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/campaign_interrupt.sh $<TARGET_FILE:granref>
          ${CMAKE_CURRENT_BINARY_DIR}/cli-campaign-interrupt)
set_tests_properties(cli_campaign_interrupt PROPERTIES LABELS "cli")
