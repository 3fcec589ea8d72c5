# The DEM developer's path of docs/validation-of-other-codes.md, as written
# there: a LAMMPS deck of the pour kind (tests/data/lammps/pour-like.in: two
# types, gravity, a floor wall) writes a data file; granref import-lammps reads
# it with the deck's law (pour-like.toml), says what it assumed, and the
# replay it prints is run: LAMMPS on the same data file without gravity or
# walls, granref forces, compare_forces.py (tolerance derived there).
# cmake -DGRANREF=... -DDATA_DIR=... -DCOMPARE=... -DDIR=... -P pour_recipe.cmake
include(${CMAKE_CURRENT_LIST_DIR}/pour_common.cmake)
run("the pour-like deck" ${LMP} -in ${DATA_DIR}/pour-like.in -log log.lammps -screen none)
run("import-lammps" ${GRANREF} import-lammps pour-like.data ${DATA_DIR}/pour-like.toml -o pour.ckpt)
foreach(said "972 atoms of 2 types \\(type 1: 722 grain, type 2: 250 grain\\)" "z open" "contact histories start at zero"
        "no gravity, walls or fixes" "granref export-lammps --from pour.ckpt")
  if(NOT last_out MATCHES "${said}")
    message(FATAL_ERROR "import-lammps did not say '${said}':\n${last_out}")
  endif()
endforeach()
run("export-lammps --from" ${GRANREF} export-lammps --from pour.ckpt -o replay --steps 40 --dump-every 20)
# the replay runs in its own folder
execute_process(COMMAND ${LMP} -in in.granref -log log.lammps -screen none WORKING_DIRECTORY ${DIR}/replay RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "lmp failed on the replay deck (${rc})")
endif()
run("granref forces" ${GRANREF} forces pour.ckpt -o replay/granref.forces --steps 40 --every 20)
run("the comparison" /usr/bin/python3 ${COMPARE} replay)
message(STATUS "${last_out}")
