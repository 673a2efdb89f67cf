#!/usr/bin/env bash
# bodyForces.sh --buoyancy CASE TOL FROM
# A fixed body fully submerged in still water (tests/cases/data/bodyForces2D, DBC): the mean
# vertical force of the forces function `bodyForces` (pressure + viscous) over the rows with
# time >= FROM against Archimedes' rho0 g V, V = n dp^2 the volume of the body's n particles
# (log.sphPreProcess "bodies"; dp and rho0, g from the case). Passes when within TOL.
#
# bodyForces.sh --offlineMatch CASE
# sphPostProcess recomputes the case's two forces functions (the body alone; tank + body) under
# other names at every stored time folder from state.h5, and each offline row must equal the
# runtime row of the same time (the same code on the same state: tolerance 1e-9 of the row's
# largest value, the csv's 10 significant digits), as tankForces.sh --offlineMatch.
set -euo pipefail
if [ "$1" = --buoyancy ]; then
    c=$2; tol=$3; from=$4
    n=$(awk '$1 == "bodies" && $2 ~ /^[0-9]+$/ {print $2}' "$c/log.sphPreProcess" | tail -1)
    dp=$(awk '$1 == "dp:" {print $2}' "$c/system/preProcessDict")
    rho0=$(awk '$1 == "rho0:" {print $2}' "$c/constant/physicalProperties")
    g=$(sed -n 's/^gravity: *\[\(.*\)\]/\1/p' "$c/constant/physicalProperties" | awk -F, '{print -$NF}')
    [ -n "$n" ] && [ -n "$dp" ] && [ -n "$rho0" ] && [ -n "$g" ] || { echo "cannot read n, dp, rho0, g from $c"; exit 2; }
    awk -F, -v n="$n" -v dp="$dp" -v rho0="$rho0" -v g="$g" -v tol="$tol" -v from="$from" '
        NR > 1 && $1 + 0 >= from - 1e-9 { s += $3 + $6; sx += $2 + $5; k++; last = $3 + $6; t = $1 }
        END {
            if (k == 0) { print "bodyForces: no rows from t = " from; exit 1 }
            b = rho0 * g * n * dp * dp; m = s / k; e = (m - b) / b
            printf "bodyForces: %d rows, t = %g .. %s: mean vertical force %.6g N/m (last %.6g), mean horizontal %.3g N/m; rho0 g V = %.6g N/m (V = %d x %g^2 m^2): %+.3f %% (tolerance %.1f %%)\n", k, from, t, m, last, sx / k, b, n, dp, 100 * e, 100 * tol
            exit (e <= tol && e >= -tol) ? 0 : 1
        }' "$c/postProcessing/bodyForces/0/forces.csv"
    exit $?
fi
if [ "$1" = --offlineMatch ]; then
    c=$2
    cat > "$c/offlineForcesDict" <<DICT
offlineBody: {type: forces, patches: [obstacle], CofR: [1, 0.7]}
offlineAll:  {type: forces, patches: [tank, obstacle], CofR: [1, 0]}
DICT
    status=0
    for f in Body:bodyForces All:allForces; do
        o=offline${f%%:*}; r=${f#*:}
        rm -rf "$c/postProcessing/$o"
        "$SPH_BIN/sphPostProcess" -case "$c" -func $o -dict "$c/offlineForcesDict" > "$c/log.sphPostProcess.$o" 2>&1 \
            || { tail -5 "$c/log.sphPostProcess.$o"; exit 1; }
        echo "$o against $r:"
        "$SPH_CHECK" forcesMatch "$c/postProcessing/$r/0/forces.csv" "$c/postProcessing/$o/0/forces.csv" 1e-9 || status=1
    done
    exit $status
fi
if [ "$1" = --refused ]; then
    # bodyForces.sh --refused WORK SOURCE_CASE BOUNDARY: with boundary lust or integral the
    # fluid has no pair with body particles, so sphFoam must stop with the input error on
    # functions.bodyForces.patches, before its first step (no time folder but 0 written).
    work=$2; src=$3; b=$4
    if "$(dirname "$0")/runCase.sh" "$work" "$src" system/sphSchemes:boundary=$b system/controlDict:endTime=0.01 > /dev/null 2>&1; then
        echo "sphFoam ran a $b case with forces on a body"; exit 1
    fi
    grep -E "system/controlDict:[0-9]+: key 'functions.bodyForces.patches'" "$work/log.sphFoam" | grep -F "boundary dbc only" || { tail -3 "$work/log.sphFoam"; exit 1; }
    [ -z "$(find "$work" -mindepth 1 -maxdepth 1 -type d -name '[0-9]*' ! -name 0)" ] && [ ! -d "$work/postProcessing" ] \
        || { echo "sphFoam wrote output before refusing"; exit 1; }
    exit 0
fi
echo "usage: bodyForces.sh --buoyancy CASE TOL FROM | --offlineMatch CASE | --refused WORK SOURCE_CASE BOUNDARY"; exit 2
