# The DEM developer's path with the user's own deck (docs/validation-of-other-codes.md
# "The DEM developer's path"): the pour deck (DECK) writes DATA; granref
# import-lammps reads it with the law read from the deck itself (--deck), or,
# with -DCASE=..., from a case file; granref replay-deck makes the user's deck a
# replay of DATA (its own pair style, wall and gravity, read_data, a dump); LAMMPS
# runs it, granref forces runs the state, compare_forces.py compares. A case
# file whose law is not the deck's (WRONG: its k_n and gamma_n mistyped) must
# make the comparison fail: the replay is the user's law, not granref's.
# cmake -DGRANREF=... -DDATA_DIR=... -DDECK=... -DDATA=... [-DCASE=...] -DCOMPARE=... -DDIR=... -P pour_user_deck.cmake
include(${CMAKE_CURRENT_LIST_DIR}/pour_common.cmake)
run("the pour deck" ${LMP} -in ${DATA_DIR}/${DECK} -log log.lammps -screen none)
if(DEFINED CASE)
  run("import-lammps with a case file" ${GRANREF} import-lammps ${DATA} ${DATA_DIR}/${CASE} -o pour.ckpt)
else()
  run("import-lammps --deck" ${GRANREF} import-lammps ${DATA} --deck ${DATA_DIR}/${DECK} -o pour.ckpt)
  foreach(said "pair_style gran/hooke/history" "fix wall/gran" "gravity \\(0, 0, -1\\)" "contact law from the deck"
          "granref replay-deck")
    if(NOT last_out MATCHES "${said}")
      message(FATAL_ERROR "import-lammps --deck did not say '${said}':\n${last_out}")
    endif()
  endforeach()
endif()
run("replay-deck" ${GRANREF} replay-deck ${DATA_DIR}/${DECK} ${DATA} -o replay --steps 40 --dump-every 20)
execute_process(COMMAND ${LMP} -in in.replay -log log.lammps -screen none WORKING_DIRECTORY ${DIR}/replay RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "lmp failed on the replay of the user's deck (${rc})")
endif()
run("granref forces" ${GRANREF} forces pour.ckpt -o replay/granref.forces --steps 40 --every 20)
execute_process(COMMAND /usr/bin/python3 ${COMPARE} replay WORKING_DIRECTORY ${DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "granref and the user's deck disagree (compare_forces.py exit ${rc})")
endif()
