#!/usr/bin/env python3
# Largest differences between two sphFoam state files (state.h5, docs/output-formats.md),
# particle by particle matched by id: for each of x, v, rho, h, mass the largest absolute
# difference and the largest one relative to the field's largest magnitude in the first file
# (a change of summation order shows as differences of a few 1e-16 relative at first, grown by
# the flow's own sensitivity over the run). Used for docs/performance.md's "Effect on results"
# lines; asserts nothing (a benchmark helper, not a test).
#
#   tests/benchmarks/compare-states.py A/state.h5 B/state.h5
import sys

import h5py
import numpy as np


def load(path):
    f = h5py.File(path, "r")
    ids = np.asarray(f["id"][...]).astype(np.int64)
    order = np.argsort(ids)
    return ids[order], {k: np.asarray(f[k][...])[order] for k in ("x", "v", "rho", "h", "mass")}


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: compare-states.py A/state.h5 B/state.h5")
    ia, a = load(sys.argv[1])
    ib, b = load(sys.argv[2])
    if not np.array_equal(ia, ib):
        sys.exit(f"different particles: {len(ia)} against {len(ib)} ids")
    for k in a:
        d = np.abs(a[k].astype(float) - b[k].astype(float))
        scale = np.max(np.abs(a[k])) if a[k].size else 0.0
        dmax = float(np.max(d)) if d.size else 0.0
        rel = dmax / scale if scale > 0 else 0.0
        print(f"{k:5s} max |diff| {dmax:.3e}  relative to max |{k}| {rel:.3e}  particles differing {int(np.count_nonzero(d.reshape(len(ia), -1).any(axis=1)))}")


if __name__ == "__main__":
    main()
