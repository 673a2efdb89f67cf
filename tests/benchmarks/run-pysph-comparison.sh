#!/usr/bin/env bash
# Wall-time comparison of sphFoam with PySPH on PySPH's own 2-D dam break.
#
#   tests/benchmarks/run-pysph-comparison.sh
#
# (a) runs PySPH 1.0b2's example dam_break_2d (scheme wcsph, --openmp, --dx 0.03, output
#     disabled) from a virtualenv and takes PySPH's own "Run took" (solver loop only, without
#     the code generation and compilation that PySPH reports as "Setup took");
# (b) copies tests/benchmarks/cases/damBreak2D_pysph (the same tank, column, dp, h/dp, c0,
#     alpha, kernel and tf; see its README.md) to a temporary directory and runs
#     sphPreProcess and sphFoam there, taking the `total` of sphFoam's "Timing breakdown"
#     (the solver's own wall time, without start-up), with the command's wall time as a check;
# (c) prints both wall times and the ratio PySPH / sphFoam (target: >= 5).
#
# Both codes run on the same number of OpenMP threads, alternating, REPEAT times, in the same
# session: the ratio is the number to quote, not either time alone (the machine is shared).
# See tests/benchmarks/PYSPH.md for the setup of the PySPH example and the results.
#
# Environment:
#   PYSPH_VENV  virtualenv with pysph installed      (default /opt/pysph-venv)
#               made with: python3 -m venv /opt/pysph-venv
#                          /opt/pysph-venv/bin/pip install pysph==1.0b2
#   BIN         where sphPreProcess and sphFoam are   (default <repo>/build/bin)
#   THREADS     OpenMP threads for both codes          (default 2)
#   TF          simulated time in seconds              (default 0.6: the front has not yet hit
#               the far wall; PySPH's own default tf 2.5 segfaults near t = 0.94 s)
#   REPEAT      runs of each code, alternating PySPH and sphFoam (default 3); the minimum
#               of each is compared, which is what survives other work on a shared machine
#   SCHEMES     sphFoam's timeScheme(s), each run after every PySPH run (default
#               "symplectic verlet"). PySPH's PECIntegrator evaluates the forces once per step,
#               as Verlet does: verlet is the like-for-like pairing, symplectic the default scheme
#   KEEP=1      keep the temporary directory (logs, PySPH output folder, case)
#   STRICT=1    exit 1 when the target ratio (>= 5) is not met
#
# Exit status: 0 when both ran (or a part was skipped because PySPH is not installed or
# sphFoam is not built: a "skipped:" line says which), 1 when a run failed.
set -u

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
PYSPH_VENV=${PYSPH_VENV:-/opt/pysph-venv}
BIN=${BIN:-$root/build/bin}
THREADS=${THREADS:-2}
TF=${TF:-0.6}
REPEAT=${REPEAT:-3}
SCHEMES=${SCHEMES:-symplectic verlet}
DX=0.03                       # the case's dp; PySPH's example is only consistent at its default
                              # dx 0.03 (its particle mass and h stay those of dx 0.03)
caseSrc=$here/cases/damBreak2D_pysph
target=5

say() { printf '%s\n' "$*"; }
die() { printf 'run-pysph-comparison: %s\n' "$*" >&2; exit 1; }

py=$PYSPH_VENV/bin/python
if [ ! -x "$py" ] || ! "$py" -c 'import pysph.examples.dam_break_2d' >/dev/null 2>&1; then
    say "skipped: PySPH not installed (no python with pysph in PYSPH_VENV=$PYSPH_VENV;"
    say "         install: python3 -m venv $PYSPH_VENV && $PYSPH_VENV/bin/pip install pysph==1.0b2)"
    exit 0
fi
[ -d "$caseSrc/system" ] || die "case not found: $caseSrc"

work=$(mktemp -d "${TMPDIR:-/tmp}/pysph-comparison.XXXXXX") || die "cannot make a temporary directory"
if [ "${KEEP:-0}" = 1 ]; then
    say "keeping $work"
else
    trap 'rm -rf "$work"' EXIT
fi

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", b - a }'; }
minOf() { printf '%s\n' "$@" | sort -g | head -n 1; }
case $REPEAT in ''|*[!0-9]*|0) die "REPEAT must be a positive integer, got '$REPEAT'" ;; esac

say "PySPH comparison: dam break 2-D, dx = dp = $DX, tf = $TF s, $THREADS threads, $REPEAT runs each"
say "machine: $(nproc) cores, load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
say "PySPH: $("$py" -c 'import pysph; print(pysph.__version__)' 2>/dev/null) in $PYSPH_VENV"

# ---------------------------------------------------------------- (a) PySPH
# runPySPH N: one PySPH run; sets pyRun (its "Run took") and prints one line.
runPySPH() {
    local out=$work/pysph_out.$1 log=$work/log.pysph.$1 t0 t1 status
    t0=$(now)
    ( cd "$work" && OMP_NUM_THREADS=$THREADS "$py" -m pysph.examples.dam_break_2d \
          --openmp --dx "$DX" --tf "$TF" --disable-output -d "$out" ) > "$log" 2>&1
    status=$?
    t1=$(now)
    if [ $status -ne 0 ]; then
        tail -n 5 "$log" >&2
        die "PySPH failed (exit $status), log above ($log)"
    fi
    pyRun=$(sed -n 's/.*Run took: *\([0-9.eE+-]*\) *secs.*/\1/p' "$log" | tail -n 1)
    [ -n "$pyRun" ] || die "no 'Run took' line in PySPH's output ($log)"
    local setup steps
    setup=$(sed -n 's/.*Setup took: *\([0-9.eE+-]*\) *secs.*/\1/p' "$log" | tail -n 1)
    # PySPH's profile: one Integrator.stage1 call per time step (PECIntegrator).
    steps=$(awk -F, '$3 == "Integrator.stage1" { print $4; exit }' "$out/profile_info.csv" 2>/dev/null)
    if [ "$1" = 1 ]; then
        say "    particles        $(sed -n 's/^ *Total: *\([0-9]*\).*/\1/p' "$log" | head -n 1) (fluid $(sed -n 's/^ *fluid: *\([0-9]*\).*/\1/p' "$log" | head -n 1), boundary $(sed -n 's/^ *boundary: *\([0-9]*\).*/\1/p' "$log" | head -n 1))"
    fi
    say "    run $1: Run took $pyRun s, ${steps:-?} steps (Setup took ${setup:-?} s, not counted; command $(elapsed "$t0" "$t1") s)"
}

# ---------------------------------------------------------------- (b) sphFoam
# runSphFoam N: one sphFoam run on a fresh copy of the pre-processed case; sets sfTotal.
runSphFoam() {
    local case=$work/run.$1.$2/damBreak2D_pysph log=$work/log.sphFoam.$1.$2 t0 t1 status
    mkdir -p "$work/run.$1.$2" && cp -r "$prepared.$2" "$case" || die "cannot copy the case"
    t0=$(now)
    OMP_NUM_THREADS=$THREADS "$BIN/sphFoam" -case "$case" > "$log" 2>&1
    status=$?
    t1=$(now)
    if [ $status -ne 0 ]; then
        tail -n 5 "$log" >&2
        die "sphFoam failed (exit $status), log above ($log)"
    fi
    [ "${KEEP:-0}" = 1 ] || rm -rf "$work/run.$1.$2"
    local wall rate
    wall=$(elapsed "$t0" "$t1")
    sfTotal=$(awk '/Timing breakdown/ { f = 1 } f && $1 == "total" { print $2; exit }' "$log")
    rate=$(awk '/Timing breakdown/ { f = 1 } f && /particle-steps\/s/ { print; exit }' "$log" | sed 's/^ *//')
    if [ -z "$sfTotal" ]; then
        say "    (no 'total' in sphFoam's Timing breakdown: using the command's wall time)"
        sfTotal=$wall
    fi
    say "    run $1, $2: solver total $sfTotal s, ${rate:-?} (command $wall s)"
}

haveSphFoam=1
if [ ! -x "$BIN/sphPreProcess" ] || [ ! -x "$BIN/sphFoam" ]; then
    haveSphFoam=0
else
    # The simulated time follows TF (endTime and the single write at the end).
    prepared=$work/prepared/damBreak2D_pysph
    mkdir -p "$work/prepared" && cp -r "$caseSrc" "$prepared" || die "cannot copy the case"
    rm -f "$prepared/README.md"
    sed -i -e "s/^endTime:.*/endTime: $TF/" -e "s/^writeInterval:.*/writeInterval: $TF/" \
           -e "s/^threads:.*/threads: $THREADS/" "$prepared/system/controlDict"
    OMP_NUM_THREADS=$THREADS "$BIN/sphPreProcess" -case "$prepared" > "$work/log.sphPreProcess" 2>&1 \
        || { tail -n 5 "$work/log.sphPreProcess" >&2; die "sphPreProcess failed, log above"; }
    for scheme in $SCHEMES; do
        case $scheme in symplectic|verlet) ;; *) die "SCHEMES: unknown timeScheme '$scheme'" ;; esac
        cp -r "$prepared" "$prepared.$scheme" || die "cannot copy the case"
        sed -i "s/^timeScheme:.*/timeScheme: $scheme/" "$prepared.$scheme/system/sphSchemes"
    done
fi

pyTimes=()
declare -A sfTimes=()
for ((r = 1; r <= REPEAT; ++r)); do
    say ""
    say "(a) PySPH dam_break_2d --openmp --dx $DX --tf $TF --disable-output"
    runPySPH "$r"
    pyTimes+=("$pyRun")
    say "(b) sphFoam on tests/benchmarks/cases/damBreak2D_pysph"
    if [ $haveSphFoam = 0 ]; then
        say "skipped: sphFoam not built (no sphPreProcess/sphFoam in BIN=$BIN)"
        continue
    fi
    [ "$r" = 1 ] && say "    particles        $(awk '$1 == "total" && NF == 2 { print $2; exit }' "$work/log.sphPreProcess") (log.sphPreProcess)"
    for scheme in $SCHEMES; do
        runSphFoam "$r" "$scheme"
        sfTimes[$scheme]="${sfTimes[$scheme]:-} $sfTotal"
    done
done

# ---------------------------------------------------------------- (c) ratio
pyBest=$(minOf "${pyTimes[@]}")
say ""
say "PySPH Run took   $pyBest s  (min of: ${pyTimes[*]})"
if [ $haveSphFoam = 0 ]; then
    say "sphFoam          skipped (not built); no ratio"
    say "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
    exit 0
fi
allMet=1
for scheme in $SCHEMES; do
    # shellcheck disable=SC2086  # the list of times is meant to split
    sfBest=$(minOf ${sfTimes[$scheme]})
    ratio=$(awk -v a="$pyBest" -v b="$sfBest" 'BEGIN { if (b > 0) printf "%.2f", a / b; else print "inf" }')
    met=$(awk -v r="$ratio" -v t="$target" 'BEGIN { print (r == "inf" || r + 0 >= t) ? "met" : "NOT met" }')
    [ "$met" = met ] || allMet=0
    say "sphFoam total, $scheme   $sfBest s  (min of:${sfTimes[$scheme]})"
    say "ratio PySPH / sphFoam ($scheme) = $ratio  (target >= $target: $met)"
done
say "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
if [ "${STRICT:-0}" = 1 ] && [ "$allMet" != 1 ]; then exit 1; fi
exit 0
