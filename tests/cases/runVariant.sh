#!/usr/bin/env bash
# runVariant.sh WORKDIR SOURCE_CASE VARIANT [FILE:KEY=VALUE ...]
# runCase.sh on a resolution variant of a tutorial: system/refinementDict.VARIANT becomes
# system/refinementDict (what ./Allrun VARIANT does), then the edits and the run as runCase.sh.
set -euo pipefail
work=$1; src=$2; variant=$3; shift 3
here=$(cd "${0%/*}" && pwd)
stage="$work.source"
rm -rf "$stage"; mkdir -p "$(dirname "$stage")"; cp -r "$src" "$stage"
cp "$stage/system/refinementDict.$variant" "$stage/system/refinementDict"
"$here/runCase.sh" "$work" "$stage" "$@"
rm -rf "$stage"
