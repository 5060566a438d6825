#include "cases/config/csv_inputs.hpp"

#include "cases/config/message_line.hpp"
#include "cases/config/schema.hpp"
#include "cases/config/text_file.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <sstream>
#include <optional>
#include <string_view>

namespace rw {

namespace {

constexpr std::size_t kMaxErrorsPerFile = 10;

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

std::optional<double> parse_number(std::string_view field) {
  field = trim(field);
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
  if (field.empty() || ec != std::errc() || end != field.data() + field.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

struct Row {
  int line;
  std::array<double, 2> v;
};

// Parses two-column numeric rows; `columns` names them for the messages ("x_m, z_mm").
CsvReadResult read_two_columns(std::string_view content, const std::string& display, const std::string& key,
                               const std::string& columns, std::vector<Row>& rows) {
  CsvReadResult r;
  r.opened = true;
  std::istringstream in{std::string(content)};
  std::string text;
  bool header_allowed = true;
  for (int line = 1; std::getline(in, text); ++line) {
    const std::string_view s = trim(text);
    if (s.empty() || s.front() == '#') continue;
    std::vector<std::string_view> fields;
    for (std::size_t start = 0;;) {
      const std::size_t comma = s.find(',', start);
      fields.push_back(s.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    const bool was_header_allowed = header_allowed;
    header_allowed = false;
    if (was_header_allowed && !parse_number(fields[0])) continue;  // a header line
    std::optional<double> a, b;
    if (fields.size() == 2) a = parse_number(fields[0]), b = parse_number(fields[1]);
    if (!a || !b) {
      if (r.errors.size() < kMaxErrorsPerFile)
        r.errors.push_back(message_line(display + ":" + std::to_string(line) + ": " + key + ": cannot read \"" +
                                        std::string(s) + "\" (expected 2 comma-separated numbers: " + columns + ")"));
      continue;
    }
    rows.push_back({line, {*a, *b}});
  }
  return r;
}

std::string at(const std::string& display, int line, const std::string& key) {
  return display + ":" + std::to_string(line) + ": " + key + ": ";
}

}  // namespace

CsvReadResult parse_profile_csv(std::string_view text, const std::string& display, const std::string& key,
                                std::vector<ProfilePoint>& points) {
  std::vector<Row> rows;
  CsvReadResult r = read_two_columns(text, display, key, "y_m, z_m", rows);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& q = rows[i];
    if (std::abs(q.v[0]) > 1 || std::abs(q.v[1]) > 1)
      r.errors.push_back(at(display, q.line, key) + "a coordinate of " +
                         shortest_number(std::abs(q.v[0]) > 1 ? q.v[0] : q.v[1]) +
                         " m is larger than the wheel or rail (expected metres, not millimetres: |y|, |z| <= 1)");
    else if (i > 0 && q.v == rows[i - 1].v)
      r.errors.push_back(at(display, q.line, key) + "the same point as line " + std::to_string(rows[i - 1].line) +
                         " (expected distinct consecutive points)");
  }
  if (r.errors.empty() && rows.size() < 3)
    r.errors.push_back(display + ": " + key + ": " + std::to_string(rows.size()) +
                       " points (expected at least 3 (y_m, z_m) points)");
  if (r.errors.empty())
    for (const Row& q : rows) points.push_back({q.v[0], q.v[1]});
  return r;
}

CsvReadResult parse_weld_csv(std::string_view text, const std::string& display, const std::string& key,
                             std::vector<WeldPoint>& points) {
  constexpr double kMaxDepthMm = 5.0;   // as weld.short_wave_depth_mm
  constexpr double kEndToleranceMm = 0.01;  // the profile must meet the straight rail without a step
  std::vector<Row> rows;
  CsvReadResult r = read_two_columns(text, display, key, "x_m, z_mm", rows);
  bool all_zero = true;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& q = rows[i];
    all_zero = all_zero && q.v[1] == 0;
    if (i > 0 && !(q.v[0] > rows[i - 1].v[0]))
      r.errors.push_back(at(display, q.line, key) + "x = " + shortest_number(q.v[0]) +
                         " m does not increase after x = " + shortest_number(rows[i - 1].v[0]) + " m on line " +
                         std::to_string(rows[i - 1].line) + " (expected strictly increasing x)");
    if (std::abs(q.v[1]) > kMaxDepthMm)
      r.errors.push_back(at(display, q.line, key) + "z = " + shortest_number(q.v[1]) +
                         " mm is out of range (expected |z| <= 5 mm; z is in millimetres)");
  }
  if (r.errors.empty() && rows.size() < 3)
    r.errors.push_back(display + ": " + key + ": " + std::to_string(rows.size()) +
                       " points (expected at least 3 (x_m, z_mm) points)");
  if (r.errors.empty() && all_zero)
    r.errors.push_back(display + ": " + key + ": every z is 0 (expected a profile that is not flat; for a straight "
                       "rail use weld.shape = \"none\")");
  if (r.errors.empty())
    for (const Row* q : {&rows.front(), &rows.back()})
      if (std::abs(q->v[1]) > kEndToleranceMm)
        r.errors.push_back(at(display, q->line, key) + "the profile ends at z = " + shortest_number(q->v[1]) +
                           " mm (expected |z| <= 0.01 mm at the first and last points: it must meet the straight "
                           "rail without a step)");
  if (r.errors.empty())
    for (const Row& q : rows) points.push_back({q.v[0], q.v[1]});
  return r;
}

namespace {

template <class Point>
CsvReadResult read_csv_file(const std::filesystem::path& file, const std::string& display, const std::string& key,
                            std::vector<Point>& points,
                            CsvReadResult (*parse)(std::string_view, const std::string&, const std::string&,
                                                   std::vector<Point>&)) {
  std::string content;
  CsvReadResult failed;
  if (!read_text_file(file, content, failed.open_error)) return failed;
  return parse(content, display, key, points);
}

}  // namespace

CsvReadResult read_profile_csv(const std::filesystem::path& file, const std::string& display, const std::string& key,
                               std::vector<ProfilePoint>& points) {
  return read_csv_file(file, display, key, points, parse_profile_csv);
}

CsvReadResult read_weld_csv(const std::filesystem::path& file, const std::string& display, const std::string& key,
                            std::vector<WeldPoint>& points) {
  return read_csv_file(file, display, key, points, parse_weld_csv);
}

}  // namespace rw
