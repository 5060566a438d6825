#include "cases/pictures/vtu_reader.hpp"

#include "cases/config/text_file.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstring>
#include <map>
#include <optional>
#include <string_view>

namespace rw::pictures {

namespace {

// One XML tag: <name a="v" ...>, </name> or <name .../>. Comments, the
// declaration and processing instructions are skipped by the scanner.
struct Tag {
  std::string name;
  std::map<std::string, std::string, std::less<>> attributes;
  bool closing = false, self_closing = false;
  std::size_t end = 0;  // offset just after '>'
};

class XmlScanner {
 public:
  XmlScanner(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {}

  // The next tag at or after pos_, or nullopt at the end of the text.
  std::optional<Tag> next() {
    for (;;) {
      const std::size_t lt = text_.find('<', pos_);
      if (lt == std::string_view::npos) return std::nullopt;
      if (text_.compare(lt, 4, "<!--") == 0) {
        pos_ = find_or_fail("-->", lt) + 3;
        continue;
      }
      if (text_.compare(lt, 2, "<?") == 0 || text_.compare(lt, 2, "<!") == 0) {
        pos_ = find_or_fail(">", lt) + 1;
        continue;
      }
      return parse_tag(lt);
    }
  }
  std::size_t position() const { return pos_; }
  void seek(std::size_t p) { pos_ = p; }
  std::string_view text() const { return text_; }
  [[noreturn]] void fail(const std::string& what) const { throw VtuError(file_ + ": " + what); }

 private:
  std::string_view text_;
  std::string file_;
  std::size_t pos_ = 0;

  std::size_t find_or_fail(std::string_view s, std::size_t from) const {
    const std::size_t at = text_.find(s, from);
    if (at == std::string_view::npos) fail("unterminated XML markup at byte " + std::to_string(from));
    return at;
  }

  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

  Tag parse_tag(std::size_t lt) {
    Tag t;
    std::size_t i = lt + 1;
    if (i < text_.size() && text_[i] == '/') {
      t.closing = true;
      ++i;
    }
    const std::size_t name_begin = i;
    while (i < text_.size() && !is_space(text_[i]) && text_[i] != '>' && text_[i] != '/') ++i;
    t.name = std::string(text_.substr(name_begin, i - name_begin));
    if (t.name.empty()) fail("malformed XML tag at byte " + std::to_string(lt));
    for (;;) {
      while (i < text_.size() && is_space(text_[i])) ++i;
      if (i >= text_.size()) fail("unterminated tag <" + t.name + ">");
      if (text_[i] == '>') break;
      if (text_[i] == '/' && i + 1 < text_.size() && text_[i + 1] == '>') {
        t.self_closing = true;
        ++i;
        break;
      }
      const std::size_t key_begin = i;
      while (i < text_.size() && text_[i] != '=' && !is_space(text_[i]) && text_[i] != '>') ++i;
      const std::string key(text_.substr(key_begin, i - key_begin));
      while (i < text_.size() && is_space(text_[i])) ++i;
      if (i >= text_.size() || text_[i] != '=') fail("attribute " + key + " of <" + t.name + "> has no value");
      ++i;
      while (i < text_.size() && is_space(text_[i])) ++i;
      if (i >= text_.size() || (text_[i] != '"' && text_[i] != '\''))
        fail("attribute " + key + " of <" + t.name + "> is not quoted");
      const char quote = text_[i++];
      const std::size_t close = text_.find(quote, i);
      if (close == std::string_view::npos) fail("unterminated attribute " + key + " of <" + t.name + ">");
      t.attributes[key] = std::string(text_.substr(i, close - i));
      i = close + 1;
    }
    t.end = i + 1;
    pos_ = t.end;
    return t;
  }
};

std::string attribute(const XmlScanner& xml, const Tag& t, const char* key) {
  const auto it = t.attributes.find(key);
  if (it == t.attributes.end()) xml.fail("<" + t.name + "> has no " + key + " attribute");
  return it->second;
}

std::string attribute_or(const Tag& t, const char* key, std::string fallback) {
  const auto it = t.attributes.find(key);
  return it == t.attributes.end() ? fallback : it->second;
}

long long parse_integer(const XmlScanner& xml, const std::string& s, const std::string& what) {
  long long v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || v < 0)
    xml.fail(what + " \"" + s + "\" is not a count (expected a non-negative integer)");
  return v;
}

// Base64 (RFC 4648) decoded group by group, so that several padded blocks in
// a row (VTK encodes the header and the data separately) decode as one stream.
std::vector<unsigned char> decode_base64(const XmlScanner& xml, std::string_view s, const std::string& what) {
  static const auto table = [] {
    std::array<signed char, 256> t{};
    t.fill(-1);
    const char* a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (int i = 0; i < 64; ++i) t[static_cast<unsigned char>(a[i])] = static_cast<signed char>(i);
    return t;
  }();
  std::vector<unsigned char> out;
  out.reserve(s.size() / 4 * 3);
  int group[4];
  int n = 0, pad = 0;
  for (char c : s) {
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
    if (c == '=') {
      if (n < 2) xml.fail(what + ": misplaced '=' in base64 data");
      group[n++] = 0;
      ++pad;
    } else {
      const int v = table[static_cast<unsigned char>(c)];
      if (v < 0 || pad > 0) xml.fail(what + ": invalid base64 character '" + std::string(1, c) + "'");
      group[n++] = v;
    }
    if (n == 4) {
      const unsigned w = (group[0] << 18) | (group[1] << 12) | (group[2] << 6) | group[3];
      out.push_back(static_cast<unsigned char>(w >> 16));
      if (pad < 2) out.push_back(static_cast<unsigned char>(w >> 8));
      if (pad < 1) out.push_back(static_cast<unsigned char>(w));
      n = pad = 0;
    }
  }
  if (n != 0) xml.fail(what + ": base64 data length is not a multiple of 4");
  return out;
}

struct TypeInfo {
  int size;
  bool is_float, is_signed;
};

std::optional<TypeInfo> type_info(std::string_view t) {
  static const std::map<std::string, TypeInfo, std::less<>> types{
      {"Float32", {4, true, true}}, {"Float64", {8, true, true}}, {"Int8", {1, false, true}},
      {"Int16", {2, false, true}},  {"Int32", {4, false, true}},  {"Int64", {8, false, true}},
      {"UInt8", {1, false, false}}, {"UInt16", {2, false, false}}, {"UInt32", {4, false, false}},
      {"UInt64", {8, false, false}}};
  const auto it = types.find(t);
  if (it == types.end()) return std::nullopt;
  return it->second;
}

// One little-endian value of the type at p (the file is little-endian, so is this machine).
double load_value(const unsigned char* p, const TypeInfo& t) {
  if (t.is_float) {
    if (t.size == 4) {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    double d;
    std::memcpy(&d, p, 8);
    return d;
  }
  std::uint64_t u = 0;
  std::memcpy(&u, p, static_cast<std::size_t>(t.size));
  if (t.is_signed && t.size < 8 && (u >> (8 * t.size - 1)) & 1) u |= ~std::uint64_t{0} << (8 * t.size);
  return t.is_signed ? static_cast<double>(static_cast<std::int64_t>(u)) : static_cast<double>(u);
}

struct FileFormat {
  int header_bytes = 8;
};

// Reads the DataArray whose start tag is `t` (the scanner is just after it)
// with `count` tuples, and leaves the scanner after </DataArray>.
VtuDataArray read_data_array(XmlScanner& xml, const Tag& t, std::size_t count, const FileFormat& fmt) {
  VtuDataArray a;
  a.name = attribute_or(t, "Name", "");
  a.type = attribute(xml, t, "type");
  const std::string what = "DataArray \"" + a.name + "\"";
  const std::optional<TypeInfo> info = type_info(a.type);
  if (!info) xml.fail(what + " has type " + a.type + " (expected Float32, Float64 or an integer type)");
  a.components = static_cast<int>(parse_integer(xml, attribute_or(t, "NumberOfComponents", "1"),
                                                what + " NumberOfComponents"));
  if (a.components < 1) xml.fail(what + " has 0 components");
  const std::string format = attribute(xml, t, "format");
  const std::size_t n = count * static_cast<std::size_t>(a.components);
  if (t.self_closing) {
    if (n != 0) xml.fail(what + " is empty, expected " + std::to_string(n) + " values");
    return a;
  }
  const std::size_t begin = xml.position();
  const std::size_t close = xml.text().find("</DataArray>", begin);
  if (close == std::string_view::npos) xml.fail(what + " has no </DataArray>");
  // VTK puts <InformationKey> elements (e.g. L2_NORM_RANGE of the points) before the data: drop them.
  std::string stripped;
  std::string_view body = xml.text().substr(begin, close - begin);
  if (body.find('<') != std::string_view::npos) {
    stripped = std::string(body);
    for (std::size_t at; (at = stripped.find("<InformationKey")) != std::string::npos;) {
      const std::size_t gt = stripped.find('>', at);
      if (gt == std::string::npos) xml.fail(what + ": unterminated <InformationKey>");
      std::size_t end = gt + 1;
      if (stripped[gt - 1] != '/') {
        end = stripped.find("</InformationKey>", gt);
        if (end == std::string::npos) xml.fail(what + ": <InformationKey> is not closed");
        end += std::strlen("</InformationKey>");
      }
      stripped.erase(at, end - at);
    }
    if (stripped.find('<') != std::string::npos) xml.fail(what + ": unexpected markup inside the data");
    body = stripped;
  }
  a.values.reserve(n);
  if (format == "binary") {
    const std::vector<unsigned char> bytes = decode_base64(xml, body, what);
    if (bytes.size() < static_cast<std::size_t>(fmt.header_bytes)) xml.fail(what + " has no binary header");
    std::uint64_t declared = 0;
    std::memcpy(&declared, bytes.data(), static_cast<std::size_t>(fmt.header_bytes));
    const std::size_t expected = n * static_cast<std::size_t>(info->size);
    if (declared != expected || bytes.size() - static_cast<std::size_t>(fmt.header_bytes) != expected)
      xml.fail(what + " holds " + std::to_string(declared) + " bytes (" +
               std::to_string(bytes.size() - static_cast<std::size_t>(fmt.header_bytes)) + " decoded), expected " +
               std::to_string(n) + " values of " + a.type + " = " + std::to_string(expected) + " bytes");
    for (std::size_t i = 0; i < n; ++i)
      a.values.push_back(load_value(bytes.data() + fmt.header_bytes + i * static_cast<std::size_t>(info->size), *info));
  } else if (format == "ascii") {
    const char* p = body.data();
    const char* end = body.data() + body.size();
    while (true) {
      while (p < end && (*p == ' ' || *p == '\n' || *p == '\r' || *p == '\t')) ++p;
      if (p == end) break;
      double v = 0;
      const auto [next, ec] = std::from_chars(p, end, v);
      if (ec != std::errc()) xml.fail(what + ": \"" + std::string(p, std::min<std::size_t>(12, end - p)) + "\" is not a number");
      a.values.push_back(v);
      p = next;
    }
    if (a.values.size() != n)
      xml.fail(what + " holds " + std::to_string(a.values.size()) + " values, expected " + std::to_string(n));
  } else {
    xml.fail(what + " has format \"" + format + "\" (supported: binary inline, ascii; not appended)");
  }
  xml.seek(close + std::strlen("</DataArray>"));
  return a;
}

// Reads the DataArrays up to </section>.
std::vector<VtuDataArray> read_section(XmlScanner& xml, const std::string& section, std::size_t count,
                                       const FileFormat& fmt) {
  std::vector<VtuDataArray> out;
  while (std::optional<Tag> t = xml.next()) {
    if (t->closing && t->name == section) return out;
    if (t->name == "DataArray" && !t->closing) {
      out.push_back(read_data_array(xml, *t, count, fmt));
    } else if (!(t->name == "InformationKey" || t->name == "Information")) {
      xml.fail("unexpected <" + std::string(t->closing ? "/" : "") + t->name + "> in <" + section + ">");
    }
  }
  xml.fail("<" + section + "> is not closed");
}

void skip_to_close(XmlScanner& xml, const std::string& name) {
  while (std::optional<Tag> t = xml.next())
    if (t->closing && t->name == name) return;
  xml.fail("<" + name + "> is not closed");
}

const VtuDataArray& find_array(const XmlScanner& xml, const std::vector<VtuDataArray>& list, const char* name,
                               const char* where) {
  for (const VtuDataArray& a : list)
    if (a.name == name) return a;
  xml.fail(std::string(where) + " has no DataArray \"" + name + "\"");
}

std::string read_file(const std::filesystem::path& file) {
  std::string text, why;
  if (!read_text_file(file, text, why)) throw VtuError(file.string() + ": cannot read (" + why + ")");
  return text;
}

}  // namespace

const VtuDataArray* VtuMesh::point_array(const std::string& name) const {
  for (const VtuDataArray& a : point_data)
    if (a.name == name) return &a;
  return nullptr;
}

const VtuDataArray* VtuMesh::cell_array(const std::string& name) const {
  for (const VtuDataArray& a : cell_data)
    if (a.name == name) return &a;
  return nullptr;
}

VtuMesh read_vtu(const std::filesystem::path& file) {
  const std::string text = read_file(file);
  XmlScanner xml(text, file.string());
  std::optional<Tag> t = xml.next();
  if (!t || t->name != "VTKFile") xml.fail("not a VTK XML file (no <VTKFile>)");
  if (attribute_or(*t, "type", "") != "UnstructuredGrid")
    xml.fail("VTKFile type \"" + attribute_or(*t, "type", "") + "\" (expected UnstructuredGrid)");
  if (attribute_or(*t, "byte_order", "LittleEndian") != "LittleEndian")
    xml.fail("byte_order " + attribute_or(*t, "byte_order", "") + " (expected LittleEndian)");
  if (t->attributes.count("compressor")) xml.fail("compressed data (" + attribute_or(*t, "compressor", "") + ") is not supported");
  FileFormat fmt;
  const std::string header = attribute_or(*t, "header_type", "UInt32");
  if (header == "UInt32") fmt.header_bytes = 4;
  else if (header == "UInt64") fmt.header_bytes = 8;
  else xml.fail("header_type " + header + " (expected UInt32 or UInt64)");

  VtuMesh m;
  std::size_t points = 0, cells = 0;
  bool piece = false, have_points = false, have_cells = false;
  std::vector<VtuDataArray> cell_arrays;
  while ((t = xml.next())) {
    if (t->closing) continue;
    if (t->name == "UnstructuredGrid") continue;
    if (t->name == "FieldData") {
      if (!t->self_closing) skip_to_close(xml, "FieldData");
    } else if (t->name == "Piece") {
      if (piece) xml.fail("more than one <Piece> (expected one)");
      piece = true;
      points = static_cast<std::size_t>(parse_integer(xml, attribute(xml, *t, "NumberOfPoints"), "NumberOfPoints"));
      cells = static_cast<std::size_t>(parse_integer(xml, attribute(xml, *t, "NumberOfCells"), "NumberOfCells"));
    } else if (!piece) {
      xml.fail("<" + t->name + "> outside <Piece>");
    } else if (t->name == "PointData" || t->name == "CellData") {
      if (t->self_closing) continue;
      auto arrays = read_section(xml, t->name, t->name == "PointData" ? points : cells, fmt);
      (t->name == "PointData" ? m.point_data : m.cell_data) = std::move(arrays);
    } else if (t->name == "Points") {
      const std::vector<VtuDataArray> p = read_section(xml, "Points", points, fmt);
      if (p.size() != 1 || p[0].components != 3) xml.fail("<Points> must hold one DataArray of 3 components");
      m.x.resize(points);
      m.y.resize(points);
      m.z.resize(points);
      for (std::size_t i = 0; i < points; ++i) {
        m.x[i] = p[0].values[3 * i];
        m.y[i] = p[0].values[3 * i + 1];
        m.z[i] = p[0].values[3 * i + 2];
      }
      have_points = true;
    } else if (t->name == "Cells") {
      // Read with the cell count for offsets/types; connectivity's length is checked below.
      while (std::optional<Tag> a = xml.next()) {
        if (a->closing && a->name == "Cells") break;
        if (a->name != "DataArray" || a->closing) xml.fail("unexpected <" + a->name + "> in <Cells>");
        const std::string name = attribute_or(*a, "Name", "");
        cell_arrays.push_back(read_data_array(xml, *a, name == "connectivity" ? 8 * cells : cells, fmt));
      }
      have_cells = true;
    } else {
      xml.fail("unexpected <" + t->name + "> in <Piece>");
    }
  }
  if (!piece) xml.fail("no <Piece>");
  if (!have_points) xml.fail("no <Points>");
  if (!have_cells) xml.fail("no <Cells>");
  const VtuDataArray& conn = find_array(xml, cell_arrays, "connectivity", "<Cells>");
  const VtuDataArray& offsets = find_array(xml, cell_arrays, "offsets", "<Cells>");
  const VtuDataArray& types = find_array(xml, cell_arrays, "types", "<Cells>");
  for (std::size_t c = 0; c < cells; ++c) {
    if (types.values[c] != 12)
      xml.fail("cell " + std::to_string(c) + " has VTK type " + std::to_string(static_cast<long long>(types.values[c])) +
               " (only hexahedra, type 12, are supported)");
    if (offsets.values[c] != static_cast<double>(8 * (c + 1)))
      xml.fail("cell " + std::to_string(c) + " offset is " + std::to_string(static_cast<long long>(offsets.values[c])) +
               ", expected " + std::to_string(8 * (c + 1)) + " (8 nodes per hexahedron)");
  }
  m.hex.resize(8 * cells);
  for (std::size_t i = 0; i < m.hex.size(); ++i) {
    const double v = conn.values[i];
    if (!(v >= 0 && v < static_cast<double>(points)))
      xml.fail("cell " + std::to_string(i / 8) + " refers to point " + std::to_string(static_cast<long long>(v)) +
               " (the file has " + std::to_string(points) + " points)");
    m.hex[i] = static_cast<std::int32_t>(v);
  }
  return m;
}

std::vector<PvdEntry> read_pvd(const std::filesystem::path& file) {
  const std::string text = read_file(file);
  XmlScanner xml(text, file.string());
  std::vector<PvdEntry> out;
  while (std::optional<Tag> t = xml.next()) {
    if (t->closing || t->name != "DataSet") continue;
    PvdEntry e;
    const std::string ts = attribute(xml, *t, "timestep");
    const auto [end, ec] = std::from_chars(ts.data(), ts.data() + ts.size(), e.time_s);
    if (ts.empty() || ec != std::errc() || end != ts.data() + ts.size())
      xml.fail("DataSet timestep \"" + ts + "\" is not a number");
    e.file = file.parent_path() / attribute(xml, *t, "file");
    out.push_back(std::move(e));
  }
  if (out.empty()) xml.fail("no <DataSet> entries (expected one per field output)");
  return out;
}

}  // namespace rw::pictures
