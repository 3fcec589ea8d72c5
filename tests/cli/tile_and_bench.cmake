# granref tile doubles a prepared state, and granref bench times the original
# and the tile interleaved, one JSON line each (the scaling harness of docs/performance.md);
# a tiling with no copies, or beyond scene.N's range, is refused.
# cmake -DGRANREF=... -DCASE=... -DDIR=... -P tile_and_bench.cmake
file(REMOVE_RECURSE ${DIR})
execute_process(COMMAND ${GRANREF} export-lammps ${CASE} -o ${DIR} --steps 0 RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "export-lammps failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${GRANREF} tile ${DIR}/start.ckpt --nx 2 --ny 1 -o ${DIR}/tiled.ckpt
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "wrote .*tiled.ckpt: 120 grains, 248 particles")
  message(FATAL_ERROR "granref tile failed (${rc}): ${out} ${err}")
endif()
execute_process(COMMAND ${GRANREF} bench ${DIR}/start.ckpt ${DIR}/tiled.ckpt --steps 20 --rounds 2 --skin 0.1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "\"particles\":124.*\"steps\":20.*\n.*\"particles\":248.*\"steps\":10")
  message(FATAL_ERROR "granref bench of two checkpoints failed (${rc}): ${out} ${err}")
endif()
execute_process(COMMAND ${GRANREF} tile ${DIR}/start.ckpt --nx 0 -o ${DIR}/none.ckpt RESULT_VARIABLE rc
                OUTPUT_QUIET ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "nx")
  message(FATAL_ERROR "granref tile --nx 0 was not refused (${rc}): ${err}")
endif()
# A tile beyond a key's range (scene.N <= 1e7: 60 x 1e6 grains) is refused before any allocation.
execute_process(COMMAND ${GRANREF} tile ${DIR}/start.ckpt --nx 1000 --ny 1000 -o ${DIR}/huge.ckpt RESULT_VARIABLE rc
                OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "scene.N. = 60000000 is out of range")
  message(FATAL_ERROR "granref tile to 6e7 grains was not refused with exit 2 (${rc}): ${err}")
endif()
message(STATUS "tile and bench ran")
