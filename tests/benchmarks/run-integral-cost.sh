#!/usr/bin/env bash
# Cost of the INTEGRAL (and LUST) wall modes against DBC on the same case and particle count
# (issue 4's speed goal: LUST at most 1.25x, INTEGRAL at most 1.4x the DBC time per step;
# docs/performance.md, "INTEGRAL against DBC"). Runs the damBreak2D tutorial and the damBreak3D
# one (coarse dp) for a short simulated time with boundary dbc, lust and integral, REPEATS
# times in turn (dbc, lust, integral, dbc, ...: a shared machine's load then hits all three
# alike), and prints the best CPU time per step of each and the ratios to DBC. The time is the
# process's CPU time (user + system, /usr/bin/time) divided by the steps, one thread; it
# includes start-up (reading, element grid), small against the steps at these end times.
# Speed is measured, never asserted.
#
#   tests/benchmarks/run-integral-cost.sh [BIN] [REPEATS]      BIN defaults to build/bin
#   (DP2, END2, DP3, END3 in the environment change the cases: defaults 0.05 0.3 0.05 0.05;
#   MODES="dbc lust" or "dbc integral" leaves one out, its column then reads 0; CASES="2d" or
#   "3d" runs one of the two cases only)
set -euo pipefail
here=$(cd "${0%/*}" && pwd)
root=$(cd "$here/../.." && pwd)
bin=$(cd "${1:-$root/build/bin}" && pwd)
reps=${2:-3}
dp2=${DP2:-0.05}
end2=${END2:-0.3}
dp3=${DP3:-0.05}
end3=${END3:-0.05}
modes=${MODES:-dbc lust integral}
cases=${CASES:-2d 3d}
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/benchCase.sh"

# prepare NAME SOURCE BOUNDARY DP END: a pre-processed copy of the tutorial
prepare() { bench_case "$work/$1" "$2" "$3" "$4" "$5"; }

# run NAME: prints "steps particles cpu_s" of one sphFoam run from time 0
run() {
    local c=$work/$1
    find "$c" -mindepth 1 -maxdepth 1 -type d -regex '.*/[-+0-9.eE]+' ! -name 0 -exec rm -rf {} +
    rm -f "$c"/*.pvd
    /usr/bin/time -f "%U %S" -o "$c/cpu" "$bin/sphFoam" -case "$c" > "$c/log.sphFoam"
    echo "$(bench_steps_particles "$c/log.sphFoam") $(awk '{print $1 + $2}' "$c/cpu")"
}

printf "%-12s %5s %9s %22s %22s %22s %8s %8s\n" case dp particles "DBC ms/step (steps)" "LUST ms/step (steps)" \
    "INTEGRAL ms/step (st.)" LUST/DBC INT/DBC
for spec in "damBreak2D damBreak/damBreak2D $dp2 $end2" "damBreak3D damBreak/damBreak3D $dp3 $end3"; do
    read -r name tut dp end <<< "$spec"
    tag=${name: -2}
    [[ " $cases " == *" ${tag,,} "* ]] || continue   # damBreak2D -> 2d
    declare -A best=() steps=()
    for b in $modes; do prepare "${name}_$b" "$root/tutorials/$tut" $b "$dp" "$end"; done
    particles=0
    for ((r = 0; r < reps; ++r)); do
        for b in $modes; do
            read -r s p t < <(run "${name}_$b")
            particles=$p
            ms=$(awk -v t="$t" -v s="$s" 'BEGIN { printf "%.6f", 1000 * t / s }')
            if [[ -z "${best[$b]:-}" ]] || awk -v a="$ms" -v b="${best[$b]}" 'BEGIN { exit !(a < b) }'; then
                best[$b]=$ms
            fi
            steps[$b]=$s
        done
    done
    awk -v n="$name" -v dp="$dp" -v p="$particles" -v d="${best[dbc]}" -v l="${best[lust]:-0}" -v i="${best[integral]:-0}" \
        -v sd="${steps[dbc]}" -v sl="${steps[lust]:-0}" -v si="${steps[integral]:-0}" \
        'BEGIN { printf "%-12s %5s %9d %14.3f (%5d) %14.3f (%5d) %14.3f (%5d) %7.2fx %7.2fx\n", n, dp, p, d, sd, l, sl, i, si, l / d, i / d }'
    unset best steps
done
echo "best of $reps runs each, CPU time per step (1 thread); particles = fluid + wall"
