#!/usr/bin/env python3
"""checkCompare.py WORK: checks what compare.sh made sphPostProcess write. Independent of
scripts/plot-postprocessing.py: it reads the cases' own .csv files and recomputes."""
import csv, math, os, sys

work = sys.argv[1]
cases = ["dp005", "dp004"]
bad = []


def check(cond, msg):
    if not cond:
        bad.append(msg)
        print("FAIL:", msg)


def rows(path):
    with open(path, newline="") as f:
        r = list(csv.reader(f))
    return r[0], r[1:]


def is_png(path):
    with open(path, "rb") as f:
        return f.read(8) == b"\x89PNG\r\n\x1a\n" and os.path.getsize(path) > 5000


# 1. gauges: one PNG and one csv per location; the csv holds each case's hB and hL exactly
#    (10 significant digits, as the cases' height.csv).
for k in range(4):
    png = os.path.join(work, "cmpGauges", f"height_location{k}.png")
    check(os.path.isfile(png) and is_png(png), f"{png} missing or not a PNG")
    head, joined = rows(os.path.join(work, "cmpGauges", f"height_location{k}.csv"))
    check(head == ["case", "Time [s]", "hB [m]", "hL [m]"], f"header {head}")
    for c in cases:
        h, src = rows(os.path.join(work, c, "postProcessing", "gauges", "0", "height.csv"))
        iB = h.index(f"hB location {k} [m]")
        iL = h.index(f"hL location {k} [m]")
        mine = [r[1:] for r in joined if r[0] == c]
        check(len(mine) == len(src) and len(src) > 10, f"{c} location {k}: {len(mine)} rows, source {len(src)}")
        for a, b in zip(mine, src):
            same = all(abs(float(x) - float(y)) <= 1e-9 * max(1.0, abs(float(y)))
                       for x, y in zip(a, [b[0], b[iB], b[iL]]))
            if not same:
                check(False, f"{c} location {k}: joined {a} vs source {b[0]} {b[iB]} {b[iL]}")
                break

# 2. front: PNG, csv, and the error measures recomputed here over [0, 0.2] s (the window):
#    RMS of (simulated interpolated linearly at each measured time - measured).
check(is_png(os.path.join(work, "cmpFront", "front.png")), "cmpFront/front.png")
ref = []
with open(os.path.join(work, "dp005", "constant", "experiments", "koshizuka_oka_1996_front.txt")) as f:
    for line in f:
        try:
            t, x = (float(v) for v in line.split()[:2])
            ref.append((t, x))
        except ValueError:
            pass
head, m = rows(os.path.join(work, "cmpFront", "front-reference.csv"))
check(head[:3] == ["case", "reference", "quantity"] and "RMS error [m]" in head, f"measures header {head}")
for c in cases:
    _, src = rows(os.path.join(work, c, "postProcessing", "front", "0", "front.csv"))
    ts = [float(r[0]) for r in src]
    xs = [float(r[1]) for r in src]
    lo, hi = max(ts[0], ref[0][0], 0.0), min(ts[-1], ref[-1][0], 0.2)
    err = []
    for t, x in ref:
        if lo <= t <= hi:
            j = next(i for i in range(1, len(ts)) if ts[i] >= t)
            s = xs[j - 1] + (xs[j] - xs[j - 1]) * (t - ts[j - 1]) / (ts[j] - ts[j - 1])
            err.append((s - x) ** 2)
    rms = math.sqrt(sum(err) / len(err))
    row = [r for r in m if r[0] == c]
    check(len(row) == 1, f"{c}: {len(row)} measure rows")
    if row:
        got = dict(zip(head, row[0]))
        # printed with 6 significant digits
        check(abs(float(got["RMS error [m]"]) - rms) <= 1e-5 * rms, f"{c}: RMS {got['RMS error [m]']} vs {rms}")
        check(int(got["samples"]) == len(err), f"{c}: samples {got['samples']} vs {len(err)}")
        check(abs(float(got["to [s]"]) - hi) < 1e-12 and abs(float(got["from [s]"]) - lo) < 1e-12,
              f"{c}: window {got['from [s]']}..{got['to [s]']} vs {lo}..{hi}")
        print(f"{c}: front RMS error {rms:.4g} m over [{lo:.4g}, {hi:.4g}] s, {len(err)} measured points")

# 3. -plotOnly took the reference from controlDict: front.png, front-reference.png/.csv.
pp = os.path.join(work, "dp005", "postProcessing", "front")
for f in ("front.png", "front-reference.png"):
    check(is_png(os.path.join(pp, f)), f"{pp}/{f}")
check(os.path.isfile(os.path.join(pp, "front-reference.csv")), f"{pp}/front-reference.csv")
sys.exit(1 if bad else 0)
