#!/usr/bin/env bash
# purge.sh WORKDIR SOURCE_CASE [FILE:KEY=VALUE ...]
# purgeWrite: 2 keeps the 0 folder and the two newest time folders, and <case>.pvd lists
# exactly the folders that remain.
set -euo pipefail
work=$1; src=$2; shift 2
here=$(cd "${0%/*}" && pwd)
"$here/runCase.sh" "$work" "$src" system/controlDict:purgeWrite=2 system/controlDict:endTime=0.1 \
    system/controlDict:writeInterval=0.02 "$@" > /dev/null
folders=$(cd "$work" && ls -d [0-9]* | sort -g | tr '\n' ' ')
echo "time folders: $folders"
[ "$folders" = "0 0.08 0.1 " ] || { echo "FAIL: expected 0 0.08 0.1"; exit 1; }
listed=$(grep -o 'file="[^"]*"' "$work/$(basename "$work").pvd" | tr '\n' ' ')
echo "pvd lists: $listed"
[ "$listed" = 'file="0/particles.vtp" file="0.08/particles.vtp" file="0.1/particles.vtp" ' ] || { echo "FAIL: pvd"; exit 1; }
