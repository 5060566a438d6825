// The VTU/PVD reader against railweld's own writer (exact round trip), against
// files written by VTK 9's own XML writer (an independent implementation of
// the format) and against malformed or unsupported files.
#include "cases/output/vtu_writer.hpp"
#include "cases/pictures/vtu_reader.hpp"

#include "tests/pictures/synthetic_run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace rw::pictures {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) { return test::fresh_temp_dir("vtu_" + name); }

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::string error_of(const fs::path& p) {
  try {
    read_vtu(p);
  } catch (const VtuError& e) {
    return e.what();
  }
  return "";
}

// Two hexes sharing a face, with odd values that do not survive rounding.
struct TwoHexes {
  std::vector<double> x{0, 1, 1, 0, 0, 1, 1, 0, 2, 2, 2, 2}, y{0, 0, 1, 1, 0, 0, 1, 1, 0, 1, 0, 1},
      z{0, 0, 0, 0, 1, 1, 1, 1, 0, 0, 1, 1};
  std::vector<std::int32_t> hex{0, 1, 2, 3, 4, 5, 6, 7, 1, 8, 9, 2, 5, 10, 11, 6};
};

TEST(VtuReader, RoundTripsTheWriterExactly) {
  const fs::path d = temp_dir("roundtrip");
  TwoHexes m;
  m.x[3] = 1.0 / 3.0;
  m.z[11] = 1e-300;
  std::vector<double> u(36);
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = std::ldexp(1.0 + i / 7.0, -static_cast<int>(i));
  const std::vector<double> p{1.5e9, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -2.5};
  const std::vector<double> vm{8.123456789e8, 1e-12};
  const std::vector<std::int32_t> part{1, 3}, big{-2147483647 - 1, 2147483647};
  const output::VtuArray points[] = {{"displacement", 3, u, {}}, {"contact_pressure", 1, p, {}}};
  const output::VtuArray cells[] = {{"von_mises", 1, vm, {}}, {"part", 1, {}, part}, {"extremes", 1, {}, big}};
  output::write_vtu((d / "a.vtu").string(), {m.x, m.y, m.z, m.hex}, points, cells);

  const VtuMesh r = read_vtu(d / "a.vtu");
  EXPECT_EQ(r.x, m.x);
  EXPECT_EQ(r.y, m.y);
  EXPECT_EQ(r.z, m.z);
  EXPECT_EQ(r.hex, m.hex);
  ASSERT_NE(r.point_array("displacement"), nullptr);
  EXPECT_EQ(r.point_array("displacement")->components, 3);
  EXPECT_EQ(r.point_array("displacement")->values, u);
  EXPECT_EQ(r.point_array("contact_pressure")->values, p);
  EXPECT_EQ(r.cell_array("von_mises")->values, vm);
  EXPECT_EQ(r.cell_array("part")->type, "Int32");
  EXPECT_EQ(r.cell_array("part")->values, (std::vector<double>{1, 3}));
  EXPECT_EQ(r.cell_array("extremes")->values, (std::vector<double>{-2147483648.0, 2147483647.0}));
  EXPECT_EQ(r.cell_array("nothing"), nullptr);
}

// VTK's own writer: binary inline without compression, both header types,
// Float32 and Float64, plus ASCII. The script prints nothing; values are analytic.
void write_with_vtk(const fs::path& dir) {
  const std::string script = R"PY(
import sys, vtk
from vtk.util.numpy_support import numpy_to_vtk
import numpy as np
out = sys.argv[1]
g = vtk.vtkUnstructuredGrid()
pts = vtk.vtkPoints(); pts.SetDataTypeToDouble()
for k in range(2):
    for j in range(2):
        for i in range(3):
            pts.InsertNextPoint(0.1 * i, 0.2 * j + 0.01 * i, 0.3 * k)
g.SetPoints(pts)
def pid(i, j, k): return i + 3 * (j + 2 * k)
for i in range(2):
    ids = [pid(i,0,0), pid(i+1,0,0), pid(i+1,1,0), pid(i,1,0), pid(i,0,1), pid(i+1,0,1), pid(i+1,1,1), pid(i,1,1)]
    g.InsertNextCell(vtk.VTK_HEXAHEDRON, 8, ids)
n = g.GetNumberOfPoints()
d = numpy_to_vtk(np.array([[1e-4 * p, -2e-4 * p, 3e-4 * p] for p in range(n)], dtype=np.float64), deep=1)
d.SetName("displacement"); g.GetPointData().AddArray(d)
f = numpy_to_vtk(np.array([0.25 * p for p in range(n)], dtype=np.float32), deep=1)
f.SetName("contact_pressure"); g.GetPointData().AddArray(f)
c = numpy_to_vtk(np.array([7.5e8, 1.25e8], dtype=np.float32), deep=1)
c.SetName("von_mises"); g.GetCellData().AddArray(c)
q = numpy_to_vtk(np.array([0, 3], dtype=np.int32), deep=1)
q.SetName("part"); g.GetCellData().AddArray(q)
for name, header, mode in (("u32", 32, "binary"), ("u64", 64, "binary"), ("ascii", 64, "ascii")):
    w = vtk.vtkXMLUnstructuredGridWriter()
    w.SetFileName(out + "/vtk_" + name + ".vtu")
    w.SetInputData(g)
    w.SetCompressorTypeToNone()
    if mode == "ascii": w.SetDataModeToAscii()
    else: w.SetDataModeToBinary()
    w.SetHeaderTypeToUInt32() if header == 32 else w.SetHeaderTypeToUInt64()
    w.Write()
w = vtk.vtkXMLUnstructuredGridWriter()
w.SetFileName(out + "/vtk_zlib.vtu"); w.SetInputData(g); w.SetDataModeToBinary(); w.Write()
w = vtk.vtkXMLUnstructuredGridWriter()
w.SetFileName(out + "/vtk_appended.vtu"); w.SetInputData(g); w.SetCompressorTypeToNone(); w.SetDataModeToAppended(); w.Write()
)PY";
  write_text(dir / "write.py", script);
  const std::string cmd = "/usr/bin/python3 " + (dir / "write.py").string() + " " + dir.string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "VTK 9 for /usr/bin/python3 is needed (python3-vtk9)";
}

TEST(VtuReader, ReadsFilesWrittenByVtk) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  const fs::path d = temp_dir("vtk");
  write_with_vtk(d);
  for (const char* name : {"vtk_u32.vtu", "vtk_u64.vtu", "vtk_ascii.vtu"}) {
    SCOPED_TRACE(name);
    const VtuMesh m = read_vtu(d / name);
    ASSERT_EQ(m.point_count(), 12u);
    ASSERT_EQ(m.cell_count(), 2u);
    EXPECT_EQ(m.hex, (std::vector<std::int32_t>{0, 1, 4, 3, 6, 7, 10, 9, 1, 2, 5, 4, 7, 8, 11, 10}));
    for (std::size_t p = 0; p < 12; ++p) {
      const double i = static_cast<double>(p % 3), j = static_cast<double>((p / 3) % 2), k = static_cast<double>(p / 6);
      // ASCII keeps VTK's printed digits: compare to 1e-15 m there, exactly in binary.
      const double tol = std::string(name) == "vtk_ascii.vtu" ? 1e-15 : 0.0;
      EXPECT_NEAR(m.x[p], 0.1 * i, tol);
      EXPECT_NEAR(m.y[p], 0.2 * j + 0.01 * i, tol);
      EXPECT_NEAR(m.z[p], 0.3 * k, tol);
      EXPECT_NEAR(m.point_array("displacement")->values[3 * p + 2], 3e-4 * static_cast<double>(p), tol);
      EXPECT_EQ(m.point_array("contact_pressure")->values[p], 0.25 * static_cast<double>(p));  // exact in float
    }
    EXPECT_EQ(m.point_array("contact_pressure")->type, "Float32");
    EXPECT_EQ(m.cell_array("von_mises")->values, (std::vector<double>{7.5e8, 1.25e8}));
    EXPECT_EQ(m.cell_array("part")->values, (std::vector<double>{0, 3}));
  }
  EXPECT_NE(error_of(d / "vtk_zlib.vtu").find("compressed data (vtkZLibDataCompressor) is not supported"), std::string::npos)
      << error_of(d / "vtk_zlib.vtu");
  EXPECT_NE(error_of(d / "vtk_appended.vtu").find("format \"appended\""), std::string::npos)
      << error_of(d / "vtk_appended.vtu");
}

TEST(VtuReader, RefusesWhatIsNotItsSubset) {
  const fs::path d = temp_dir("bad");
  EXPECT_NE(error_of(d / "missing.vtu").find("missing.vtu: cannot read"), std::string::npos);
  write_text(d / "poly.vtu", "<?xml version=\"1.0\"?><VTKFile type=\"PolyData\"></VTKFile>");
  EXPECT_NE(error_of(d / "poly.vtu").find("type \"PolyData\" (expected UnstructuredGrid)"), std::string::npos);
  const std::string tet =
      "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">"
      "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1"
      "</DataArray></Points><Cells>"
      "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2 3 0 1 2 3</DataArray>"
      "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">4</DataArray>"
      "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">10</DataArray>"
      "</Cells></Piece></UnstructuredGrid></VTKFile>";
  write_text(d / "tet.vtu", tet);
  EXPECT_NE(error_of(d / "tet.vtu").find("cell 0 has VTK type 10 (only hexahedra"), std::string::npos)
      << error_of(d / "tet.vtu");
  std::string short_points = tet;
  short_points.replace(short_points.find("0 0 1</DataArray></Points>"), 5, "");
  write_text(d / "short.vtu", short_points);
  EXPECT_NE(error_of(d / "short.vtu").find("holds 9 values, expected 12"), std::string::npos) << error_of(d / "short.vtu");

  // A base64 payload whose header does not match the data.
  TwoHexes m;
  output::write_vtu((d / "good.vtu").string(), {m.x, m.y, m.z, m.hex}, {}, {});
  std::ifstream in(d / "good.vtu");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::size_t at = text.find("format=\"binary\">\n") + 17;
  text[at] = text[at] == 'A' ? 'B' : 'A';  // the first byte of the byte count
  write_text(d / "header.vtu", text);
  EXPECT_NE(error_of(d / "header.vtu").find("bytes"), std::string::npos) << error_of(d / "header.vtu");
}

TEST(PvdReader, ListsTimesAndResolvesFiles) {
  const fs::path d = temp_dir("pvd");
  write_text(d / "fields.pvd",
             "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\"><Collection>\n"
             "<DataSet timestep=\"0\" part=\"0\" file=\"fields/a.vtu\"/>\n"
             "<!-- a comment <DataSet timestep=\"9\" file=\"x\"/> -->\n"
             "<DataSet file='fields/b.vtu' timestep=\"1.5e-3\"/>\n</Collection></VTKFile>\n");
  const std::vector<PvdEntry> e = read_pvd(d / "fields.pvd");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].time_s, 0.0);
  EXPECT_EQ(e[1].time_s, 1.5e-3);
  EXPECT_EQ(e[1].file, d / "fields/b.vtu");
  write_text(d / "bad.pvd", "<VTKFile><Collection><DataSet timestep=\"soon\" file=\"a.vtu\"/></Collection></VTKFile>");
  try {
    read_pvd(d / "bad.pvd");
    FAIL() << "no error";
  } catch (const VtuError& ex) {
    EXPECT_NE(std::string(ex.what()).find("timestep \"soon\" is not a number"), std::string::npos) << ex.what();
  }
  write_text(d / "empty.pvd", "<VTKFile><Collection></Collection></VTKFile>");
  EXPECT_THROW(read_pvd(d / "empty.pvd"), VtuError);
}

}  // namespace
}  // namespace rw::pictures
