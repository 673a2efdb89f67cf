#!/usr/bin/env python3
"""checkFoamReaders.py CASE: loads the function-object files of CASE with fluidfoam and foamlib
and compares every value with the .csv twin (read here with the csv module). The OpenFOAM-format
files carry 6 significant digits, so values must agree to 5e-6 relative (plus 1e-9 absolute
for values near zero); nan (no data) must be nan in both."""
import csv, math, os, sys

import numpy as np
import fluidfoam
from foamlib.postprocessing.load_tables import functionobject, load_tables
from foamlib.postprocessing.table_reader import TableReader

case = sys.argv[1]
pp = os.path.join(case, "postProcessing")
bad = []


def twin(rel):
    with open(os.path.join(pp, rel), newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(v) for v in r] for r in rows[1:]])


def same(name, got, want):
    got, want = np.asarray(got, float), np.asarray(want, float)
    if got.shape != want.shape:
        bad.append(f"{name}: shape {got.shape}, csv {want.shape}")
        return
    nan_ok = np.array_equal(np.isnan(got), np.isnan(want))
    m = ~np.isnan(want)
    close = np.all(np.abs(got[m] - want[m]) <= 5e-6 * np.abs(want[m]) + 1e-9 + 1e-12 * np.abs(want[m]).max(initial=0))
    if not (nan_ok and close):
        bad.append(f"{name}: values differ from the csv twin (nan pattern {'ok' if nan_ok else 'differs'})")
    print(f"{name}: {got.shape[0]} rows, {int(m.sum())} values, {int((~m).sum())} nan: "
          f"{'ok' if nan_ok and close else 'DIFFERENT'}")


# fluidfoam
_, p_csv = twin("wallProbes/0/p.csv")
_, U_csv = twin("wallProbes/0/U.csv")
loc, t, p = fluidfoam.readprobes(case, probes_name="wallProbes", time_name="0", name="p")
same("fluidfoam readprobes p", np.column_stack([t, p[:, :, 0]]), p_csv)
if not np.allclose(loc, [[3.94, 0.1, 0], [3.94, 0.4, 0]]):
    bad.append(f"fluidfoam probe locations {loc}")
loc, t, U = fluidfoam.readprobes(case, probes_name="wallProbes", time_name="0", name="U")
same("fluidfoam readprobes U", np.column_stack([t, U.reshape(len(t), -1)]), U_csv)
if np.nanmax(p_csv[:, 1]) < 1000:
    bad.append("the surge never reached probe 0: the run checks nothing")
f_csv = twin("tankForces/0/forces.csv")[1]
f = fluidfoam.readforce(case, namepatch="tankForces", time_name="0", name="forces")
# readforce: the columns of forces.dat, time, then forces and moments (pressure viscous porous)
same("fluidfoam readforce", f[:, [0, 1, 2, 3, 4, 5, 6, 10, 11, 12, 13, 14, 15]], f_csv)
if np.any(f[:, [7, 8, 9, 16, 17, 18]] != 0):
    bad.append("fluidfoam readforce: porous force or moment not zero")

# foamlib: its table reader drops columns that are nan throughout (dropna(axis=1, how="all")),
# so a probe that stays dry for the whole run is missing from its table; compare what is kept.
r = TableReader()


def kept(a):
    return a[:, ~np.all(np.isnan(a), axis=0)]


same("foamlib TableReader p", r.read(os.path.join(pp, "wallProbes/0/p")).to_numpy(), kept(p_csv))
same("foamlib TableReader U", r.read(os.path.join(pp, "wallProbes/0/U")).to_numpy(), kept(U_csv))
h = r.read(os.path.join(pp, "gauges/0/height.dat"))
if list(h.columns[:3]) != ["Time", "hB", "hL"]:
    bad.append(f"foamlib height.dat columns {list(h.columns)}")
same("foamlib TableReader height.dat", h.to_numpy(), twin("gauges/0/height.csv")[1])
same("foamlib load_tables height.dat", load_tables(functionobject("height.dat", "gauges"), case)
     .select_dtypes("number").to_numpy(), twin("gauges/0/height.csv")[1])
fd = r.read(os.path.join(pp, "tankForces/0/forces.dat")).to_numpy()
same("foamlib TableReader forces.dat", fd[:, [0, 1, 2, 3, 4, 5, 6, 10, 11, 12, 13, 14, 15]], f_csv)
same("foamlib TableReader front.dat", r.read(os.path.join(pp, "front/0/front.dat")).to_numpy(),
     twin("front/0/front.csv")[1])
same("foamlib TableReader p.csv", r.read(os.path.join(pp, "wallProbes/0/p.csv")).to_numpy(), p_csv)

for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
