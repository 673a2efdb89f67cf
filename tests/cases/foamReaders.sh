#!/usr/bin/env bash
# foamReaders.sh WORKDIR TUTORIAL
# The output files load in the OpenFOAM readers users have: fluidfoam (readprobes, readforce)
# and foamlib (TableReader, load_tables), with the values of the .csv twins. Runs the 2-D dam
# break (dp 0.05, 0.7 s: the surge hits the right wall) with probes p and U, waterHeight,
# surgeFront and forces at run time. The readers are not Debian packages: the test runs with
# $SPH_READERS_PYTHON (a python with `foamlib[postprocessing]` and `fluidfoam`, e.g.
#   python3 -m venv /tmp/foamvenv && /tmp/foamvenv/bin/pip install "foamlib[postprocessing]" fluidfoam
#   SPH_READERS_PYTHON=/tmp/foamvenv/bin/python ctest -R postProcess_foamReaders)
# or /tmp/foamvenv/bin/python, else python3; exit 77 (skipped) when none has them.
set -euo pipefail
work=$1; tut=$2
here=$(cd "${0%/*}" && pwd)
py=${SPH_READERS_PYTHON:-}
[ -n "$py" ] || { [ -x /tmp/foamvenv/bin/python ] && py=/tmp/foamvenv/bin/python || py=python3; }
"$py" -c "import fluidfoam, foamlib.postprocessing.table_reader" 2>/dev/null \
    || { echo "foamReaders: $py has no fluidfoam / foamlib[postprocessing], skipped"; exit 77; }
"$here/runCase.sh" "$work" "$tut" system/preProcessDict:dp=0.05 system/controlDict:endTime=0.7 \
    system/controlDict:writeInterval=0.1 > /dev/null
python3 - "$work/system/controlDict" <<'PY'
import re, sys
p = sys.argv[1]
s = open(p).read()
s, n = re.subn(r"(\n    type: probes\n    fields: )\[p\]", r"\1[p, U]", s)
assert n == 1, "wallProbes not found in " + p
s += "  tankForces:\n    type: forces\n    patches: [tank]\n    CofR: [2, 0]\n    sampleInterval: 0.01\n"
open(p, "w").write(s)
PY
# the run again with the edited functions (runCase.sh ran sphFoam with the tutorial's)
rm -rf "$work/postProcessing" "$work"/0.* "$work"/[1-9]*
"$SPH_BIN/sphFoam" -case "$work" > "$work/log.sphFoam" 2>&1 || { tail -5 "$work/log.sphFoam"; exit 1; }
"$py" "$here/checkFoamReaders.py" "$work"
