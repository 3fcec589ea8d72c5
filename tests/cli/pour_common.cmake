# What the pour scripts (pour_recipe, pour_replay, pour_user_deck) share: a
# fresh DIR, LAMMPS' lmp found, and run(WHAT COMMAND...), which runs a step in
# DIR, stops naming WHAT with its output if it fails, and leaves its stdout in
# last_out for the caller's checks.
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
find_program(LMP lmp REQUIRED)
function(run what)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_out "${out}" PARENT_SCOPE)
endfunction()
