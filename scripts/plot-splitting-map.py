#!/usr/bin/env python3
"""Heat maps of the splitting maps written by sphSplittingMap.

usage: plot-splitting-map.py DIR

For every DIR/splitting-NAME.csv (columns eps, alpha, Estar, mass_ratio, lambda_...) writes
DIR/splitting-NAME.png: log10 E*(eps, alpha) on the left, m_min/m_max on the right, with the
default (eps, alpha) from DIR/splitting-defaults.csv marked.
"""
import csv
import glob
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_map(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    eps = sorted({float(r["eps"]) for r in rows})
    alpha = sorted({float(r["alpha"]) for r in rows})
    E = [[math.nan] * len(eps) for _ in alpha]
    R = [[math.nan] * len(eps) for _ in alpha]
    for r in rows:
        i = alpha.index(float(r["alpha"]))
        j = eps.index(float(r["eps"]))
        e = float(r["Estar"])
        E[i][j] = math.log10(e) if e > 0 else math.nan
        R[i][j] = float(r["mass_ratio"])
    return eps, alpha, E, R


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 1
    out = sys.argv[1]
    defaults = {}
    dpath = os.path.join(out, "splitting-defaults.csv")
    if os.path.exists(dpath):
        with open(dpath, newline="") as f:
            for r in csv.DictReader(f):
                defaults[r["stencil"]] = (float(r["eps"]), float(r["alpha"]))
    for path in sorted(glob.glob(os.path.join(out, "splitting-*.csv"))):
        name = os.path.basename(path)[len("splitting-"):-len(".csv")]
        if name in ("defaults", "profile"):
            continue
        eps, alpha, E, R = read_map(path)
        de = (eps[1] - eps[0]) / 2 if len(eps) > 1 else 0.025
        da = (alpha[1] - alpha[0]) / 2 if len(alpha) > 1 else 0.025
        ext = [eps[0] - de, eps[-1] + de, alpha[0] - da, alpha[-1] + da]
        fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
        im0 = ax[0].imshow(E, origin="lower", extent=ext, aspect="auto", cmap="viridis")
        fig.colorbar(im0, ax=ax[0], label="log10 E*")
        ax[0].set_title(f"{name}: log10 E*")
        im1 = ax[1].imshow(R, origin="lower", extent=ext, aspect="auto", cmap="RdBu", vmin=-1, vmax=1)
        fig.colorbar(im1, ax=ax[1], label="m_min / m_max")
        ax[1].contour(eps, alpha, R, levels=[0.1], colors="k", linewidths=1)
        ax[1].set_title(f"{name}: m_min/m_max (black: 0.1)")
        for a in ax:
            a.set_xlabel("eps = d_k / h")
            a.set_ylabel("alpha = h_k / h")
            if name in defaults:
                a.plot(*defaults[name], "r*", markersize=12)
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"splitting-{name}.png"), dpi=110)
        plt.close(fig)
        print(f"wrote {os.path.join(out, 'splitting-' + name + '.png')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
