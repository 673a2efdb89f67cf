#!/usr/bin/env python3
"""Plot the time series of a sphSuite function object (docs/postprocessing.md).

    plot-postprocessing.py DIR [--out OUTDIR] [--title TITLE]
                               [--reference FILE [--columns 0,1] [--reference-label LABEL]]

DIR is either one output folder, postProcessing/<name>/<startTime>/, or the function's folder
postProcessing/<name>/, whose start-time folders (a run and its restarts) are joined in time
order, a later folder replacing the earlier ones from its start time on. Every .csv series
(p.csv, U.csv, height.csv, front.csv, ...; not position.csv) becomes <stem>.png in OUTDIR
(default DIR): one panel per quantity, one line per probe or location, axis labels with units
from the csv header ("p probe 0 [Pa]"). Missing values (nan) leave gaps.

--reference overlays measured data (e.g. constant/experiments/...) on the first panel of each
plot: whitespace-, comma- or semicolon-separated columns, lines that do not parse (titles,
headers) are skipped; --columns gives the time column and the value column(s), counted from 0.

Exit status: 0 plotted, 1 bad input (nothing to plot, unreadable file), 2 matplotlib missing.
"""

import argparse
import csv
import math
import os
import re
import sys

PROG = "plot-postprocessing"


def fail(msg, status=1):
    print(f"{PROG}: {msg}", file=sys.stderr)
    sys.exit(status)


def is_time_name(name):
    try:
        return math.isfinite(float(name))
    except ValueError:
        return False


def read_csv_series(path):
    """(header list, rows as lists of floats) of one csv twin."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        try:
            header = next(reader)
        except StopIteration:
            return None, []
        rows = []
        for r in reader:
            if not r:
                continue
            try:
                rows.append([float(v) for v in r])
            except ValueError:
                continue
    return header, rows


def collect(dir_):
    """{stem: (header, rows)} from one output folder or a function folder of several."""
    subdirs = sorted(
        (float(d), os.path.join(dir_, d))
        for d in os.listdir(dir_)
        if is_time_name(d) and os.path.isdir(os.path.join(dir_, d))
    )
    folders = subdirs if subdirs else [(None, dir_)]
    series = {}
    for start, folder in folders:
        for name in sorted(os.listdir(folder)):
            if not name.endswith(".csv") or name == "position.csv":
                continue
            header, rows = read_csv_series(os.path.join(folder, name))
            if header is None:
                continue
            stem = name[:-4]
            if stem in series and series[stem][0] == header and start is not None:
                old = [r for r in series[stem][1] if r[0] < start - 1e-12 * max(1.0, abs(start))]
                series[stem] = (header, old + rows)
            else:
                series[stem] = (header, rows)
    return series


def split_label(column):
    """'p probe 0 [Pa]' -> ('p', 'probe 0', 'Pa')."""
    m = re.match(r"^(.*?)\s*\[(.*)\]\s*$", column)
    name, unit = (m.group(1), m.group(2)) if m else (column.strip(), "")
    parts = name.split(" ", 1)
    return parts[0], (parts[1] if len(parts) > 1 else ""), unit


def read_reference(path, columns):
    xs, ys = [], [[] for _ in columns[1:]]
    with open(path, errors="replace") as f:
        for line in f:
            fields = [v for v in re.split(r"[\s,;]+", line.strip()) if v]
            try:
                vals = [float(fields[c]) for c in columns]
            except (ValueError, IndexError):
                continue
            xs.append(vals[0])
            for k, v in enumerate(vals[1:]):
                ys[k].append(v)
    return xs, ys


def main():
    ap = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n")[0])
    ap.add_argument("dir")
    ap.add_argument("--out", default=None)
    ap.add_argument("--title", default=None)
    ap.add_argument("--reference", default=None)
    ap.add_argument("--columns", default="0,1")
    ap.add_argument("--reference-label", default=None)
    a = ap.parse_args()

    if not os.path.isdir(a.dir):
        fail(f"'{a.dir}' is not a folder")
    series = collect(a.dir)
    if not series:
        fail(f"no .csv series in '{a.dir}'")
    try:
        columns = [int(c) for c in re.split(r"[,\s]+", a.columns.strip()) if c]
    except ValueError:
        fail(f"--columns '{a.columns}': expected column numbers like 0,1")
    if len(columns) < 2:
        fail("--columns needs a time column and at least one value column")
    ref = None
    if a.reference:
        if not os.path.isfile(a.reference):
            fail(f"reference file '{a.reference}' not found")
        ref = read_reference(a.reference, columns)
        if not ref[0]:
            fail(f"reference file '{a.reference}': no numeric rows in columns {columns}")
        ref_label = a.reference_label or os.path.basename(a.reference)

    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        fail(f"matplotlib is not available ({e}); install python3-matplotlib or pip install matplotlib", 2)

    out = a.out or a.dir
    os.makedirs(out, exist_ok=True)
    title = a.title or os.path.basename(os.path.normpath(a.dir))
    for stem, (header, rows) in sorted(series.items()):
        if not rows:
            print(f"{PROG}: {stem}: no samples yet, skipped")
            continue
        t = [r[0] for r in rows]
        groups = {}  # quantity -> [(column index, series label)]
        units = {}
        for i, col in enumerate(header[1:], start=1):
            q, lab, unit = split_label(col)
            groups.setdefault(q, []).append((i, lab))
            units[q] = unit
        fig, axes = plt.subplots(len(groups), 1, sharex=True, squeeze=False,
                                 figsize=(8, 2.2 + 2.3 * len(groups)))
        for ax, (q, cols) in zip(axes[:, 0], groups.items()):
            for i, lab in cols:
                ax.plot(t, [r[i] if i < len(r) else float("nan") for r in rows], lw=1.2, label=lab or q)
            unit = units[q]
            ax.set_ylabel(f"{q} [{unit}]" if unit else q)
            ax.grid(True, alpha=0.3)
        if ref is not None:
            ax0 = axes[0, 0]
            for k, ys in enumerate(ref[1]):
                lab = ref_label if len(ref[1]) == 1 else f"{ref_label} ({columns[k + 1]})"
                ax0.plot(ref[0], ys, "o", mfc="none", ms=5, color="k", label=lab)
        for ax in axes[:, 0]:
            if ax.get_legend_handles_labels()[0]:
                ax.legend(fontsize="small", loc="best")
        axes[-1, 0].set_xlabel(f"{split_label(header[0])[0]} [{split_label(header[0])[2] or 's'}]")
        fig.suptitle(f"{title}: {stem}")
        fig.tight_layout()
        png = os.path.join(out, stem + ".png")
        fig.savefig(png, dpi=120)
        plt.close(fig)
        print(f"{PROG}: wrote {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
