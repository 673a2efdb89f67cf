#!/usr/bin/env bash
# badGeometry.sh WORKDIR SOURCE_CASE SETUP WORD...
# Bad geometry through sphPreProcess: SETUP (a shell command run in the copied case) breaks a
# surface file or an entry; sphPreProcess must exit non-zero with one line on stderr that
# holds every WORD (file names, what was expected), and leave the case byte-for-byte unchanged.
set -uo pipefail
work=$1; src=$2; setup=$3; shift 3
rm -rf "$work"; mkdir -p "$(dirname "$work")"; cp -r "$src" "$work"
(cd "$work" && bash -c "$setup") || { echo "FAIL: setup '$setup' failed"; exit 1; }
before=$(cd "$work" && find . -type f -exec md5sum {} + | sort)
"$SPH_BIN/sphPreProcess" -case "$work" > "$work.stdout" 2> "$work.stderr"
status=$?
after=$(cd "$work" && find . -type f -exec md5sum {} + | sort)
echo "exit status $status; stderr: $(cat "$work.stderr")"
[ $status -ne 0 ] || { echo "FAIL: exit status 0"; exit 1; }
[ "$(wc -l < "$work.stderr")" -eq 1 ] || { echo "FAIL: stderr is not one line"; exit 1; }
for word in "$@"; do
    grep -qF -- "$word" "$work.stderr" || { echo "FAIL: message does not contain '$word'"; exit 1; }
done
[ "$before" = "$after" ] || { echo "FAIL: the case directory changed"; exit 1; }
echo "OK"
