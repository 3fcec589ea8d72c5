# Exports a case as a LAMMPS deck and runs it with Debian's lmp (docs/performance.md: the
# deck must run). cmake -DGRANREF=... -DCASE=... -DDIR=... -P lammps_deck_runs.cmake
file(REMOVE_RECURSE ${DIR})
execute_process(COMMAND ${GRANREF} export-lammps ${CASE} -o ${DIR} --steps 200 RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "export-lammps failed (${rc}): ${err}")
endif()
find_program(LMP lmp REQUIRED)
execute_process(COMMAND ${LMP} -in in.granref -log log.lammps -screen none WORKING_DIRECTORY ${DIR}
                RESULT_VARIABLE rc)
file(READ ${DIR}/log.lammps log)
if(NOT rc EQUAL 0 OR NOT log MATCHES "Loop time of [0-9.e+-]+ on 1 procs for 200 steps with 1[0-9][0-9] atoms")
  message(FATAL_ERROR "lmp did not run the exported deck (${rc}):\n${log}")
endif()
message(STATUS "lmp ran the exported deck")
