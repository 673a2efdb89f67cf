#!/usr/bin/env python3
"""Check that a case's <case>.pvd opens and every listed time has the particle arrays.

Usage:  scripts/check-pvd.py CASE_DIR        (or: pvpython scripts/check-pvd.py CASE_DIR)

Loads <CASE_DIR>/<name of CASE_DIR>.pvd with ParaView's own reader (paraview.simple, when run
by pvpython or a Python that has ParaView's modules), else with VTK's Python module (each
listed particles.vtp through vtkXMLPolyDataReader). If the running Python has neither, it
re-runs itself with pvpython or the system /usr/bin/python3 when those have them.

Checks: the .pvd parses, lists at least one time, every listed file exists and loads, has at
least one point and has the point arrays U (3 components), p, rho, mass, h, type, id, level
(1 component each). Prints one summary line; exits 0 when all is well, 1 otherwise (each
problem on its own line on stderr), 2 on bad usage. SPH_CHECK_PVD_BACKEND=vtk forces the VTK
reader even where ParaView's modules are present.
"""

import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

REQUIRED = {"U": 3, "p": 1, "rho": 1, "mass": 1, "h": 1, "type": 1, "id": 1, "level": 1}
REEXEC_GUARD = "SPH_CHECK_PVD_REEXEC"


def fail(problems, pvd):
    for p in problems:
        print(f"check-pvd: {pvd}: {p}", file=sys.stderr)
    print(f"check-pvd: FAILED {pvd}: {len(problems)} problem(s)")
    sys.exit(1)


def find_pvd(case_dir):
    case_dir = os.path.abspath(case_dir)
    name = os.path.basename(os.path.normpath(case_dir))
    return os.path.join(case_dir, name + ".pvd")


def parse_pvd(pvd):
    """[(time, absolute file)] in file order, or raise ValueError."""
    try:
        root = ET.parse(pvd).getroot()
    except (ET.ParseError, OSError) as e:
        raise ValueError(f"cannot parse: {e}")
    if root.tag != "VTKFile" or root.get("type") != "Collection":
        raise ValueError('root element is not <VTKFile type="Collection">')
    coll = root.find("Collection")
    if coll is None:
        raise ValueError("no <Collection> element")
    entries = []
    base = os.path.dirname(pvd)
    for ds in coll.findall("DataSet"):
        t, f = ds.get("timestep"), ds.get("file")
        if t is None or f is None:
            raise ValueError("a <DataSet> lacks timestep= or file=")
        try:
            tv = float(t)
        except ValueError:
            raise ValueError(f'timestep="{t}" is not a number')
        entries.append((tv, os.path.join(base, f)))
    return entries


def check_arrays(label, npoints, arrays, problems):
    """arrays: {name: components}."""
    if npoints <= 0:
        problems.append(f"{label}: no points")
    for name, comps in REQUIRED.items():
        if name not in arrays:
            problems.append(f"{label}: point array '{name}' missing")
        elif arrays[name] != comps:
            problems.append(
                f"{label}: point array '{name}' has {arrays[name]} components, expected {comps}")


def load_with_paraview(pvd, entries, problems):
    from paraview import simple  # noqa: import inside: only when available

    reader = simple.PVDReader(FileName=pvd)
    times = list(reader.TimestepValues or [])
    if len(entries) > 1 and len(times) != len(entries):
        problems.append(f"ParaView sees {len(times)} times, the file lists {len(entries)}")
    counts = []
    for t, f in entries:
        label = f"time {t:g} ({os.path.relpath(f, os.path.dirname(pvd))})"
        reader.UpdatePipeline(t)
        info = reader.GetDataInformation()
        npoints = info.GetNumberOfPoints()
        arrays = {}
        for name in reader.PointData.keys():
            arrays[name] = reader.PointData[name].GetNumberOfComponents()
        check_arrays(label, npoints, arrays, problems)
        counts.append(npoints)
    simple.Delete(reader)
    v = simple.GetParaViewVersion()
    version = f"{v.major}.{v.minor}" if hasattr(v, "major") else str(v)
    return "ParaView " + version, counts


def load_with_vtk(pvd, entries, problems):
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    from vtkmodules.vtkCommonCore import vtkVersion, vtkOutputWindow, vtkStringOutputWindow

    # Collect VTK's error messages instead of printing them.
    sink = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(sink)
    counts = []
    for t, f in entries:
        label = f"time {t:g} ({os.path.relpath(f, os.path.dirname(pvd))})"
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(f)
        if not reader.CanReadFile(f):
            problems.append(f"{label}: not a readable VTK XML PolyData file")
            counts.append(0)
            continue
        reader.Update()
        if reader.GetErrorCode() != 0:
            problems.append(f"{label}: read error {reader.GetErrorCode()}")
        out = reader.GetOutput()
        pd = out.GetPointData()
        arrays = {}
        for i in range(pd.GetNumberOfArrays()):
            a = pd.GetAbstractArray(i)
            arrays[a.GetName()] = a.GetNumberOfComponents()
        check_arrays(label, out.GetNumberOfPoints(), arrays, problems)
        counts.append(out.GetNumberOfPoints())
    return "VTK " + vtkVersion.GetVTKVersion(), counts


def have(module):
    try:
        __import__(module)
        return True
    except Exception:
        return False


def reexec(argv):
    """Re-run with an interpreter that has ParaView or VTK; returns only if there is none."""
    if os.environ.get(REEXEC_GUARD):
        return
    env = dict(os.environ, **{REEXEC_GUARD: "1"})
    candidates = []
    pv = shutil.which("pvpython")
    if pv:
        candidates.append([pv, "--force-offscreen-rendering"])
    for py in ("/usr/bin/python3", shutil.which("python3")):
        if py and os.path.realpath(py) != os.path.realpath(sys.executable):
            candidates.append([py])
    for cmd in candidates:
        probe = "import paraview.simple" if "pvpython" in cmd[0] else "import vtkmodules.vtkIOXML"
        try:
            ok = subprocess.run(cmd + ["-c", probe], env=env, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL, timeout=120).returncode == 0
        except (OSError, subprocess.TimeoutExpired):
            ok = False
        if ok:
            r = subprocess.run(cmd + [os.path.abspath(__file__)] + argv[1:], env=env)
            sys.exit(r.returncode)


def main(argv):
    args = [a for a in argv[1:] if not a.startswith("--")]
    if len(args) != 1 or "-h" in argv or "--help" in argv:
        print("usage: check-pvd.py CASE_DIR", file=sys.stderr)
        return 2
    case_dir = args[0]
    if not os.path.isdir(case_dir):
        print(f"check-pvd: {case_dir}: not a directory", file=sys.stderr)
        return 1
    pvd = find_pvd(case_dir)
    if not os.path.isfile(pvd):
        print(f"check-pvd: {pvd}: no such file", file=sys.stderr)
        return 1

    problems = []
    try:
        entries = parse_pvd(pvd)
    except ValueError as e:
        fail([str(e)], pvd)
    if not entries:
        fail(["the collection lists no times"], pvd)
    for t, f in entries:
        if not os.path.isfile(f):
            problems.append(f"time {t:g}: {f} does not exist")
    if problems:
        fail(problems, pvd)
    times = [t for t, _ in entries]
    if times != sorted(times):
        problems.append("times are not in increasing order")

    use_paraview = os.environ.get("SPH_CHECK_PVD_BACKEND", "") != "vtk" and have("paraview.simple")
    if use_paraview:
        backend, counts = load_with_paraview(pvd, entries, problems)
    elif have("vtkmodules.vtkIOXML"):
        backend, counts = load_with_vtk(pvd, entries, problems)
    else:
        reexec(argv)
        print("check-pvd: neither ParaView's Python (pvpython) nor VTK's Python module is "
              "available (install python3-vtk9)", file=sys.stderr)
        return 1
    if problems:
        fail(problems, pvd)
    print(f"check-pvd: OK {pvd}: {len(entries)} times {times[0]:g} .. {times[-1]:g}, "
          f"{min(counts)}..{max(counts)} points, arrays {' '.join(REQUIRED)} [{backend}]")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
