// Reader for the VTK XML files railweld writes (cases/output/vtu_writer.hpp):
// an UnstructuredGrid of hexahedra with named point and cell arrays, and the
// ParaView collection (.pvd) that lists them with their times.
//
// Supported subset (anything else is refused with a message naming the file
// and what was found): one <Piece>; byte_order LittleEndian; header_type
// UInt32 or UInt64; no compressor; DataArray format "binary" (inline base64,
// header and data encoded together or separately, as VTK does) or "ascii";
// types Float32, Float64, Int8/16/32/64, UInt8/16/32/64; every cell a
// hexahedron (type 12, offsets 8, 16, ...). <FieldData> is skipped.
// "appended" data, compressed files and other cell types are not supported.
//
// Values of every array are returned as double (exact for Float32 and for
// integers below 2^53). Outputs are owned.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace rw::pictures {

struct VtuError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct VtuDataArray {
  std::string name;
  std::string type;         // "Float64", "Int32", ... as in the file
  int components = 1;
  std::vector<double> values;  // count * components, tuple-major
};

struct VtuMesh {
  std::vector<double> x, y, z;    // [n] point coordinates
  std::vector<std::int32_t> hex;  // [8e] VTK_HEXAHEDRON node order
  std::vector<VtuDataArray> point_data, cell_data;

  std::size_t point_count() const { return x.size(); }
  std::size_t cell_count() const { return hex.size() / 8; }
  // nullptr when absent.
  const VtuDataArray* point_array(const std::string& name) const;
  const VtuDataArray* cell_array(const std::string& name) const;
};

// Throws VtuError naming the file for unreadable files, malformed XML or base64,
// arrays of the wrong length, or anything outside the subset above.
VtuMesh read_vtu(const std::filesystem::path& file);

struct PvdEntry {
  double time_s = 0;
  std::filesystem::path file;  // resolved against the .pvd's folder
};

// The <DataSet> entries in file order; throws VtuError for a missing file,
// a DataSet without timestep or file, a non-numeric timestep, or no DataSet.
std::vector<PvdEntry> read_pvd(const std::filesystem::path& file);

}  // namespace rw::pictures
