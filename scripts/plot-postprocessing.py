#!/usr/bin/env python3
"""Plot the time series of a sphSuite function object (docs/postprocessing.md).

    plot-postprocessing.py DIR [--out OUTDIR] [--title TITLE] [REFERENCE]
    plot-postprocessing.py --case LABEL DIR [--case LABEL DIR ...] --out OUTDIR [--no-png] [REFERENCE]

    REFERENCE = --reference FILE [--columns T,C1,C2...] [--series S1,S2...] [--field Q]
                [--labels L1,L2...] [--window FROM:TO] [--reference-label LABEL]

DIR is either one output folder, postProcessing/<name>/<startTime>/, or the function's folder
postProcessing/<name>/, whose start-time folders (a run and its restarts) are joined in time
order, a later folder replacing the earlier ones from its start time on. Every .csv series
(p.csv, U.csv, height.csv, front.csv, forces.csv; not position.csv) becomes <stem>.png in
OUTDIR (default DIR): one panel per quantity, one line per probe or location, axis labels with
units from the csv header ("p probe 0 [Pa]"). Missing values (nan) leave gaps.

--reference overlays measured data: whitespace-, comma- or semicolon-separated columns, lines
that do not parse as numbers (titles, headers) are skipped. --columns gives the time column and
the value column(s), counted from 0. --series gives, for each value column, the probe or
location number it was measured at (-1: none); --field the quantity it measures (p, U_x, hB, x,
Fp_x, ...). Measured data is drawn as open circles, or dashed where there are more than 200
points in the plotted time range. A column with a series is drawn on the panel of --field in
the colour of that series' line, and is compared with it: <stem>-reference.png (one panel per column: simulated
and measured) and <stem>-reference.csv (RMS error and peaks over --window, default the whole
common time range). A column without a series (-1) is drawn on the panel of --field, or on the
first panel of every plot when --field is not given.

--case LABEL DIR (repeated) is the compare mode: the same function of several cases, one
OUTDIR/<stem>_<series>.png per probe or location (e.g. p_probe0.png, height_location1.png), a
panel per quantity and a line per case (legend: the labels), with the reference columns of that
series; and the joined series it plots as OUTDIR/<stem>_<series>.csv (columns case, Time [s],
then the quantities), plus <stem>_<series>-reference.csv (the error measures per case) where a
reference column belongs to the series. --no-png writes the csv files only.

Exit status: 0 done, 1 bad input (nothing to plot, unreadable file), 2 matplotlib missing.
"""

import argparse
import bisect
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
            if not name.endswith(".csv") or name == "position.csv" or name.endswith("-reference.csv"):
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


def series_number(label):
    """'probe 3' -> 3, 'location 1' -> 1; a function with one series ('front', '') -> 0."""
    m = re.search(r"(\d+)\s*$", label)
    return int(m.group(1)) if m else 0


def quantity_groups(header):
    """quantity -> [(column index, series label)], quantity -> unit, in header order."""
    groups, units = {}, {}
    for i, col in enumerate(header[1:], start=1):
        q, lab, unit = split_label(col)
        groups.setdefault(q, []).append((i, lab))
        units[q] = unit
    return groups, units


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


def interpolate(ts, vs, t):
    """Linear interpolation of the series (ts ascending) at t; nan outside or next to a nan."""
    i = bisect.bisect_left(ts, t)
    if i < len(ts) and ts[i] == t:
        return vs[i]
    if i == 0 or i >= len(ts):
        return float("nan")
    t0, t1, v0, v1 = ts[i - 1], ts[i], vs[i - 1], vs[i]
    return v0 + (v1 - v0) * (t - t0) / (t1 - t0)


def measures(ts, vs, rt, rv, window):
    """Error measures of a simulated series (ts, vs) against a measured one (rt, rv) over the
    window clipped to the common time range: RMS of (simulated - measured) at the measured
    times (simulated interpolated linearly, nan samples left out), and the peak of each with
    its time. None when the two do not overlap."""
    fin = [(t, v) for t, v in zip(ts, vs) if math.isfinite(v)]
    if not fin or not rt:
        return None
    lo = max(min(ts), min(rt), window[0] if window else -math.inf)
    hi = min(max(ts), max(rt), window[1] if window else math.inf)
    if not hi > lo:
        return None
    err = []
    for t, v in zip(rt, rv):
        if lo <= t <= hi and math.isfinite(v):
            s = interpolate(ts, vs, t)
            if math.isfinite(s):
                err.append((s - v) ** 2)
    sim = [(v, t) for t, v in fin if lo <= t <= hi]
    n_all = sum(1 for t in ts if lo <= t <= hi)
    ref = [(v, t) for t, v in zip(rt, rv) if lo <= t <= hi and math.isfinite(v)]
    if not err or not sim or not ref:
        return None
    ps, pst = max(sim)
    pr, prt = max(ref)
    return {"from": lo, "to": hi, "samples": len(err), "valid": len(sim) / max(n_all, 1),
            "rms": math.sqrt(sum(err) / len(err)),
            "peak_sim": ps, "t_peak_sim": pst, "peak_ref": pr, "t_peak_ref": prt}


MEASURE_HEADER = ["from [s]", "to [s]", "samples", "simulated with data [%]", "RMS error [{u}]",
                  "peak simulated [{u}]", "time of peak simulated [s]", "peak measured [{u}]",
                  "time of peak measured [s]"]


def measure_row(m):
    return [f"{m['from']:.10g}", f"{m['to']:.10g}", str(m["samples"]), f"{100 * m['valid']:.1f}", f"{m['rms']:.6g}",
            f"{m['peak_sim']:.6g}", f"{m['t_peak_sim']:.10g}", f"{m['peak_ref']:.6g}", f"{m['t_peak_ref']:.10g}"]


def within(rt, rv, t0, t1):
    """The measured points inside the simulated time range [t0, t1] (the measurement may run
    longer than the run; points outside it would only stretch the axes)."""
    pts = [(t, v) for t, v in zip(rt, rv) if t0 <= t <= t1]
    return [t for t, _ in pts], [v for _, v in pts]


def plot_measured(ax, t, v, colour, label, ms=4):
    """Measured data: open circles, or a dashed line where the points are too dense to tell
    apart (1 ms sampling over seconds)."""
    if len(t) > 200:
        ax.plot(t, v, "--", lw=1.0, color=colour, label=label)
    else:
        ax.plot(t, v, "o", mfc="none", ms=ms, color=colour, label=label)


def load_matplotlib():
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        fail(f"matplotlib is not available ({e}); install python3-matplotlib or pip install matplotlib", 2)
    return plt


class Reference:
    """The measured columns, with the series and quantity each is compared with."""

    def __init__(self, a):
        self.columns = []
        self.cols = []
        if not a.reference:
            return
        if not os.path.isfile(a.reference):
            fail(f"reference file '{a.reference}' not found")
        try:
            cols = [int(c) for c in re.split(r"[,\s]+", a.columns.strip()) if c]
        except ValueError:
            fail(f"--columns '{a.columns}': expected column numbers like 0,1")
        if len(cols) < 2:
            fail("--columns needs a time column and at least one value column")
        n = len(cols) - 1
        series = [int(s) for s in a.series.split(",")] if a.series else [-1] * n
        labels = a.labels.split(",") if a.labels else []
        if len(series) != n or (labels and len(labels) != n):
            fail("--series and --labels need one entry per value column of --columns")
        self.t, ys = read_reference(a.reference, cols)
        if not self.t:
            fail(f"reference file '{a.reference}': no numeric rows in columns {cols}")
        base = a.reference_label or os.path.basename(a.reference)
        self.field = a.field
        self.window = None
        if a.window:
            lo, hi = (float(x) for x in a.window.split(":"))
            self.window = (lo, hi)
        for k in range(n):
            lab = labels[k] if labels else (base if n == 1 else f"{base} ({cols[k + 1]})")
            if labels:
                lab = f"{lab} ({base})"
            self.columns.append({"values": ys[k], "series": series[k], "label": lab,
                                 "name": labels[k] if labels else str(cols[k + 1])})

    def for_panel(self, quantity, first_panel):
        """The columns drawn on a panel: those of its quantity, or (without --field) the
        columns without a series on the first panel."""
        out = []
        for c in self.columns:
            if self.field:
                if quantity == self.field:
                    out.append(c)
            elif c["series"] < 0 and first_panel:
                out.append(c)
        return out


def plot_function(a, ref):
    if not os.path.isdir(a.dir):
        fail(f"'{a.dir}' is not a folder")
    series = collect(a.dir)
    if not series:
        fail(f"no .csv series in '{a.dir}'")
    plt = load_matplotlib()
    out = a.out or a.dir
    os.makedirs(out, exist_ok=True)
    title = a.title or os.path.basename(os.path.normpath(a.dir))
    for stem, (header, rows) in sorted(series.items()):
        if not rows:
            print(f"{PROG}: {stem}: no samples yet, skipped")
            continue
        t = [r[0] for r in rows]
        col = lambda i: [r[i] if i < len(r) else float("nan") for r in rows]
        groups, units = quantity_groups(header)
        fig, axes = plt.subplots(len(groups), 1, sharex=True, squeeze=False, figsize=(8, 2.2 + 2.3 * len(groups)))
        compared = []  # (reference column, quantity, column index, series label)
        for p, (ax, (q, cols)) in enumerate(zip(axes[:, 0], groups.items())):
            colour = {}
            for i, lab in cols:
                line, = ax.plot(t, col(i), lw=1.2, label=lab or q)
                colour[series_number(lab)] = (line.get_color(), i, lab)
            for c in ref.for_panel(q, p == 0):
                s = colour.get(c["series"])
                plot_measured(ax, *within(ref.t, c["values"], t[0], t[-1]), s[0] if s else "k", c["label"])
                if s:
                    compared.append((c, q, s[1], s[2]))
            unit = units[q]
            ax.set_ylabel(f"{q} [{unit}]" if unit else q)
            ax.grid(True, alpha=0.3)
        for ax in axes[:, 0]:
            if ax.get_legend_handles_labels()[0]:
                ax.legend(fontsize="small", loc="best")
        tq, _, tu = split_label(header[0])
        axes[-1, 0].set_xlabel(f"{tq} [{tu or 's'}]")
        if ref.columns and t[-1] > t[0]:
            axes[-1, 0].set_xlim(t[0], t[-1])   # the measurement may run longer than the run
        fig.suptitle(f"{title}: {stem}")
        fig.tight_layout(rect=(0, 0, 1, 0.97))
        png = os.path.join(out, stem + ".png")
        fig.savefig(png, dpi=120)
        plt.close(fig)
        print(f"{PROG}: wrote {png}")
        if compared:
            compare_with_reference(plt, out, stem, title, t, col, units, compared, ref)


def compare_with_reference(plt, out, stem, title, t, col, units, compared, ref):
    """<stem>-reference.png (one panel per measured column) and <stem>-reference.csv."""
    fig, axes = plt.subplots(len(compared), 1, sharex=True, squeeze=False, figsize=(8, 1.6 + 2.0 * len(compared)))
    lines = []
    for ax, (c, q, i, lab) in zip(axes[:, 0], compared):
        ax.plot(t, col(i), lw=1.2, label=f"{q} {lab}".strip())
        plot_measured(ax, *within(ref.t, c["values"], t[0], t[-1]), "k", c["label"], ms=3)
        ax.set_ylabel(f"{q} [{units[q]}]" if units[q] else q)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize="small", loc="best")
        m = measures(t, col(i), ref.t, c["values"], ref.window)
        if m:
            lines.append([c["name"], lab, q] + measure_row(m))
            print(f"{PROG}: {c['name']} vs {q} {lab}: RMS error {m['rms']:.4g} {units[q]} over "
                  f"[{m['from']:.4g}, {m['to']:.4g}] s ({100 * m['valid']:.0f} % of the samples with data); "
                  f"peak {m['peak_sim']:.4g} at {m['t_peak_sim']:.4g} s "
                  f"(measured {m['peak_ref']:.4g} at {m['t_peak_ref']:.4g} s)")
    axes[-1, 0].set_xlabel("Time [s]")
    if t[-1] > t[0]:
        axes[-1, 0].set_xlim(t[0], t[-1])
    fig.suptitle(f"{title}: {stem} against the measurement")
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    png = os.path.join(out, stem + "-reference.png")
    fig.savefig(png, dpi=120)
    plt.close(fig)
    print(f"{PROG}: wrote {png}")
    unit = units[compared[0][1]]
    with open(os.path.join(out, stem + "-reference.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["reference", "series", "quantity"] + [h.format(u=unit) for h in MEASURE_HEADER])
        w.writerows(lines)


def compare_cases(a, ref):
    if not a.out:
        fail("--case needs --out OUTDIR")
    cases = []
    for label, d in a.case:
        if not os.path.isdir(d):
            fail(f"case '{label}': '{d}' is not a folder")
        s = collect(d)
        if not s:
            fail(f"case '{label}': no .csv series in '{d}'")
        cases.append((label, s))
    plt = None if a.no_png else load_matplotlib()
    os.makedirs(a.out, exist_ok=True)
    title = a.title or "compare"
    stems = []
    for _, s in cases:
        stems += [k for k in s if k not in stems]
    for stem in stems:
        # series label -> quantity -> unit, in the order of the first case holding them
        layout = {}
        for _, s in cases:
            if stem not in s:
                continue
            groups, units = quantity_groups(s[stem][0])
            for q, cols in groups.items():
                for _, lab in cols:
                    layout.setdefault(lab, {}).setdefault(q, units[q])
        for lab, quantities in layout.items():
            name = stem if not lab or lab == stem else f"{stem}_{lab.replace(' ', '')}"
            joined = []  # (case, t, [values per quantity])
            per_case = []
            for label, s in cases:
                if stem not in s:
                    continue
                header, rows = s[stem]
                idx = {}
                for i, col in enumerate(header[1:], start=1):
                    q, l2, _ = split_label(col)
                    if l2 == lab:
                        idx[q] = i
                t = [r[0] for r in rows]
                vals = {q: [r[idx[q]] if q in idx and idx[q] < len(r) else float("nan") for r in rows]
                        for q in quantities}
                per_case.append((label, t, vals))
                for k, tk in enumerate(t):
                    joined.append((label, tk, [vals[q][k] for q in quantities]))
            with open(os.path.join(a.out, name + ".csv"), "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(["case", "Time [s]"] + [f"{q} [{u}]" if u else q for q, u in quantities.items()])
                for label, tk, vs in joined:
                    w.writerow([label, f"{tk:.10g}"] + [f"{v:.10g}" for v in vs])
            print(f"{PROG}: wrote {os.path.join(a.out, name + '.csv')}")
            refs = {q: [c for c in ref.for_panel(q, p == 0) if c["series"] < 0 or c["series"] == series_number(lab)]
                    for p, q in enumerate(quantities)}
            rows_m = []
            for q, cs in refs.items():
                for c in cs:
                    if c["series"] < 0:
                        continue
                    for label, t, vals in per_case:
                        m = measures(t, vals[q], ref.t, c["values"], ref.window)
                        if m:
                            rows_m.append([label, c["name"], q] + measure_row(m))
            if rows_m:
                unit = next(iter(quantities.values()))
                with open(os.path.join(a.out, name + "-reference.csv"), "w", newline="") as f:
                    w = csv.writer(f)
                    w.writerow(["case", "reference", "quantity"] + [h.format(u=unit) for h in MEASURE_HEADER])
                    w.writerows(rows_m)
            if plt is None:
                continue
            fig, axes = plt.subplots(len(quantities), 1, sharex=True, squeeze=False,
                                     figsize=(8, 2.2 + 2.3 * len(quantities)))
            t0 = min(t[0] for _, t, _ in per_case if t)
            t1 = max(t[-1] for _, t, _ in per_case if t)
            for ax, (q, u) in zip(axes[:, 0], quantities.items()):
                for label, t, vals in per_case:
                    ax.plot(t, vals[q], lw=1.2, label=label)
                for c in refs[q]:
                    plot_measured(ax, *within(ref.t, c["values"], t0, t1), "k", c["label"])
                ax.set_ylabel(f"{q} [{u}]" if u else q)
                ax.grid(True, alpha=0.3)
                ax.legend(fontsize="small", loc="best")
            axes[-1, 0].set_xlabel("Time [s]")
            if ref.columns and t1 > t0:
                axes[-1, 0].set_xlim(t0, t1)
            fig.suptitle(f"{title}: {stem}" + (f", {lab}" if lab and lab != stem else ""))
            fig.tight_layout(rect=(0, 0, 1, 0.97))
            png = os.path.join(a.out, name + ".png")
            fig.savefig(png, dpi=120)
            plt.close(fig)
            print(f"{PROG}: wrote {png}")


def main():
    ap = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n")[0])
    ap.add_argument("dir", nargs="?")
    ap.add_argument("--case", nargs=2, action="append", metavar=("LABEL", "DIR"))
    ap.add_argument("--no-png", action="store_true")
    ap.add_argument("--out", default=None)
    ap.add_argument("--title", default=None)
    ap.add_argument("--reference", default=None)
    ap.add_argument("--columns", default="0,1")
    ap.add_argument("--series", default=None)
    ap.add_argument("--labels", default=None)
    ap.add_argument("--field", default=None)
    ap.add_argument("--window", default=None)
    ap.add_argument("--reference-label", default=None)
    a = ap.parse_args()
    ref = Reference(a)
    if a.case:
        if a.dir:
            fail("give either DIR or --case LABEL DIR ..., not both")
        compare_cases(a, ref)
    elif a.dir:
        plot_function(a, ref)
    else:
        fail("nothing to plot: give DIR or --case LABEL DIR")
    return 0


if __name__ == "__main__":
    sys.exit(main())
