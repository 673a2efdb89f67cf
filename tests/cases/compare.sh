#!/usr/bin/env bash
# compare.sh WORKDIR TUTORIAL
# sphPostProcess -compare: the 2-D dam break at two resolutions (dp 0.05 and 0.04, 0.25 s), the
# surge front given a `reference` in controlDict (Koshizuka & Oka 1996); then
#   sphPostProcess -compare dp005 dp004 -func gauges -plot   (one PNG + csv per gauge)
#   sphPostProcess -compare dp005 dp004 -func front  -plot   (with the measured front)
#   sphPostProcess -case dp005 -func front -plotOnly         (controlDict's reference, no option)
# and checkCompare.py verifies the files: the PNGs exist and are PNGs, the joined csv holds
# exactly each case's series, and the error measures match a recomputation.
# Exit 77 (skipped) without matplotlib.
set -euo pipefail
work=$1; tut=$2
here=$(cd "${0%/*}" && pwd)
python3 -c "import matplotlib" 2>/dev/null || { echo "compare: matplotlib not available, skipped"; exit 77; }
rm -rf "$work"; mkdir -p "$work"
for dp in 0.05 0.04; do
    c=$work/dp${dp/./}
    "$here/runCase.sh" "$c" "$tut" system/preProcessDict:dp=$dp system/controlDict:endTime=0.25 \
        system/controlDict:writeInterval=0.05 > /dev/null
    # the front's reference, as a user writes it (time column by name, column map)
    python3 - "$c/system/controlDict" <<'PY'
import re, sys
p = sys.argv[1]
s = open(p).read()
s, n = re.subn(r"(\n  front:[^\n]*\n    type: surgeFront[^\n]*\n)",
               r"\1    reference: {file: constant/experiments/koshizuka_oka_1996_front.txt, time: time,"
               r" columns: {Xmax(tip_dam): 0}, window: [0, 0.2]}\n", s)
assert n == 1, "front function not found in " + p
open(p, "w").write(s)
PY
done
cd "$work"
"$SPH_BIN/sphPostProcess" -compare dp005 dp004 -func gauges -plot -out cmpGauges > log.gauges 2>&1 || { tail -5 log.gauges; exit 1; }
"$SPH_BIN/sphPostProcess" -compare dp005 dp004 -func front -plot -out cmpFront > log.front 2>&1 || { tail -5 log.front; exit 1; }
"$SPH_BIN/sphPostProcess" -case dp005 -func front -plotOnly > log.plotOnly 2>&1 || { tail -5 log.plotOnly; exit 1; }
# bad input: one case only, and a case without the function
status=0
if "$SPH_BIN/sphPostProcess" -compare dp005 -func front > log.bad1 2>&1; then echo "one case accepted"; status=1; fi
grep -q "at least two case folders" log.bad1 || { echo "bad1:"; cat log.bad1; status=1; }
if "$SPH_BIN/sphPostProcess" -compare dp005 dp004 -func nothing -out cmpBad > log.bad2 2>&1; then echo "unknown function accepted"; status=1; fi
grep -q "unknown function 'nothing'" log.bad2 || { echo "bad2:"; cat log.bad2; status=1; }
[ ! -e cmpBad ] || { echo "cmpBad written despite the error"; status=1; }
python3 "$here/checkCompare.py" "$work" || status=1
exit $status
