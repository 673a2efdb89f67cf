#!/usr/bin/env bash
# guard.sh WORKDIR SOURCE_CASE [FILE:KEY=VALUE ...]
# A deliberately broken case (the edits make it unstable, e.g. a fixed deltaT far above the
# CFL limit) must stop with the guard's message, a non-zero status and a last good time folder.
set -uo pipefail
work=$1; src=$2; shift 2
here=$(cd "${0%/*}" && pwd)
if "$here/runCase.sh" "$work" "$src" "$@" > "$work.out" 2>&1; then
    echo "FAIL: the unstable case ran to the end"; cat "$work.out"; exit 1
fi
status=$(grep -c "stability guard" "$work/log.sphFoam")
[ "$status" -ge 1 ] || { echo "FAIL: no guard message"; tail "$work/log.sphFoam"; exit 1; }
msg=$(grep "^sphFoam: stability guard" "$work/log.sphFoam" | head -1)
echo "guard said: $msg"
echo "$msg" | grep -Eq "particle [0-9]+ at \(" || { echo "FAIL: message does not name a particle and position"; exit 1; }
echo "$msg" | grep -Eq "at step [0-9]+" || { echo "FAIL: message does not name the step"; exit 1; }
last=$(echo "$msg" | sed -n 's|.*last good state written to \(.*\)$|\1|p')
[ -f "$last/state.h5" ] && [ -f "$last/particles.vtp" ] || { echo "FAIL: last good state $last missing"; exit 1; }
echo "last good state: $last"
