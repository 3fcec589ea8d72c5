# granref import-lammps reads back what export-lammps wrote: the imported
# state's forces and 20-step trajectory are the exported state's, within the
# round-off bound of validation/lammps/compare_forces.py (the data file holds
# positions wrapped into the box with image flags; unwrapping them again can
# move a position by one ulp, so bytes need not be equal).
# cmake -DGRANREF=... -DCASE=... -DDIR=... -DCOMPARE=... -P import_roundtrip.cmake
file(REMOVE_RECURSE ${DIR})
execute_process(COMMAND ${GRANREF} export-lammps ${CASE} -o ${DIR} --steps 0 --agitate 0.3 RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "export-lammps failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${GRANREF} import-lammps ${DIR}/scene.data ${CASE} --fixed-types 2 --plate-types 3 -o ${DIR}/imported.ckpt
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "import-lammps failed (${rc}): ${err}")
endif()
# compare_forces.py compares DIR/dump.forces (here: the imported state's) with DIR/granref.forces.
foreach(pair "start:granref.forces" "imported:dump.forces")
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 state)
  list(GET pair 1 out)
  execute_process(COMMAND ${GRANREF} forces ${DIR}/${state}.ckpt -o ${DIR}/${out} --steps 20 --every 10 RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "granref forces ${state}.ckpt failed (${rc})")
  endif()
endforeach()
execute_process(COMMAND /usr/bin/python3 ${COMPARE} ${DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the imported state's forces differ from the exported state's:\n${out}")
endif()
