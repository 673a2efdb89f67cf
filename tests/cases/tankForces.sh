#!/usr/bin/env bash
# tankForces.sh CASE TIME
# sphPostProcess runs forces functions (given with -dict) on a settled 2-D tank at TIME:
#  - the whole tank carries the fluid's weight within 2 % (issue #6);
#  - its floor (face tank.bottom) carries the weight within 2 %;
#  - its left wall (face tank.left) takes the hydrostatic thrust rho0 g d^2 / 2 within 3 %.
#
# tankForces.sh --run WORK SOURCE_CASE [FILE:KEY=VALUE ...]
# Runtime variant: copies SOURCE_CASE, adds the same three forces functions to its controlDict
# `functions` (sampled every 0.01 s; a `functions:` block is added if there is none),
# and runs it with runCase.sh WORK (edits as there).
# tankForces.sh --runtime CASE TIME [tank] [floor] [left | left@XMIN:XMAX]
# Checks the last rows (at the run's end time TIME) of those runtime files with the same
# tolerances (the named checks; all three by default). left@XMIN:XMAX takes the water depth
# from the fluid volume over the tank width XMAX - XMIN instead of the fluid's extent.
# tankForces.sh --offlineMatch CASE
# sphPostProcess recomputes the three functions (under other names) at every stored time
# folder from state.h5 and constant/, and each offline row must equal the runtime row of the
# same time: the same code on the same (double-precision) state, so they differ only by the
# csv's 10 significant digits (a relative 5e-10); tolerance 1e-9 of the row's largest value.
# tankForces.sh --offlineMatch CASE -noZero: the same from the first time after 0 (a run with
# variable resolution: its 0 folder holds the state before the initial refinement, its runtime
# row at t = 0 the state after it).
set -euo pipefail
here=$(cd "${0%/*}" && pwd)
if [ "$1" = --run ]; then
    work=$2; src=$3; shift 3
    stage="$work.source"
    rm -rf "$stage"; mkdir -p "$(dirname "$stage")"; cp -r "$src" "$stage"
    grep -q '^functions:' "$stage/system/controlDict" || printf 'functions:\n' >> "$stage/system/controlDict"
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
            left@*:*) w=${k#left@}
                   "$SPH_CHECK" sideThrust "$c" "$t" "$c/postProcessing/leftForces/0/forces.csv" 0.03 "${w%%:*}" "${w#*:}" || status=1 ;;
            *) echo "unknown check '$k' (tank, floor, left)"; exit 2 ;;
        esac
    done
    exit $status
fi
if [ "$1" = --offlineMatch ]; then
    c=$2; shift 2   # the rest goes to sphPostProcess (-noZero)
    cat > "$c/offlineForcesDict" <<DICT
offlineTank:  {type: forces, patches: [tank], CofR: [1, 0]}
offlineFloor: {type: forces, patches: [tank.bottom], CofR: [1, 0]}
offlineLeft:  {type: forces, patches: [tank.left], CofR: [0, 0]}
DICT
    status=0
    for f in Tank Floor Left; do
        rm -rf "$c/postProcessing/offline$f"
        "$SPH_BIN/sphPostProcess" -case "$c" -func offline$f -dict "$c/offlineForcesDict" "$@" > "$c/log.sphPostProcess.offline$f" 2>&1 \
            || { tail -5 "$c/log.sphPostProcess.offline$f"; exit 1; }
        lc=$(echo $f | tr A-Z a-z)
        echo "offline$f against ${lc}Forces:"
        out=$(ls -d "$c/postProcessing/offline$f"/*/ | head -1)   # 0/, or the first time with -noZero
        "$SPH_CHECK" forcesMatch "$c/postProcessing/${lc}Forces/0/forces.csv" "${out}forces.csv" 1e-9 || status=1
    done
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
