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
file(STRINGS ${DIR}/scene.data header REGEX "^[0-9]+ atoms$" LIMIT_COUNT 1)
string(REGEX MATCH "^[0-9]+" n_atoms "${header}")
if(NOT rc EQUAL 0 OR NOT log MATCHES "Loop time of [0-9.e+-]+ on 1 procs for 200 steps with ${n_atoms} atoms")
  message(FATAL_ERROR "lmp did not run the exported deck's ${n_atoms} atoms for 200 steps (${rc}):\n${log}")
endif()
# The thermo row of the last step (Step Time KinEng PotEng): t = 200 dt, and a
# kinetic energy that is a positive finite number (a deck that loses its grains
# or blows up prints 0, nan or inf here).
if(NOT log MATCHES "\n +200 +([0-9.e+-]+) +([0-9.e+-]+) +[0-9.e+-]+ *\n")
  message(FATAL_ERROR "no finite thermo row at step 200 in the log:\n${log}")
endif()
set(time ${CMAKE_MATCH_1})
set(ke ${CMAKE_MATCH_2})
file(STRINGS ${DIR}/in.granref timestep REGEX "^timestep ")
if(NOT timestep STREQUAL "timestep 0.005" OR NOT time EQUAL 1 OR NOT ke GREATER 0)  # the case's dt: 200 dt = 1
  message(FATAL_ERROR "step 200: ${timestep}, time ${time} (expected 1), KinEng ${ke} (expected > 0)")
endif()
message(STATUS "lmp ran the exported deck: ${n_atoms} atoms, 200 steps, KinEng ${ke} at t = ${time}")
