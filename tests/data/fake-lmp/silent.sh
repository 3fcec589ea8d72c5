#!/bin/sh
# A stand-in for lmp that exits 0 and writes nothing: a missing output is a failure.
exit 0
