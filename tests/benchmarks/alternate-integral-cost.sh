#!/usr/bin/env bash
# Two builds' INTEGRAL and DBC cost on a shared, noisy host: run-integral-cost.sh for each build
# in turn, ROUNDS times (A, B, A, B, ...), so that a change of the machine's load hits both alike;
# prints each run's damBreak2D line (CPU ms per step of DBC and INTEGRAL, INT/DBC) with its build.
# Speed is measured, never asserted (docs/performance.md, "INTEGRAL against DBC").
#
#   tests/benchmarks/alternate-integral-cost.sh BIN_A BIN_B [ROUNDS] [REPEATS]
#   (ROUNDS defaults to 3, REPEATS, the best-of count of each run-integral-cost.sh call, to 1;
#   DP2, END2 as for run-integral-cost.sh: END2=1 for the run to 1 s; CASES defaults to 2d)
set -euo pipefail
here=$(cd "${0%/*}" && pwd)
a=$1 b=$2
rounds=${3:-3}
reps=${4:-1}
export MODES=${MODES:-dbc integral} CASES=${CASES:-2d}
for ((r = 1; r <= rounds; ++r)); do
    for bin in "$a" "$b"; do
        "$here/run-integral-cost.sh" "$bin" "$reps" | grep '^damBreak' | sed "s|^|round $r  $bin  |"
    done
done
