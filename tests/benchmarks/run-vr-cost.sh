#!/usr/bin/env bash
# Cost of variable resolution against the uniform run (issue 5's goal: the refined run's time
# per particle-step within 1.25x of the uniform run's; docs/performance.md, "Variable
# resolution"). Runs, one thread, REPEATS times in turn (so a shared machine's load hits all
# alike), and prints the best CPU time per particle-step of each and the ratio to uniform:
#   stillWater2D dp 0.05 to 1 s: VR0 (uniform) and VR1 (./Allrun VR1's refinementDict), and
#     the uniform run at VR1's fine spacing (dp 0.025): VR1's speed-up against it over its
#     particle reduction (the issue's "speed-up at least 0.8x the particle reduction")
#   spheric2DamBreak3D dp 0.08 to 0.6 s: uniform and refined (./Allrun refined)
# CPU time is sphFoam's ExecutionTime; particles are the count at the end (fluid + wall).
# With a second BIN, each case also runs with it, alternated with the first (an A/B of two
# builds in one run). Speed is measured, never asserted.
#
#   tests/benchmarks/run-vr-cost.sh [BIN [BIN_B]] [REPEATS]     BIN defaults to build/bin
set -euo pipefail
here=$(cd "${0%/*}" && pwd)
root=$(cd "$here/../.." && pwd)
bins=()
reps=3
for a in "$@"; do
    if [[ "$a" =~ ^[0-9]+$ ]]; then reps=$a; else bins+=("$(cd "$a" && pwd)"); fi
done
[[ ${#bins[@]} -gt 0 ]] || bins=("$root/build/bin")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1

# one NAME BIN SCRIPT ARGS...: runs the case, prints "cpu steps particles"
one() {
    local name=$1 bin=$2; shift 2
    local w=$work/$name
    SPH_BIN=$bin "$@" "$w" > /dev/null 2>&1 || { echo "run-vr-cost: $name failed (see $w)" >&2; return 1; }
    local cpu line
    cpu=$(grep -h 'ExecutionTime' "$w/log.sphFoam" | tail -1 | awk '{print $3}')
    line=$(grep -h 'particle-steps/s' "$w/log.sphFoam" | tail -1)
    echo "$cpu $(echo "$line" | sed -E 's/.*\(([0-9]+) steps, ([0-9]+) particles\).*/\1 \2/')"
}
sw=$root/tutorials/stillWater/stillWater2D
sp=$root/tutorials/damBreak/spheric2DamBreak3D
swArgs=(system/preProcessDict:dp=0.05 system/controlDict:endTime=1 system/controlDict:writeInterval=1)
spArgs=(system/preProcessDict:dp=0.08 system/controlDict:endTime=0.6 system/controlDict:writeInterval=0.6)
# the case runners take WORK last here (one() appends it): wrap them
swUniform() { "$root/tests/cases/runCase.sh" "$1" "$sw" "${swArgs[@]}"; }
swFine() { "$root/tests/cases/runCase.sh" "$1" "$sw" system/preProcessDict:dp=0.025 system/controlDict:endTime=1 system/controlDict:writeInterval=1; }
swVR1() { "$root/tests/cases/runVariant.sh" "$1" "$sw" VR1 "${swArgs[@]}"; }
spUniform() { "$root/tests/cases/runCase.sh" "$1" "$sp" "${spArgs[@]}"; }
spRefined() { "$root/tests/cases/runVariant.sh" "$1" "$sp" refined "${spArgs[@]}"; }

declare -A best=() info=() cpuOf=() partOf=()
for ((r = 0; r < reps; ++r)); do
    for b in "${!bins[@]}"; do
        for c in swUniform swVR1 swFine spUniform spRefined; do
            read -r cpu steps particles < <(one "$c.$b" "${bins[$b]}" "$c")
            us=$(awk -v t="$cpu" -v s="$steps" -v p="$particles" 'BEGIN { printf "%.6f", 1e6 * t / (s * p) }')
            k="$c.$b"
            if [[ -z "${best[$k]:-}" ]] || awk -v a="$us" -v b="${best[$k]}" 'BEGIN { exit !(a < b) }'; then
                best[$k]=$us
                info[$k]="$cpu s, $steps steps, $particles particles"
                cpuOf[$k]=$cpu
                partOf[$k]=$particles
            fi
        done
    done
done
for b in "${!bins[@]}"; do
    echo "BIN ${bins[$b]}"
    for pair in "swUniform swVR1 stillWater2D_VR1" "spUniform spRefined spheric2_refined"; do
        read -r u v name <<< "$pair"
        awk -v n="$name" -v a="${best[$u.$b]}" -v c="${best[$v.$b]}" -v ia="${info[$u.$b]}" -v ic="${info[$v.$b]}" \
            'BEGIN { printf "  %-18s uniform %.3f us (%s)  refined %.3f us (%s)  ratio %.2fx\n", n, a, ia, c, ic, c / a }'
    done
    awk -v f="${cpuOf[swFine.$b]}" -v r="${cpuOf[swVR1.$b]}" -v nf="${partOf[swFine.$b]}" -v nr="${partOf[swVR1.$b]}" \
        'BEGIN { printf "  stillWater2D VR1 against uniform dp 0.025 (%d particles, %.3f s): speed-up %.2f for %.2fx fewer particles: %.2f of the reduction\n", nf, f, f / r, nf / nr, (f / r) / (nf / nr) }'
done
echo "best of $reps runs each, CPU time per particle-step (1 thread)"
