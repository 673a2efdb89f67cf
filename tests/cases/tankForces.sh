#!/usr/bin/env bash
# tankForces.sh CASE TIME
# sphPostProcess runs forces functions (given with -dict) on a settled 2-D tank at TIME:
#  - the whole tank carries the fluid's weight within 2 % (issue #6);
#  - its floor (face tank.bottom) carries the weight within 2 %;
#  - its left wall (face tank.left) takes the hydrostatic thrust rho0 g d^2 / 2 within 3 %.
#
# tankForces.sh --run WORK SOURCE_CASE [FILE:KEY=VALUE ...]
# Runtime variant (for boundary lust, whose wall forces only sphFoam has): copies SOURCE_CASE,
# adds the same three forces functions to its controlDict `functions` (sampled every 0.01 s),
# and runs it with runCase.sh WORK (edits as there).
# tankForces.sh --runtime CASE TIME [tank] [floor] [left]
# Checks the last rows (at the run's end time TIME) of those runtime files with the same
# tolerances (the named checks; all three by default).
# tankForces.sh --offlineRefused CASE TIME
# sphPostProcess refuses forces offline for a LUST case (an input error with the reason,
# nothing written under postProcessing/).
set -euo pipefail
here=$(cd "${0%/*}" && pwd)
if [ "$1" = --run ]; then
    work=$2; src=$3; shift 3
    stage="$work.source"
    rm -rf "$stage"; mkdir -p "$(dirname "$stage")"; cp -r "$src" "$stage"
    sed -i '/^functions:/a\
  tankForces:  {type: forces, patches: [tank], CofR: [1, 0], sampleInterval: 0.01}\
  floorForces: {type: forces, patches: [tank.bottom], CofR: [1, 0], sampleInterval: 0.01}\
  leftForces:  {type: forces, patches: [tank.left], CofR: [0, 0], sampleInterval: 0.01}' "$stage/system/controlDict"
    grep -q '^  leftForces:' "$stage/system/controlDict" || { echo "no functions: block in $src/system/controlDict"; exit 1; }
    "$here/runCase.sh" "$work" "$stage" "$@"
    rm -rf "$stage"
    exit 0
fi
if [ "$1" = --runtime ]; then
    c=$2; t=$3; shift 3
    checks=${*:-tank floor left}
    status=0
    for f in tankForces floorForces leftForces; do
        csv="$c/postProcessing/$f/0/forces.csv"
        echo "$f: last row at t = $(tail -1 "$csv" | cut -d, -f1)"
    done
    for k in $checks; do
        case $k in
            tank)  "$SPH_CHECK" tankForce "$c" "$t" "$c/postProcessing/tankForces/0/forces.csv" 0.02 || status=1 ;;
            floor) "$SPH_CHECK" tankForce "$c" "$t" "$c/postProcessing/floorForces/0/forces.csv" 0.02 || status=1 ;;
            left)  "$SPH_CHECK" sideThrust "$c" "$t" "$c/postProcessing/leftForces/0/forces.csv" 0.03 || status=1 ;;
            *) echo "unknown check '$k' (tank, floor, left)"; exit 2 ;;
        esac
    done
    exit $status
fi
if [ "$1" = --offlineRefused ]; then
    c=$2; t=$3
    status=0
    # Offline, the LUST wall forces do not exist: the function must be refused, not computed
    # with DBC's formula from inert wall particles.
    rm -rf "$c/postProcessing/offlineForces"
    printf 'offlineForces: {type: forces, patches: [tank], CofR: [1, 0]}\n' > "$c/offlineForcesDict"
    if "$SPH_BIN/sphPostProcess" -case "$c" -func offlineForces -dict "$c/offlineForcesDict" -time "$t" \
        > "$c/log.sphPostProcess.offlineForces" 2>&1; then
        echo "sphPostProcess computed forces offline for a LUST case"; status=1
    elif ! grep -q "only at runtime" "$c/log.sphPostProcess.offlineForces" || [ -e "$c/postProcessing/offlineForces" ]; then
        echo "offline forces refused without the expected message, or wrote files:"; cat "$c/log.sphPostProcess.offlineForces"; status=1
    else
        echo "offline forces refused: $(grep -m1 'only at runtime' "$c/log.sphPostProcess.offlineForces")"
    fi
    exit $status
fi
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
