#!/usr/bin/env bash
# meanForces.sh CASE T0 TIME tank|left [RMSTOL]
# The time mean over [T0, TIME] of the runtime forces of tankForces.sh --run (tankForces or
# leftForces, sampled every 0.01 s), checked as tankForces.sh --runtime checks the row at TIME:
# the whole tank against the fluid's weight within 2 %, the left wall against rho0 g d^2/2 within
# 3 % (sphCheck tankForce / sideThrust on a one-row csv holding the mean, at TIME's state).
# Why a mean: a column that rings (INTEGRAL at h/dp 1.3, period 4H/c0 = 0.16 s in stillWater2D)
# carries its weight only on average (the fluid's momentum is bounded, so the time mean of
# d(momentum)/dt tends to 0 as the window grows; over 1 s, six periods, the part of a period left
# over moves the mean by at most amplitude/(6 pi), 0.4 % for an 8 % ringing), while the row at
# one time is off by the ringing's phase.
# RMSTOL (tank only, 2-D): also the ringing itself, the root mean square of the vertical force's
# deviation from its mean over [T0, TIME], at most RMSTOL times the weight.
set -euo pipefail
c=$1; t0=$2; t=$3; kind=$4
case $kind in
    tank) csv="$c/postProcessing/tankForces/0/forces.csv" ;;
    left) csv="$c/postProcessing/leftForces/0/forces.csv" ;;
    *) echo "meanForces: unknown check '$kind' (tank, left)"; exit 2 ;;
esac
out="$c/postProcessing/${kind}ForcesMean.csv"
awk -F, -v t0="$t0" -v t="$t" '
    NR == 1 { print; next }
    $1 + 0 >= t0 - 1e-9 && $1 + 0 <= t + 1e-9 { n++; for (k = 2; k <= NF; k++) s[k] += $k }
    END {
        if (n == 0) { print "meanForces: no row in [" t0 ", " t "]" > "/dev/stderr"; exit 1 }
        printf "%s", t; for (k = 2; k <= NF; k++) printf ",%.10g", s[k] / n; printf "\n"
        printf "meanForces: %d rows in [%s, %s]\n", n, t0, t > "/dev/stderr"
    }' "$csv" > "$out"
if [ "$kind" = tank ]; then
    status=0
    res=$("$SPH_CHECK" tankForce "$c" "$t" "$out" 0.02) || status=1
    echo "$res"
    if [ -n "${5:-}" ]; then
        weight=$(echo "$res" | sed -n 's/.*fluid weight \([-+0-9.eE]*\) N.*/\1/p')
        awk -F, -v t0="$t0" -v t="$t" -v w="$weight" -v tol="$5" '
            NR > 1 && $1 + 0 >= t0 - 1e-9 && $1 + 0 <= t + 1e-9 { f = $3 + $6; n++; s += f; s2 += f * f }
            END {
                m = s / n; r = s2 / n - m * m; r = r > 0 ? sqrt(r) : 0
                printf "meanForces: vertical force rms deviation %.6g N = %.3f %% of the weight (tolerance %.1f %%)\n", r, 100 * r / w, 100 * tol
                exit (r <= tol * w ? 0 : 1)
            }' "$csv" || status=1
    fi
    exit $status
else
    "$SPH_CHECK" sideThrust "$c" "$t" "$out" 0.03
fi
