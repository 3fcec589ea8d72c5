# A pour's state replayed force by force in granref and LAMMPS, with the
# state's law, walls and gravity (docs/validation-of-other-codes.md "Grains
# of many sizes, walls and gravity"): a LAMMPS deck (DECK) pours and writes
# DATA; granref import-lammps reads it with CASE (the law, [[wall]],
# [gravity]); export-lammps writes the replay (pair style, fix wall/gran, fix
# gravity); both codes run 40 steps; compare_forces.py (tolerance derived
# there) must find them agreeing on 3 frames of ATOMS atoms.
# cmake -DGRANREF=... -DDATA_DIR=... -DDECK=... -DDATA=... -DCASE=... -DATOMS=... -DCOMPARE=... -DDIR=... -P pour_replay.cmake
include(${CMAKE_CURRENT_LIST_DIR}/pour_common.cmake)
run("the pour deck" ${LMP} -in ${DATA_DIR}/${DECK} -log log.lammps -screen none)
run("import-lammps" ${GRANREF} import-lammps ${DATA} ${DATA_DIR}/${CASE} -o pour.ckpt)
foreach(said "${ATOMS} atoms of 2 types" "grains of their own sizes" "walls: floor at z = 0, gravity \\(0, 0, -1\\)")
  if(NOT last_out MATCHES "${said}")
    message(FATAL_ERROR "import-lammps did not say '${said}':\n${last_out}")
  endif()
endforeach()
run("export-lammps --from" ${GRANREF} export-lammps --from pour.ckpt -o replay --steps 40 --dump-every 20)
file(READ ${DIR}/replay/in.granref deck)
foreach(fix "wall/gran" "gravity 1 vector 0 0 -1")
  if(NOT deck MATCHES "${fix}")
    message(FATAL_ERROR "the replay deck has no '${fix}':\n${deck}")
  endif()
endforeach()
execute_process(COMMAND ${LMP} -in in.granref -log log.lammps -screen none WORKING_DIRECTORY ${DIR}/replay RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "lmp failed on the replay deck (${rc})")
endif()
run("granref forces" ${GRANREF} forces pour.ckpt -o replay/granref.forces --steps 40 --every 20)
run("the comparison" /usr/bin/python3 ${COMPARE} replay)
message(STATUS "${last_out}")
