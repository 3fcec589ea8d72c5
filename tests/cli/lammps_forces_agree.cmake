# granref against Debian's lmp force by force (gran/hooke/history when the case
# has friction): export an agitated state, run both codes 40 steps, compare
# every grain's x, v, omega, force and torque at steps 0, 20 and 40
# (validation/lammps/compare_forces.py, tolerance derived there).
# cmake -DGRANREF=... -DCASE=... -DDIR=... -DCOMPARE=... -P lammps_forces_agree.cmake
file(REMOVE_RECURSE ${DIR})
execute_process(COMMAND ${GRANREF} export-lammps ${CASE} -o ${DIR} --steps 40 --dump-every 20 --agitate 0.3
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "export-lammps failed (${rc}): ${err}")
endif()
find_program(LMP lmp REQUIRED)
execute_process(COMMAND ${LMP} -in in.granref -log log.lammps -screen none WORKING_DIRECTORY ${DIR} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "lmp failed on the exported deck (${rc})")
endif()
execute_process(COMMAND ${GRANREF} forces ${DIR}/start.ckpt -o ${DIR}/granref.forces --steps 40 --every 20 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "granref forces failed (${rc})")
endif()
execute_process(COMMAND /usr/bin/python3 ${COMPARE} ${DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "granref and LAMMPS disagree:\n${out}")
endif()
