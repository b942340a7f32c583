"""VTK files of a finished run read back with VTK's own readers.

Usage: python3 test_vtk.py <run-dir> <case.toml>

The run (tests/test_vtk.sh makes it) wrote <run>/vtk/ with output.vtk =
true. Each file is read by vtkXMLPolyDataReader / vtkXMLImageDataReader and
checked against values from elsewhere: the saved field CSVs (the same
doubles), the case file (the diameter range, the friction), series.csv
(the axial strain of each state's step), summary.json (the grain count, the
dissipation totals) and hand counts (two membrane chains of n discs have
n - 2 bonds). Exit 77 (ctest's skip) when `import vtk` fails.
"""
import csv
import json
import math
import os
import sys
import tomllib
import xml.etree.ElementTree as ET

try:
    import vtk
except ImportError as e:
    print(f"skipped: python3 cannot import vtk ({e}); install Debian's python3-vtk9")
    sys.exit(77)

run, case_file = sys.argv[1], sys.argv[2]
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def close(a, b, rel=1e-12):
    return abs(a - b) <= rel * max(abs(a), abs(b), 1e-300)


def table(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    head = rows[0]
    return [dict(zip(head, map(float, r))) for r in rows[1:]]


def values(arr):
    c = arr.GetNumberOfComponents()
    return [arr.GetTuple(i) if c > 1 else arr.GetValue(i) for i in range(arr.GetNumberOfTuples())]


def polydata(path):
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    check(r.GetErrorCode() == 0, f"{path}: the reader failed")
    return r.GetOutput()


with open(case_file, "rb") as f:
    case = tomllib.load(f)
summary = json.load(open(os.path.join(run, "summary.json")))
states = summary["outputs"]["states"]
series = table(os.path.join(run, "series.csv"))
strain_at_step = {int(r["step"]): r["axial_strain"] for r in series}
fields = os.path.join(run, "fields")
vtkdir = os.path.join(run, "vtk")

# The collection: one time per distinct step, the axial strain of that
# step's series.csv row, increasing.
pvd = ET.parse(os.path.join(vtkdir, "states.pvd")).getroot()
check(pvd.get("type") == "Collection", "states.pvd is not a collection")
datasets = pvd.find("Collection").findall("DataSet")
times = sorted({float(d.get("timestep")) for d in datasets})
steps = sorted({s["step"] for s in states.values()})
check(len(times) == len(steps), f"{len(times)} times in states.pvd for {len(steps)} distinct state steps")
check(times == sorted(strain_at_step[s] for s in steps), "the collection's times are not the states' axial strains")
# tests/vtk_run.sh sets fields.every_strain = 0.01 to 3%: a state at each 1%.
check(all(t in states for t in ("0.0000", "0.0100", "0.0200")), f"every_strain states missing: {sorted(states)}")

d_min, d_max = case["specimen"]["diameter_min"], case["specimen"]["diameter_max"]
mu = case["contact"]["friction"]
by_file = {d.get("file"): d for d in datasets}
checked = 0
for d in datasets:
    if d.get("part") != "0":
        continue
    tag = d.get("file")[len("grains_"):-len(".vtp")]
    t = float(d.get("timestep"))
    header = open(os.path.join(vtkdir, d.get("file"))).read(400)
    check('byte_order="LittleEndian"' in header and 'header_type="UInt64"' in header, f"{tag}: header")

    # Grains: one point (and vertex) per grain shape, radii inside the
    # case's diameter range, values equal to the CSVs'.
    g = polydata(os.path.join(vtkdir, d.get("file")))
    shapes = table(os.path.join(fields, f"shapes_{tag}.csv"))
    grain_shapes = [s for s in shapes if s["grain"] == 1.0]
    check(g.GetNumberOfPoints() == len(grain_shapes) == summary["grains"], f"{tag}: grain points")
    check(g.GetNumberOfVerts() == g.GetNumberOfPoints(), f"{tag}: a vertex per grain")
    pd = g.GetPointData()
    radius = values(pd.GetArray("radius"))
    check(min(radius) >= d_min / 2 * (1 - 1e-12) and max(radius) <= d_max / 2 * (1 + 1e-12),
          f"{tag}: radii {min(radius)}..{max(radius)} outside [{d_min / 2}, {d_max / 2}]")
    # 400 diameters uniform over the range reach within 2% of each end.
    check(max(radius) - min(radius) > 0.96 * (d_max - d_min) / 2, f"{tag}: radii span too little of the range")
    check(sorted(radius) == sorted(s["r"] for s in grain_shapes), f"{tag}: radii are not the shapes'")
    body = values(pd.GetArray("body"))
    bodies = {int(r["body"]): r for r in table(os.path.join(fields, f"bodies_{tag}.csv"))}
    start = {int(r["body"]): r for r in table(os.path.join(fields, "bodies_start.csv"))}
    eff = {int(r["id"]): (r["value"] if r["valid"] else math.nan)
           for r in table(os.path.join(fields, f"effective_strain_{tag}.csv"))}
    vel, spin, rot, es = (values(pd.GetArray(n)) for n in ("velocity", "spin", "rotation", "effective_strain"))
    pts = [g.GetPoint(i) for i in range(g.GetNumberOfPoints())]
    for k in range(0, len(body), 37):  # a few grains
        b = int(body[k])
        bb = bodies[b]
        check(pts[k][0] == bb["x"] and pts[k][1] == bb["y"] and pts[k][2] == 0.0, f"{tag}: grain {b} position")
        check(vel[k] == (bb["vx"], bb["vy"], 0.0) and spin[k] == bb["omega"], f"{tag}: grain {b} velocity, spin")
        check(rot[k] == bb["angle"] - start[b]["angle"], f"{tag}: grain {b} rotation")
        check(es[k] == eff[b] or (math.isnan(es[k]) and math.isnan(eff[b])), f"{tag}: grain {b} effective strain")

    # Contacts: a line per row of the contacts file; I_m = |ft| / (mu fn),
    # 1 at the Coulomb limit for the sliding ones.
    c = polydata(os.path.join(vtkdir, f"contacts_{tag}.vtp"))
    rows = table(os.path.join(fields, f"contacts_{tag}.csv"))
    check(c.GetNumberOfLines() == len(rows) and c.GetNumberOfPoints() == 2 * len(rows), f"{tag}: contact lines")
    cd = c.GetCellData()
    fn, ft, im, sl = (values(cd.GetArray(n)) for n in ("fn", "ft", "mobilisation", "sliding"))
    mode, rolling = values(cd.GetArray("mode")), values(cd.GetArray("rolling"))
    for k, r in enumerate(rows):
        check(fn[k] == r["fn"] and ft[k] == r["ft"] and sl[k] == r["sliding"], f"{tag}: contact {k} forces")
        if r["fn"] > 0:
            check(close(im[k], abs(r["ft"]) / (mu * r["fn"])), f"{tag}: contact {k} I_m")
        if r["sliding"]:
            check(abs(im[k] - 1.0) < 1e-6, f"{tag}: sliding contact {k} has I_m = {im[k]}, not 1")
        check(0 <= mode[k] <= 4 and rolling[k] == (1 if mode[k] in (3, 4) else 0), f"{tag}: contact {k} mode")

    # Boundary: the membrane discs, the walls, and n - 2 bonds for two
    # chains of n discs together.
    bd = polydata(os.path.join(vtkdir, f"boundary_{tag}.vtp"))
    kind = values(bd.GetCellData().GetArray("kind"))
    membrane = len(shapes) - len(grain_shapes)
    walls = table(os.path.join(fields, f"walls_{tag}.csv"))
    check(kind.count(0) == membrane == bd.GetNumberOfVerts(), f"{tag}: membrane discs")
    check(kind.count(1) == len(walls), f"{tag}: walls")
    check(kind.count(2) == membrane - 2, f"{tag}: {kind.count(2)} bonds for {membrane} membrane discs")

    # Dissipation: the pixel map's sum is the state's pixel_sum in summary.json.
    if f"dissipation_{tag}.vti" in by_file:
        r = vtk.vtkXMLImageDataReader()
        r.SetFileName(os.path.join(vtkdir, f"dissipation_{tag}.vti"))
        r.Update()
        img = r.GetOutput()
        grid = summary["outputs"]["dissipation_grid"]
        check(img.GetNumberOfCells() == grid["nx"] * grid["ny"], f"{tag}: dissipation pixels")
        total = math.fsum(values(img.GetCellData().GetArray("dissipation")))
        check(close(total, states[tag]["dissipation"]["pixel_sum"], 1e-9), f"{tag}: dissipation sum")
    checked += 1

check(checked == len(times), f"{checked} states read for {len(times)} times")
for f in failures[:30]:
    print("FAIL:", f)
print(f"{checked} states, {len(datasets)} files read back with VTK {vtk.vtkVersion.GetVTKVersion()}: "
      f"{len(failures)} failures")
sys.exit(1 if failures else 0)
