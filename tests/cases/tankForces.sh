#!/usr/bin/env bash
# tankForces.sh CASE TIME
# sphPostProcess runs forces functions (given with -dict) on a settled 2-D tank at TIME:
#  - the whole tank carries the fluid's weight within 2 % (issue #6);
#  - its floor (face tank.bottom) carries the weight within 2 %;
#  - its left wall (face tank.left) takes the hydrostatic thrust rho0 g d^2 / 2 within 3 %.
set -euo pipefail
c=$1; t=$2
cat > "$c/tankForcesDict" <<DICT
tankForces:  {type: forces, patches: [tank], CofR: [1, 0]}
floorForces: {type: forces, patches: [tank.bottom], CofR: [1, 0]}
leftForces:  {type: forces, patches: [tank.left], CofR: [0, 0]}
DICT
for f in tankForces floorForces leftForces; do
    "$SPH_BIN/sphPostProcess" -case "$c" -func $f -dict "$c/tankForcesDict" -time "$t" > "$c/log.sphPostProcess.$f" 2>&1 \
        || { tail -5 "$c/log.sphPostProcess.$f"; exit 1; }
done
head -3 "$c/postProcessing/tankForces/$t/forces.dat"
status=0
"$SPH_CHECK" tankForce "$c" "$t" "$c/postProcessing/tankForces/$t/forces.csv" 0.02 || status=1
"$SPH_CHECK" tankForce "$c" "$t" "$c/postProcessing/floorForces/$t/forces.csv" 0.02 || status=1
"$SPH_CHECK" sideThrust "$c" "$t" "$c/postProcessing/leftForces/$t/forces.csv" 0.03 || status=1
exit $status
