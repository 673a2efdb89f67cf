#!/usr/bin/env bash
# tankForces.sh CASE TIME TOL
# sphPostProcess runs a forces function (given with -dict) on a settled tank at TIME; the walls
# must carry the fluid's weight within TOL.
set -euo pipefail
c=$1; t=$2; tol=$3
printf 'tankForces:\n  type: forces\n  patches: [tank]\n  CofR: [1, 0]\n' > "$c/tankForcesDict"
"$SPH_BIN/sphPostProcess" -case "$c" -func tankForces -dict "$c/tankForcesDict" -time "$t" > "$c/log.sphPostProcess.tankForces" 2>&1 \
    || { tail -5 "$c/log.sphPostProcess.tankForces"; exit 1; }
head -4 "$c/postProcessing/tankForces/$t/forces.dat"
"$SPH_CHECK" tankForce "$c" "$t" "$c/postProcessing/tankForces/$t/forces.csv" "$tol"
