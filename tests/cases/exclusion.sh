#!/usr/bin/env bash
# exclusion.sh WORKDIR SOURCE_CASE
# Particles that leave the domain are excluded, never silently lost: the log reports them,
# state.h5 counts them, and particles + excluded = the initial count in every time folder.
set -euo pipefail
work=$1; src=$2
here=$(cd "${0%/*}" && pwd)
"$here/runCase.sh" "$work" "$src" > /dev/null
lines=$(grep -c "left the domain" "$work/log.sphFoam" || true)
echo "log lines reporting exclusions: $lines"
[ "$lines" -ge 1 ] || { echo "FAIL: no exclusion reported, the case does not test anything"; exit 1; }
"$SPH_CHECK" excluded "$work"
