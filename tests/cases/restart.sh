#!/usr/bin/env bash
# restart.sh WORKDIR SOURCE_CASE MIDTIME ENDTIME [FILE:KEY=VALUE ...]
# Runs a case uninterrupted to ENDTIME, then a copy stopped at MIDTIME and restarted
# (startFrom latestTime) to ENDTIME, and requires bit-identical particles at ENDTIME.
set -euo pipefail
work=$1; src=$2; mid=$3; end=$4; shift 4
here=$(cd "${0%/*}" && pwd)
"$here/runCase.sh" "$work/full" "$src" "system/controlDict:endTime=$end" "$@" > /dev/null
"$here/runCase.sh" "$work/split" "$src" "system/controlDict:endTime=$mid" "$@" > /dev/null
sed -i "s|^endTime:.*|endTime: $end|" "$work/split/system/controlDict"
"$SPH_BIN/sphFoam" -case "$work/split" > "$work/split/log.sphFoam.restart" 2>&1 || { tail "$work/split/log.sphFoam.restart"; exit 1; }
grep -q "Starting from .*/$mid " "$work/split/log.sphFoam.restart" || { echo "restart did not start from $mid"; grep Starting "$work/split/log.sphFoam.restart"; exit 1; }
"$SPH_CHECK" identical "$work/full/$end/state.h5" "$work/split/$end/state.h5"
