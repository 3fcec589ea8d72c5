# The exit-code policy (README "Exit codes"): every command's outcomes give
# 0 done, 1 a check failed, 2 bad input, 3 unstable, 4 an I/O error, 5
# interrupted (resumable), 6 nothing checked, never a parser's private code. Each row below runs one command and names the code
# it must exit with; the README's table must list each of those codes.
# cmake -DGRANREF=... -DCASES=... -DFAKE=... -DINTERRUPT=... -DREADME=... -DDIR=... -P exit_codes.cmake
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
set(G ${GRANREF})
file(WRITE ${DIR}/not-a-checkpoint.ckpt "hello\n")
file(WRITE ${DIR}/bad.toml "[contact]\ne = 2.0\n")
file(WRITE ${DIR}/run.toml "[contact]\nmu = 0.0\n[scene]\nN = 60\nLx = 8.0\nLy = 4.0\ntop_plate_mass = 32.0\n[run]\nt_max = 3.0\ncheckpoint_every = 1.0\n")
# SIGINT lands when the first checkpoint (t = 1) is on disk, 1/3000 of the way
# through the drive, whatever the machine's speed; the run stops resumable
file(WRITE ${DIR}/long.toml "[contact]\nmu = 0.0\n[scene]\nN = 60\nLx = 8.0\nLy = 4.0\ntop_plate_mass = 32.0\n[run]\nt_max = 3000.0\ncheckpoint_every = 1.0\nstop_after_slips = 0\n")
file(WRITE ${DIR}/tiny-campaign.toml "[contact]\nmu = 0.0\n[scene]\nN = 160\nLx = 8.0\nLy = 4.0\ntop_plate_mass = 32.0\n[run]\nt_max = 2000.0\n[campaign]\nn_slips = 1\n[[campaign.set]]\nslips = [0]\ndeltas = [1.0]\n[replica]\ntau_max = 12.0\n")

set(cases
  # code | command, its words separated by ^ (a CMake list cannot hold ;)
  "0|${G}^defaults"
  "2|${G}"
  "2|${G}^no-such-command"
  "2|${G}^run^${DIR}/missing.toml"
  "2|${G}^run^${DIR}/bad.toml"
  "3|${G}^run^${CASES}/unstable.toml^-o^${DIR}/unstable"
  "2|${G}^run^${CASES}/coarse_dt.toml^-o^${DIR}/coarse"
  "0|${G}^run^${DIR}/run.toml^-o^${DIR}/run"
  "5|sh^${INTERRUPT}^${DIR}/long/run.latest.ckpt^${G}^run^${DIR}/long.toml^-o^${DIR}/long"
  "0|${G}^resume^${DIR}/long/run.latest.ckpt^-o^${DIR}/long"
  "2|${G}^resume^${DIR}/not-a-checkpoint.ckpt"
  "2|${G}^replica^${DIR}/not-a-checkpoint.ckpt"
  "2|${G}^campaign^${DIR}/bad.toml^-o^${DIR}/bad-campaign"
  "0|${G}^campaign^${DIR}/tiny-campaign.toml^-o^${DIR}/campaign"
  "0|${G}^replica^${DIR}/campaign/replicas/s0000-d1-q1.start.ckpt^-o^${DIR}/replica^--tau-max^5"
  "2|${G}^replica^${DIR}/campaign/driven/run.slip-0000.ckpt^-o^${DIR}/replica^--delta^20^--tau-max^5"
  "0|${G}^analyze^${DIR}/campaign^--no-plots"
  "2|${G}^analyze^${DIR}"
  "0|${G}^toy^--t-max^20^--steps-per-contact^10^-o^${DIR}/toy"
  "2|${G}^toy^--dimension^2"
  "0|${G}^export-lammps^${CASES}/tiny.toml^-o^${DIR}/lammps^--steps^0"
  "2|${G}^export-lammps^${DIR}/bad.toml^-o^${DIR}/lammps-bad"
  "0|${G}^forces^${DIR}/lammps/start.ckpt^-o^${DIR}/f.forces"
  "2|${G}^forces^${DIR}/not-a-checkpoint.ckpt^-o^${DIR}/f.forces"
  "0|${G}^bench^${DIR}/lammps/start.ckpt^--steps^5"
  "2|${G}^bench^${DIR}/not-a-checkpoint.ckpt"
  "0|${G}^tile^${DIR}/lammps/start.ckpt^-o^${DIR}/tiled.ckpt^--nx^2"
  "2|${G}^tile^${DIR}/not-a-checkpoint.ckpt^-o^${DIR}/tiled.ckpt"
  "0|${G}^import-lammps^${DIR}/lammps/scene.data^${CASES}/tiny.toml^--fixed-types^2^--plate-types^3^-o^${DIR}/imported.ckpt"
  "2|${G}^import-lammps^${DIR}/lammps/scene.data^-o^${DIR}/imported.ckpt"
  "2|${G}^import-lammps^${DIR}/lammps/scene.data^${DIR}/bad.toml^-o^${DIR}/imported.ckpt"
  "2|${G}^import-lammps^${DIR}/missing.data^--defaults"
  "2|${G}^import-lammps^${DIR}/lammps/scene.data^--defaults^--fixed-types^9"
  "0|${G}^validate^--list"
  "0|${G}^validate^--code^granref^--only^normal_impact_grain_grain^-o^${DIR}/validate"
  "1|${G}^validate^--code^lammps^--bin^${FAKE}^--only^normal_impact_grain_grain^-o^${DIR}/validate-fake"
  "2|${G}^validate^--only^no_such_case"
  "2|${G}^validate^--code^lammps^--bin^${DIR}/no-such-program"
  "2|${G}^validate^--state^${DIR}/not-a-checkpoint.ckpt"
  # a folder that cannot be written (beneath a file): stopped before any case, exit 4
  "4|${G}^validate^--code^granref^--only^normal_impact_grain_grain^-o^${DIR}/not-a-checkpoint.ckpt/validate"
  "4|${G}^run^${DIR}/run.toml^-o^${DIR}/not-a-checkpoint.ckpt/run"
  # a case not exported to the code is not run: a run of such cases only checked nothing, exit 6
  "6|${G}^validate^--code^liggghts^--only^hertz_normal_impact^-o^${DIR}/validate-nothing"
)
set(bad 0)
set(seen "")
foreach(row IN LISTS cases)
  string(FIND "${row}" "|" bar)
  string(SUBSTRING "${row}" 0 ${bar} expect)
  math(EXPR from "${bar} + 1")
  string(SUBSTRING "${row}" ${from} -1 cmd)
  string(REPLACE "^" ";" cmd "${cmd}")
  execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err WORKING_DIRECTORY ${DIR})
  string(REPLACE ";" " " shown "${cmd}")
  if(NOT rc STREQUAL expect)
    message(SEND_ERROR "exit ${rc}, expected ${expect}: ${shown}\n${err}")
    math(EXPR bad "${bad} + 1")
  else()
    message(STATUS "exit ${rc}: ${shown}")
  endif()
  list(APPEND seen ${expect})
endforeach()
list(REMOVE_DUPLICATES seen)
file(READ ${README} readme)
foreach(code IN LISTS seen)
  if(NOT readme MATCHES "\n\\| ${code} \\|")
    message(SEND_ERROR "README's table of exit codes has no row for ${code}")
    math(EXPR bad "${bad} + 1")
  endif()
endforeach()
list(LENGTH cases n)
if(bad GREATER 0)
  message(FATAL_ERROR "${bad} of ${n} exit codes wrong")
endif()
message(STATUS "all ${n} exit codes as the policy says")
