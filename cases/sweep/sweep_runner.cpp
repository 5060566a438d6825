#include "cases/sweep/sweep_runner.hpp"

#include "cases/config/case_loader.hpp"
#include "cases/config/case_writer.hpp"
#include "cases/pictures/force_history_plot.hpp"
#include "cases/pictures/json_reader.hpp"
#include "cases/pictures/run_layout.hpp"
#include "cases/sweep/process_pool.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace rw::sweep {

namespace fs = std::filesystem;

namespace {

// The last non-empty line of a text file (at most the last 4 KiB are read).
std::string last_line(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff from = size > 4096 ? size - 4096 : 0;
  in.seekg(from);
  std::string tail((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!tail.empty() && (tail.back() == '\n' || tail.back() == '\r' || tail.back() == ' ')) tail.pop_back();
  const std::size_t nl = tail.rfind('\n');
  return nl == std::string::npos ? (from == 0 ? tail : "") : tail.substr(nl + 1);
}

std::string short_duration(double s) {
  char buf[32];
  if (s < 90)
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 5400)
    std::snprintf(buf, sizeof buf, "%.0f min", s / 60);
  else
    std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  return buf;
}

class Progress {
 public:
  Progress(const std::vector<PlannedRun>& runs, const std::vector<std::size_t>& launched, std::size_t skipped,
           const ExecuteSettings& s)
      : runs_(runs), launched_(launched), skipped_(skipped), s_(s), tty_(isatty(fileno(s.progress)) == 1) {}
  // Ends the terminal's progress line.
  ~Progress() {
    if (open_line_) std::fputc('\n', s_.progress);
  }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void operator()(const PoolStatus& st) {
    if (s_.quiet) return;
    const std::size_t total = launched_.size() + skipped_;
    std::string line = "sweep: " + std::to_string(st.done + skipped_) + "/" + std::to_string(total) + " done";
    if (skipped_) line += " (" + std::to_string(skipped_) + " already complete)";
    if (st.failed) line += ", " + std::to_string(st.failed) + " failed";
    line += ", " + std::to_string(st.running.size()) + " running";
    for (std::size_t k = 0; k < st.running.size(); ++k) {
      const PlannedRun& r = runs_[launched_[st.running[k]]];
      const double x = last_history_position(r.dir);
      char buf[64];
      if (std::isfinite(x))
        std::snprintf(buf, sizeof buf, " x=%+.3f m", x);
      else
        buf[0] = '\0';
      line += (k ? "; " : " [") + r.run.id + buf + ", " + short_duration(st.running_s[k]);
    }
    if (!st.running.empty()) line += "]";
    double sum = 0;
    int n = 0;
    for (double w : st.finished_s)
      if (w > 0) sum += w, ++n;
    if (st.done < st.total) {
      if (n > 0) {
        double running_sum = 0;
        for (double r : st.running_s) running_sum += r;
        const double left = (sum / n * static_cast<double>(st.total - st.done) - running_sum) / s_.jobs;
        line += ", ETA " + short_duration(std::max(0.0, left));
      } else {
        line += ", ETA after the first run";
      }
    }
    if (tty_) {
      std::fprintf(s_.progress, "\r%s\033[K", line.c_str());
      open_line_ = true;
    } else if (st.done != last_done_ || st.running.size() != last_running_) {
      std::fprintf(s_.progress, "%s\n", line.c_str());
    }
    last_done_ = st.done;
    last_running_ = st.running.size();
    std::fflush(s_.progress);
  }

 private:
  const std::vector<PlannedRun>& runs_;
  const std::vector<std::size_t>& launched_;
  std::size_t skipped_;
  const ExecuteSettings& s_;
  bool tty_;
  bool open_line_ = false;  // a \r-updated line is on the terminal
  std::size_t last_done_ = static_cast<std::size_t>(-1), last_running_ = 0;
};

}  // namespace

std::vector<PlannedRun> plan_runs(const SweepConfig& sweep, const std::vector<SweepRun>& runs, const fs::path& out_dir) {
  std::vector<PlannedRun> plan;
  for (const SweepRun& r : runs) {
    const CaseLoad load = load_case(sweep.base_case, r.overrides);
    if (!load.ok()) throw std::runtime_error(load.errors.front() + " (run " + r.id + ")");
    PlannedRun p;
    p.run = r;
    p.dir = out_dir / r.id;
    p.config = load.config;
    p.case_hash = case_hash(load.config);
    p.speed_kmh = load.config.run.speed_kmh;
    p.weld_depth_mm = pictures::case_weld_depth_mm(load.config);
    plan.push_back(std::move(p));
  }
  return plan;
}

std::string redo_reason(const PlannedRun& run) {
  const fs::path file = run.dir / pictures::kSummaryFile;
  std::error_code ec;
  if (!fs::exists(file, ec)) return "no " + std::string(pictures::kSummaryFile);
  pictures::JsonValue root;
  try {
    root = pictures::read_json_file(file);
  } catch (const std::exception& e) {
    return std::string("unreadable summary: ") + e.what();
  }
  const pictures::JsonValue* status = root.at_path("status");
  const std::string* s = status ? std::get_if<std::string>(&status->v) : nullptr;
  if (!s || *s != "complete") return "status " + (s ? *s : std::string("missing"));
  const pictures::JsonValue* hash = root.at_path("case_hash");
  const std::string* h = hash ? std::get_if<std::string>(&hash->v) : nullptr;
  if (!h || *h != run.case_hash)
    return "case hash " + (h ? *h : std::string("missing")) + ", expected " + run.case_hash + " (another case)";
  return "";
}

std::vector<std::string> run_argv(const SweepConfig& sweep, const PlannedRun& run, int threads,
                                  const RunCommand& command) {
  std::vector<std::string> argv{command.program};
  argv.insert(argv.end(), command.leading_args.begin(), command.leading_args.end());
  argv.insert(argv.end(), {fs::absolute(sweep.base_case).lexically_normal().string(), "--out",
                           fs::absolute(run.dir).lexically_normal().string(), "--threads", std::to_string(threads),
                           "--quiet"});
  for (const Override& o : run.run.overrides) {
    argv.push_back("--set");
    argv.push_back(o.key + "=" + o.value);
  }
  return argv;
}

ExecuteReport execute_runs(const SweepConfig& sweep, const std::vector<PlannedRun>& runs, const fs::path& out_dir,
                           const ExecuteSettings& settings) {
  ExecuteReport report;
  std::vector<ProcessJob> jobs;
  const fs::path logs = out_dir / "logs";
  const fs::path cwd = fs::absolute(sweep.file).parent_path();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (redo_reason(runs[i]).empty()) {
      report.skipped.push_back(i);
      continue;
    }
    std::error_code ec;
    fs::remove_all(runs[i].dir, ec);
    if (ec) {
      report.failures.push_back(runs[i].run.id + ": cannot empty " + runs[i].dir.string() + ": " + ec.message());
      continue;
    }
    fs::create_directories(logs, ec);
    report.launched.push_back(i);
    jobs.push_back({run_argv(sweep, runs[i], settings.threads_per_run, settings.command), cwd,
                    logs / (runs[i].run.id + ".log")});
  }
  std::vector<ProcessOutcome> outcomes;
  {
    Progress progress(runs, report.launched, report.skipped.size(), settings);
    outcomes = run_process_pool(jobs, settings.jobs, [&](const PoolStatus& s) { progress(s); }, &report.interrupted);
  }
  for (std::size_t k = 0; k < outcomes.size(); ++k) {
    const PlannedRun& r = runs[report.launched[k]];
    std::string problem;
    if (!outcomes[k].ok())
      problem = outcomes[k].describe();
    else if (const std::string why = redo_reason(r); !why.empty())
      problem = "exit code 0 but " + why;
    if (problem.empty()) continue;
    const std::string last = last_line(jobs[k].log_file);
    report.failures.push_back(r.run.id + ": " + problem + " (log " + jobs[k].log_file.string() +
                              (last.empty() ? ")" : ": " + last + ")"));
  }
  return report;
}

double last_history_position(const fs::path& run_dir) {
  const fs::path file = run_dir / pictures::kHistoryFile;
  std::ifstream in(file);
  std::string header;
  if (!in || !std::getline(in, header)) return NAN;
  int column = -1, k = 0;
  std::stringstream hs(header);
  for (std::string name; std::getline(hs, name, ','); ++k)
    if (name == pictures::kHistoryPosition) column = k;
  const std::string line = last_line(file);
  if (column < 0 || line.empty() || line == header) return NAN;
  std::stringstream ls(line);
  std::string field;
  for (k = 0; k <= column && std::getline(ls, field, ','); ++k) {
  }
  if (k <= column) return NAN;
  char* end = nullptr;
  const double x = std::strtod(field.c_str(), &end);
  return end != field.c_str() ? x : NAN;
}

}  // namespace rw::sweep
