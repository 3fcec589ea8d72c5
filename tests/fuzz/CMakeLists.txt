# Fuzzing granref's parsers of outside input (docs/design.md "Inputs and
# their guarantees"). One target per parser; each holds the contract of
# contract.hpp. Two builds of each:
#  - GRANREF_FUZZ=ON (the fuzz preset, clang with -fsanitize=fuzzer,address,
#    undefined): fuzz_<target>, a libFuzzer program (ci/fuzz runs each for a
#    fixed budget over its corpus);
#  - otherwise: replay_<target>, the same target with a main that replays its
#    committed corpus (corpus/<target>/), ctest fuzz_<target> (label fuzz).
set(granref_fuzz_targets case_file checkpoint lammps_data lammps_dump plate_series tsv summaries lammps_deck)
foreach(t IN LISTS granref_fuzz_targets)
  if(GRANREF_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${t} PRIVATE granref_lib)
  else()
    add_executable(replay_${t} fuzz_${t}.cpp replay.cpp)
    target_link_libraries(replay_${t} PRIVATE granref_lib)
    add_test(NAME fuzz_${t} COMMAND replay_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
    set_tests_properties(fuzz_${t} PROPERTIES LABELS "fuzz" PASS_REGULAR_EXPRESSION "replayed [0-9]+ inputs")
  endif()
endforeach()
