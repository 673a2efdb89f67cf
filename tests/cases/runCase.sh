#!/usr/bin/env bash
# runCase.sh WORKDIR SOURCE_CASE [FILE:KEY=VALUE ...]
# Copies a case (a tutorial or a test case) to WORKDIR, sets top-level dictionary keys
# (e.g. system/preProcessDict:dp=0.04), and runs sphPreProcess and sphFoam on it with logs in
# the case, as a tutorial's Allrun does. SPH_BIN must point at the built programs.
set -euo pipefail
work=$1; src=$2; shift 2
rm -rf "$work"
mkdir -p "$(dirname "$work")"
cp -r "$src" "$work"
# never start from time folders a developer left in the source case
find "$work" -mindepth 1 -maxdepth 1 -type d -regex '.*/[-+0-9.eE]+' -exec rm -rf {} +
rm -rf "$work/postProcessing" "$work"/log.* "$work"/*.pvd
for edit in "$@"; do
    file=${edit%%:*}; kv=${edit#*:}; key=${kv%%=*}; value=${kv#*=}
    if grep -q "^$key:" "$work/$file"; then
        sed -i "s|^$key:.*|$key: $value|" "$work/$file"
    else
        printf '%s: %s\n' "$key" "$value" >> "$work/$file"
    fi
done
"$SPH_BIN/sphPreProcess" -case "$work" > "$work/log.sphPreProcess" 2>&1 || { tail -5 "$work/log.sphPreProcess"; exit 1; }
if ! "$SPH_BIN/sphFoam" -case "$work" > "$work/log.sphFoam" 2>&1; then
    tail -20 "$work/log.sphFoam"; exit 1
fi
grep -E "^(Time =|ExecutionTime|deltaT)" "$work/log.sphFoam" | tail -3
sed -n '/Timing breakdown/,$p' "$work/log.sphFoam"
