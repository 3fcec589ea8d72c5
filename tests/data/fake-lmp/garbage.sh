#!/bin/sh
# A stand-in for lmp that exits 0 but writes a dump with a non-number in it:
# granref validate must report the case as failed, naming the file and value.
printf 'ITEM: TIMESTEP\n16\nITEM: NUMBER OF ATOMS\n2\nITEM: ATOMS id type x\n1 1 nan\n2 1 3\n' > dump.forces
