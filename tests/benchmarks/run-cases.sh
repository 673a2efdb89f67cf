#!/usr/bin/env bash
# Whole-case benchmarks (docs/performance.md): runs each case for a short simulated time and
# prints particle-steps per second, seconds of wall time per simulated second, and peak
# resident memory per particle. Speed is measured, never asserted.
#
#   tests/benchmarks/run-cases.sh [--quick] [--dsph] [BIN]    BIN defaults to build/bin
#     --quick  only the ~20k-particle cases (a minute)
#     --dsph   the DualSPHysics comparison case (tests/benchmarks/cases/damBreak2D_dsph,
#              0.4 s simulated at dp 0.02 and 0.01) instead of the size sweep
set -euo pipefail
here=$(cd "${0%/*}" && pwd)
root=$(cd "$here/../.." && pwd)
quick=0; dsph=0; bin=$root/build/bin
for a in "$@"; do
    case $a in
        --quick) quick=1 ;;
        --dsph) dsph=1 ;;
        *) bin=$(cd "$a" && pwd) ;;
    esac
done
threads=${OMP_NUM_THREADS:-2}
export OMP_NUM_THREADS=$threads
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# run NAME SOURCE ENDTIME EDITS...: prints one table row
run() {
    local name=$1 src=$2 end=$3; shift 3
    local c=$work/$name
    cp -r "$src" "$c"
    find "$c" -mindepth 1 -maxdepth 1 -type d -regex '.*/[-+0-9.eE]+' -exec rm -rf {} +
    sed -i "s|^endTime:.*|endTime: $end|; s|^writeInterval:.*|writeInterval: $end|; s|^startFrom:.*|startFrom: latestTime|" "$c/system/controlDict"
    sed -i '/^functions:/,$d' "$c/system/controlDict"   # sampling is not what is measured here
    for e in "$@"; do
        local f=${e%%:*} kv=${e#*:}
        sed -i "s|^${kv%%=*}:.*|${kv%%=*}: ${kv#*=}|" "$c/$f"
    done
    "$bin/sphPreProcess" -case "$c" > "$c/log.sphPreProcess"
    /usr/bin/time -f "%M" -o "$c/rss" "$bin/sphFoam" -case "$c" > "$c/log.sphFoam"
    local n steps total rss
    n=$(grep -m1 '^Particles:' "$c/log.sphFoam" | awk '{print $2}')
    steps=$(grep 'M particle-steps/s' "$c/log.sphFoam" | sed 's/.*(\([0-9]*\) steps.*/\1/')
    total=$(grep '^    total' "$c/log.sphFoam" | awk '{print $2}')
    rss=$(cat "$c/rss")
    local simulated   # the time actually simulated: the last time the log wrote
    simulated=$(grep '^Time = ' "$c/log.sphFoam" | tail -1 | awk '{print $3}')
    awk -v name="$name" -v n="$n" -v steps="$steps" -v total="$total" -v rss="$rss" -v sim="$simulated" -v th="$threads" 'BEGIN {
        printf "| %-26s | %9d | %7d | %7.4f | %8.3f | %8.2f | %9.0f | %9.0f | %3d |\n",
            name, n, steps, sim, total, n * steps / total / 1e6, total / sim, rss * 1024 / n, th }'
}

echo "sphSuite whole-case benchmark: $(date -u +%F), commit $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo ?), $(nproc) cores, $threads threads"
echo "| case                       | particles |   steps | sim [s] | wall [s] | M p-steps/s | wall s / sim s | RSS B/particle | thr |"
echo "|---|---|---|---|---|---|---|---|---|"
T=$root/tutorials
if [ $dsph = 1 ]; then
    D=$here/cases/damBreak2D_dsph
    run "dsph2D dp0.02 (0.4 s)" "$D" 0.4
    run "dsph2D dp0.01 (0.4 s)" "$D" 0.4 system/preProcessDict:dp=0.01
    exit 0
fi
run "damBreak2D ~20k" "$T/damBreak/damBreak2D" 0.05 system/preProcessDict:dp=0.01
[ $quick = 1 ] && exit 0
run "damBreak2D ~200k" "$T/damBreak/damBreak2D" 0.005 system/preProcessDict:dp=0.003125
run "damBreak3D ~200k" "$T/damBreak/damBreak3D" 0.01 system/preProcessDict:dp=0.01
