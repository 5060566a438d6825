#include "cases/pictures/run_folder.hpp"

#include "cases/config/case_loader.hpp"
#include "cases/config/text_file.hpp"
#include "cases/pictures/json_reader.hpp"
#include "cases/pictures/run_layout.hpp"
#include "cases/pictures/vtu_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>

namespace rw::pictures {

namespace fs = std::filesystem;

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> cells;
  for (;;) {
    const std::size_t comma = line.find(',');
    cells.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) return cells;
    line.remove_prefix(comma + 1);
  }
}

}  // namespace

History read_history(const fs::path& file) {
  std::string text, why;
  if (!read_text_file(file, text, why)) throw RunFolderError(file.string() + ": cannot read (" + why + ")");
  std::string_view rest = text;
  std::vector<std::string_view> header;
  std::size_t line_no = 0;
  const char* names[3] = {kHistoryTime, kHistoryPosition, kHistoryVerticalForce};
  std::size_t col[3] = {0, 0, 0};
  History h;
  std::vector<double>* dst[3] = {&h.t_s, &h.x_m, &h.fz_N};
  while (!rest.empty()) {
    const std::size_t nl = rest.find('\n');
    const std::string_view line = trim(rest.substr(0, nl));
    rest = nl == std::string_view::npos ? std::string_view{} : rest.substr(nl + 1);
    ++line_no;
    if (line.empty() || line.front() == '#') continue;
    const std::vector<std::string_view> cells = split_commas(line);
    if (header.empty()) {
      header = cells;
      for (int k = 0; k < 3; ++k) {
        const auto it = std::find(header.begin(), header.end(), names[k]);
        if (it == header.end()) {
          std::string all;
          for (std::string_view c : header) all += (all.empty() ? "" : ", ") + std::string(c);
          throw RunFolderError(file.string() + ": no column " + names[k] + " (columns: " + all + ")");
        }
        col[k] = static_cast<std::size_t>(it - header.begin());
      }
      continue;
    }
    if (cells.size() != header.size())
      throw RunFolderError(file.string() + ":" + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
                           " values (expected " + std::to_string(header.size()) + ", one per column)");
    for (int k = 0; k < 3; ++k) {
      const std::string_view c = cells[col[k]];
      double v = 0;
      const auto [end, ec] = std::from_chars(c.data(), c.data() + c.size(), v);
      if (c.empty() || ec != std::errc() || end != c.data() + c.size() || !std::isfinite(v))
        throw RunFolderError(file.string() + ":" + std::to_string(line_no) + ": " + names[k] + " = \"" +
                             std::string(c) + "\" is not a finite number");
      dst[k]->push_back(v);
    }
    if (h.t_s.size() > 1 && h.t_s.back() < h.t_s[h.t_s.size() - 2])
      throw RunFolderError(file.string() + ":" + std::to_string(line_no) + ": " + kHistoryTime +
                           " decreases (expected rows in time order)");
  }
  if (h.t_s.empty()) throw RunFolderError(file.string() + ": no data rows (expected a header and at least one row)");
  return h;
}

double position_at(const History& h, double t) {
  if (t <= h.t_s.front()) return h.x_m.front();
  if (t >= h.t_s.back()) return h.x_m.back();
  const auto it = std::upper_bound(h.t_s.begin(), h.t_s.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - h.t_s.begin());
  const double t0 = h.t_s[i - 1], t1 = h.t_s[i];
  const double w = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
  return h.x_m[i - 1] + w * (h.x_m[i] - h.x_m[i - 1]);
}

std::vector<SummaryPeak> read_summary_peaks(const fs::path& file) {
  JsonValue doc;
  try {
    doc = read_json_file(file);
  } catch (const JsonError& e) {
    throw RunFolderError(e.what());
  }
  std::vector<SummaryPeak> out;
  for (const SummaryPeakPaths& p : kSummaryPeaks) {
    const JsonValue* f = doc.at_path(p.force_kN);
    const JsonValue* x = doc.at_path(p.x_m);
    if (!f || !x)
      throw RunFolderError(file.string() + ": no " + (f ? p.x_m : p.force_kN) + " (expected a number or null)");
    if (f->is_null() || x->is_null()) continue;
    if (!f->number() || !x->number())
      throw RunFolderError(file.string() + ": " + (f->number() ? p.x_m : p.force_kN) + " is not a number or null");
    out.push_back({p.label, *x->number(), *f->number() * 1e3});
  }
  return out;
}

RunFolder open_run_folder(const fs::path& dir, const std::optional<CaseConfig>& config) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw RunFolderError(dir.string() + " is not a folder (expected the --out folder of a run)");
  std::string missing;
  // The run driver's case says whether fields were written; a folder on its own must have them.
  const bool fields_expected = !config || config->output.fields;
  for (const char* name : {kCaseFile, kHistoryFile, kSummaryFile, kFieldsIndex}) {
    if (config && std::string_view(name) == kCaseFile) continue;
    if (!fields_expected && std::string_view(name) == kFieldsIndex) continue;
    if (!fs::is_regular_file(dir / name, ec)) missing += (missing.empty() ? "" : ", ") + std::string(name);
  }
  if (!missing.empty())
    throw RunFolderError(dir.string() + ": incomplete run folder, missing " + missing +
                         " (expected the output of `railweld run` with output.fields = true)");
  RunFolder r;
  r.dir = dir;
  if (config) {
    r.config = *config;
  } else {
    const CaseLoad load = load_case(dir / kCaseFile);
    if (!load.ok()) throw RunFolderError(load.errors.front() + (load.errors.size() > 1 ? " (and more errors)" : ""));
    r.config = load.config;
  }
  r.history = read_history(dir / kHistoryFile);
  r.peaks = read_summary_peaks(dir / kSummaryFile);
  if (!fields_expected) return r;
  std::vector<PvdEntry> entries;
  try {
    entries = read_pvd(dir / kFieldsIndex);
  } catch (const VtuError& e) {
    throw RunFolderError(e.what());
  }
  for (const PvdEntry& e : entries) {
    if (!fs::is_regular_file(e.file, ec))
      throw RunFolderError((dir / kFieldsIndex).string() + ": field file " + e.file.string() + " is missing");
    if (!r.fields.empty() && e.time_s < r.fields.back().time_s)
      throw RunFolderError((dir / kFieldsIndex).string() + ": timestep " + std::to_string(e.time_s) +
                           " s comes after a later one (expected increasing times)");
    r.fields.push_back({e.time_s, position_at(r.history, e.time_s), e.file});
  }
  return r;
}

std::optional<std::size_t> nearest_field(const std::vector<FieldOutput>& f, double x) {
  if (f.empty() || !std::isfinite(x)) return std::nullopt;
  const double lo = f.front().x_m, hi = f.back().x_m;
  const double h = f.size() > 1 ? 0.5 * (hi - lo) / static_cast<double>(f.size() - 1) : 0.0;
  if (x < lo - h - 1e-12 || x > hi + h + 1e-12) return std::nullopt;
  std::size_t best = 0;
  for (std::size_t i = 1; i < f.size(); ++i)
    if (std::fabs(f[i].x_m - x) < std::fabs(f[best].x_m - x)) best = i;
  return best;
}

}  // namespace rw::pictures
