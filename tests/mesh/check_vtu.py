#!/usr/bin/python3
"""Reads DIR/mesh.vtu with VTK's own XML reader and compares with DIR/expected.txt:
node and cell counts, all cells hexahedra, elements per part, the hub-bore set, and
a positive volume for every cell (VTK's vtkMeshQuality, independent of rw_mesh).
Parses DIR/mesh.json with Python's json module: counts and the part map agree with
the VTU, masses are volumes times densities, and the VTK cell volumes of each part
sum to the volume the JSON reports: the exact trilinear volume (2x2x2 Gauss
quadrature of det J, exact for the hexahedron's cubic det J), computed here with
numpy from the points VTK read, within 1e-7 (the digits the JSON and VTU files carry); Verdict's volume only gives the sign,
it is 8 x the centre Jacobian, exact for parallelepipeds only (the revolved and
transition cells of the wheel differ from it by ~5e-4)."""
import json
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

d = sys.argv[1]
nodes, cells, *per_part, bore = map(int, open(d + "/expected.txt").read().split())
r = vtk.vtkXMLUnstructuredGridReader()
r.SetFileName(d + "/mesh.vtu")
r.Update()
g = r.GetOutput()
assert g.GetNumberOfPoints() == nodes, (g.GetNumberOfPoints(), nodes)
assert g.GetNumberOfCells() == cells, (g.GetNumberOfCells(), cells)
types = vtk_to_numpy(g.GetCellTypesArray())
assert (types == vtk.VTK_HEXAHEDRON).all()
part = vtk_to_numpy(g.GetCellData().GetArray("part"))
assert [int((part == k).sum()) for k in range(len(per_part))] == per_part
assert int(vtk_to_numpy(g.GetPointData().GetArray("set_hub_bore")).sum()) == bore
q = vtk.vtkMeshQuality()
q.SetInputData(g)
q.SetHexQualityMeasureToVolume()
q.Update()
vol = vtk_to_numpy(q.GetOutput().GetCellData().GetArray("Quality"))
assert (vol > 0).all(), "cells with non-positive volume: %d" % int((vol <= 0).sum())
pts = vtk_to_numpy(g.GetPoints().GetData()).astype(float)
conn = vtk_to_numpy(g.GetCells().GetConnectivityArray()).reshape(-1, 8)
X = pts[conn]  # (cells, 8, 3), VTK hexahedron order
ref = np.array([[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1], [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]], float)
exact = np.zeros(len(X))
g1 = 1 / np.sqrt(3)
for gp in np.array(np.meshgrid([-g1, g1], [-g1, g1], [-g1, g1])).reshape(3, -1).T:
    # dN_a/dxi_k for the 8 trilinear shape functions at the Gauss point.
    dn = np.empty((8, 3))
    for k in range(3):
        f = ref[:, k] / 8
        for m in range(3):
            if m != k:
                f = f * (1 + ref[:, m] * gp[m])
        dn[:, k] = f
    jac = np.einsum("cai,ak->cik", X, dn)  # (cells, xyz, xi)
    exact += np.linalg.det(jac)
summary = json.load(open(d + "/mesh.json"))
assert summary["nodes"] == nodes and summary["elements"] == cells
assert summary["parts"] == {"rail": 0, "wheel": 1, "slab": 2, "weld": 3}
for name, pid in summary["parts"].items():
    assert summary["elements_per_part"][name] == int((part == pid).sum())
    v = float(exact[part == pid].sum())
    assert abs(v - summary["volume_m3"][name]) <= 1e-7 * v, (name, v, summary["volume_m3"][name])
density = {"rail": 7850, "wheel": 7850, "slab": 2500, "weld": 7850}
for name, rho in density.items():
    assert abs(summary["mass_kg"][name] - rho * summary["volume_m3"][name]) <= 1e-6 * summary["mass_kg"][name]
assert 0 < summary["smallest_element_size_m"] <= summary["quality"]["min_edge_m"]
print("VTU read by VTK %s: %d points, %d hexahedra, min cell volume %.3g m3" % (vtk.vtkVersion.GetVTKVersion(), nodes, cells, vol.min()))
