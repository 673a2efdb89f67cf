#!/usr/bin/env bash
# threads.sh WORKDIR SOURCE_CASE ENDTIME [FILE:KEY=VALUE ...]
# The same case with 1 and with 2 OpenMP threads gives bit-identical particles: every pair
# sum is taken by one thread in a fixed order, so the thread count cannot change a result.
set -euo pipefail
work=$1; src=$2; end=$3; shift 3
here=$(cd "${0%/*}" && pwd)
"$here/runCase.sh" "$work/t1" "$src" "system/controlDict:endTime=$end" "system/controlDict:threads=1" "$@" > /dev/null
"$here/runCase.sh" "$work/t2" "$src" "system/controlDict:endTime=$end" "system/controlDict:threads=2" "$@" > /dev/null
grep -q "^Threads: 2" "$work/t2/log.sphFoam" || { echo "the 2-thread run did not use 2 threads"; exit 1; }
"$SPH_CHECK" identical "$work/t1/$end/state.h5" "$work/t2/$end/state.h5"
