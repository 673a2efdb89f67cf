#!/usr/bin/env bash
# badInput.sh WORKDIR SOURCE_CASE PROGRAM FILE:KEY=VALUE
# A bad dictionary entry: the program exits non-zero with one line on stderr naming the file
# and the key, and the case directory is byte-for-byte unchanged.
set -uo pipefail
work=$1; src=$2; program=$3; edit=$4
rm -rf "$work"; mkdir -p "$(dirname "$work")"; cp -r "$src" "$work"
file=${edit%%:*}; kv=${edit#*:}; key=${kv%%=*}; value=${kv#*=}
sed -i "s|^$key:.*|$key: $value|" "$work/$file"
grep -q "^$key: $value" "$work/$file" || printf '%s: %s\n' "$key" "$value" >> "$work/$file"
before=$(cd "$work" && find . -type f -exec md5sum {} + | sort)
"$SPH_BIN/$program" -case "$work" > "$work.stdout" 2> "$work.stderr"
status=$?
after=$(cd "$work" && find . -type f -exec md5sum {} + | sort)
echo "exit status $status; stderr: $(cat "$work.stderr")"
[ $status -ne 0 ] || { echo "FAIL: exit status 0"; exit 1; }
[ "$(wc -l < "$work.stderr")" -eq 1 ] || { echo "FAIL: stderr is not one line"; exit 1; }
grep -q "$file" "$work.stderr" || { echo "FAIL: message does not name $file"; exit 1; }
grep -q "$key" "$work.stderr" || { echo "FAIL: message does not name $key"; exit 1; }
[ "$before" = "$after" ] || { echo "FAIL: the case directory changed"; exit 1; }
