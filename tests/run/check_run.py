#!/usr/bin/python3
"""Independent check of a run folder: reads summary.json (json), history.csv (csv)
and the field VTUs (VTK's XML reader); recomputes P1, P2, the minimum, contact loss
and the force max from the CSV by the windows of cases/README.md "Definitions"
(written here again from the text, not from the C++), and compares.
usage: check_run.py RUN_DIR [--expect-status complete|failed] [--p1-above-static]
Exit 0 when everything agrees, 1 with a message otherwise."""
import csv, json, math, os, sys

def fail(msg):
    print("check_run.py: " + msg)
    sys.exit(1)

def close(a, b, what, rel=1e-9):
    if a is None or b is None:
        if a is not b: fail(f"{what}: summary {a} vs recomputed {b}")
        return
    if abs(a - b) > rel * max(1.0, abs(b)): fail(f"{what}: summary {a} vs recomputed {b}")

def main():
    run = sys.argv[1]
    args = sys.argv[2:]
    status = args[args.index("--expect-status") + 1] if "--expect-status" in args else "complete"
    s = json.load(open(os.path.join(run, "summary.json")))
    if s["format"] != "railweld-summary-1": fail("format " + s["format"])
    if s["status"] != status: fail(f"status {s['status']}, expected {status}")
    rows = list(csv.DictReader(open(os.path.join(run, "history.csv"))))
    x = [float(r["x_m"]) for r in rows]
    fz = [float(r["Fz_N"]) for r in rows]
    if any(math.isnan(v) for v in fz): fail("NaN in Fz_N")
    c = s["case"]
    V = c["run"]["speed_kmh"] / 3.6
    lam = c["weld"]["short_wavelength_m"]
    L = c["weld"]["long_wavelength_m"]
    shape = c["weld"]["shape"]
    if shape == "standard":
        xa, xb = ((-L / 2, L / 2) if c["weld"]["long_wave_depth_mm"] != 0 else (-lam / 2, lam / 2))
    elif shape == "none":
        w = c["weld"]["band_width_m"]; xa, xb = -w / 2, w / 2
    else:
        return print("check_run.py: CSV weld, windows not rechecked")
    x_s, x_end = c["run"]["start_x_m"], c["run"]["end_x_m"]
    first = x_s + 0.2
    # landing
    xe = xb
    for i in range(len(x)):
        if xa <= x[i] <= xb + V * 1e-3 and fz[i] <= 0:
            xe = next((x[j] for j in range(i + 1, len(x)) if fz[j] > 0), xb)
            xe = max(xe, xb)
            break
    p1_end = min(xe + V * 1e-3, x_end)
    p2_end = min(xe + V * 10e-3, x_end)
    T = V * 2e-3
    force = [(x[i], fz[i]) for i in range(len(x)) if first <= x[i] <= x_end]
    during = [(x[i], fz[i]) for i in range(len(x)) if max(first, xa) <= x[i] <= p1_end]
    p2 = []
    for i in range(len(x)):
        if p1_end < x[i] <= p2_end:
            near = [fz[j] for j in range(len(x)) if abs(x[j] - x[i]) <= T / 2]
            p2.append((x[i], sum(near) / len(near)))
    def peak(lst, key):
        if not lst: return (None, None)
        best = lst[0]
        for v in lst[1:]:
            if key(v[1], best[1]): best = v
        return best
    gt = lambda a, b: a > b
    lt = lambda a, b: a < b
    p1x, p1 = peak(during, gt)
    p2x, p2v = peak(p2, gt)
    mnx, mn = peak(force, lt)
    mxx, mx = peak(force, gt)
    k = 1e-3
    close(s["P1_kN"], None if p1 is None else p1 * k, "P1_kN")
    close(s["P1_x_m"], p1x, "P1_x_m")
    close(s["P2_kN"], None if p2v is None else p2v * k, "P2_kN")
    close(s["P2_x_m"], p2x, "P2_x_m")
    close(s["force"]["min_kN"], None if mn is None else mn * k, "force.min_kN")
    close(s["force"]["min_x_m"], mnx, "force.min_x_m")
    close(s["force"]["max_kN"], None if mx is None else mx * k, "force.max_kN")
    lost = any(f <= 0 for _, f in force)
    if s["contact_loss"]["lost"] != lost: fail("contact_loss.lost")
    if "--p1-above-static" in args:
        if s["P1_kN"] is None or not s["P1_kN"] > s["static_wheel_load_kN"]:
            fail(f"P1 {s['P1_kN']} kN not above the static load {s['static_wheel_load_kN']} kN")
    # VTU read back by VTK
    pvd = os.path.join(run, "fields.pvd")
    if os.path.exists(pvd):
        import xml.etree.ElementTree as ET
        import vtk
        from vtk.util.numpy_support import vtk_to_numpy
        sets = ET.parse(pvd).getroot().iter("DataSet")
        n = 0
        for d in sets:
            r = vtk.vtkXMLUnstructuredGridReader()
            r.SetFileName(os.path.join(run, d.get("file")))
            r.Update()
            g = r.GetOutput()
            if g.GetNumberOfCells() != s["run"]["elements"]: fail("VTU cells != summary elements")
            if g.GetNumberOfPoints() != s["run"]["nodes"]: fail("VTU points != summary nodes")
            for name in ("displacement", "velocity", "contact_pressure"):
                a = g.GetPointData().GetArray(name)
                if a is None: fail(f"VTU lacks point array {name}")
                if not math.isfinite(float(vtk_to_numpy(a).sum())): fail(f"non-finite {name}")
            for name in ("von_mises", "plastic_strain", "part", "material"):
                if g.GetCellData().GetArray(name) is None: fail(f"VTU lacks cell array {name}")
            n += 1
        if n == 0 and status == "complete": fail("fields.pvd lists no field")
    print(f"check_run.py: {run}: {len(rows)} rows agree with the summary (P1 {s['P1_kN']} kN, P2 {s['P2_kN']} kN, min {s['force']['min_kN']} kN)")

main()
