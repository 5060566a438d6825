#include "cases/cli/options.hpp"

#include "cases/config/schema.hpp"
#include "cases/config/suggest.hpp"

#include <charconv>

namespace rw::cli {

namespace {

struct OptionInfo {
  Option bit;
  const char* name;  // "--out"
  const char* arg;   // "DIR", or nullptr for a flag
  const char* help;
};

constexpr OptionInfo kOptions[] = {
    {kOut, "--out", "DIR", "results folder (default: out/<file stem>)"},
    {kSet, "--set", "KEY=VALUE", "override a case key after the file, e.g. --set run.speed_kmh=300 (repeatable)"},
    {kThreads, "--threads", "N", "OpenMP threads per run, 1..1024 (default: all cores)"},
    {kJobs, "--jobs", "N", "runs at a time, 1..256 (default: one per core)"},
    {kThreadsPerRun, "--threads-per-run", "N", "OpenMP threads of each run, 1..1024 (default: cores / jobs)"},
    {kQuiet, "--quiet", nullptr, "no progress output"},
    {kForce, "--force", nullptr, "overwrite results of another case in the --out folder"},
    {kResume, "--resume", nullptr, "continue from what the --out folder already holds"},
    {kMarkdown, "--markdown", nullptr, "print the Markdown tables of cases/README.md"},
    {kJson, "--json", nullptr, "print the resolved case as JSON instead of TOML"},
    {kView, "--view", "NAME", "only this: overview, contact, section, weld, custom, animation or force"},
    {kField, "--field", "NAME", "contour field: von_mises, plastic_strain, contact_pressure or displacement"},
    {kAt, "--at", "x=X", "at the field output nearest to wheel position X [m] instead of the case's instants"},
};

std::string sections_text() {
  std::string s;
  for (const std::string& sec : case_sections()) s += (s.empty() ? "[" : ", [") + sec + "]";
  return s;
}

std::vector<CommandSpec> build_commands() {
  const std::string keys_hint = "Case keys (" + std::to_string(case_schema().size()) + ", in " + sections_text() +
                                "): `railweld keys [PREFIX]` lists them with defaults, units and ranges; "
                                "cases/README.md documents them.";
  return {
      {"info", "info", "version, build, SIMD flags, OpenMP threads, library versions", "", 0, 0, 0},
      {"keys", "keys [PREFIX] [--markdown]", "list every case key: default, unit, allowed values, meaning",
       "PREFIX limits the listing to keys that start with it (e.g. `railweld keys weld.`).", kMarkdown, 0, 1},
      {"check", "check CASE.toml [--set KEY=VALUE]... [--json]",
       "validate a case and print it resolved (every key) with its hash",
       "Loads CASE.toml and the overrides, reports every error (exit 2), else prints the resolved case (TOML, "
       "or JSON with --json) and its hash.\n" + keys_hint,
       kSet | kJson, 1, 1},
      {"mesh", "mesh CASE.toml [--out DIR] [--set KEY=VALUE]...",
       "write the case's mesh (mesh.vtu, mesh.json)", "Validates the case, then meshes it.\n" + keys_hint,
       kOut | kSet | kQuiet | kForce, 1, 1},
      {"run", "run CASE.toml [--out DIR] [--set KEY=VALUE]... [--threads N] [--quiet] [--force|--resume]",
       "simulate the wheel passing the weld",
       "Validates the case (every error reported, exit 2, nothing written), then settles the wheel, rolls it "
       "over the weld and writes history.csv, summary.json, fields and pictures into DIR.\n" + keys_hint,
       kOut | kSet | kThreads | kQuiet | kForce | kResume, 1, 1},
      {"render", "render RUN_DIR [--out DIR] [--view NAME] [--field NAME] [--at x=X] [--quiet]",
       "re-render pictures from a run's saved fields",
       "RUN_DIR is the --out folder of a run; the pictures go to RUN_DIR/images (or --out DIR), existing ones "
       "are overwritten. See cases/pictures/README.md.",
       kOut | kQuiet | kView | kField | kAt, 1, 1},
      {"sweep", "sweep SWEEP.toml [--out DIR] [--jobs N] [--threads-per-run N] [--quiet]",
       "speed x weld-depth study with fitted law and grinding recommendation",
       "Validates the sweep file and every run it expands to (exit 2 on any error), then runs them as `railweld "
       "run` processes, --jobs at a time, each into DIR/<run id>/ (log in DIR/logs/). A run whose folder already "
       "holds a complete result of the same case is skipped, any other is redone from scratch. Then writes "
       "DIR/sweep.csv, fit.json, images/, report.md and report.html. Exit code 1 when a run failed. The sweep "
       "file format is in cases/README.md; cases/sweep/README.md describes the outputs.",
       kOut | kJobs | kThreadsPerRun | kQuiet, 1, 1},
  };
}

// Parses a whole decimal integer in [lo, hi].
std::optional<int> parse_count(const std::string& s, int lo, int hi) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || v < lo || v > hi) return std::nullopt;
  return v;
}

}  // namespace

const std::vector<CommandSpec>& commands() {
  static const std::vector<CommandSpec> all = build_commands();
  return all;
}

const CommandSpec* find_command(std::string_view name) {
  for (const CommandSpec& c : commands())
    if (c.name == name) return &c;
  return nullptr;
}

std::string parse_command_line(const CommandSpec& spec, const std::vector<std::string>& args, CommandLine& out) {
  const std::string me = "railweld " + spec.name + ": ";
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help") {
      out.help = true;
      continue;
    }
    if (a.size() < 2 || a[0] != '-') {
      out.positional.push_back(a);
      continue;
    }
    const std::size_t eq = a.find('=');
    const std::string name = a.substr(0, eq);
    const OptionInfo* info = nullptr;
    for (const OptionInfo& o : kOptions)
      if (name == o.name && (spec.options & o.bit)) info = &o;
    if (!info) {
      std::vector<std::string> mine;
      for (const OptionInfo& o : kOptions)
        if (spec.options & o.bit) mine.emplace_back(o.name);
      const std::string near = closest_match(name, mine);
      std::string all;
      for (const std::string& m : mine) all += (all.empty() ? "" : ", ") + m;
      return me + "unknown option " + name +
             (near.empty() ? " (expected " + (all.empty() ? std::string("no options") : "one of " + all) + ")"
                           : " (did you mean " + near + "?)");
    }
    std::string value;
    if (info->arg) {
      if (eq != std::string::npos) {
        value = a.substr(eq + 1);
      } else if (i + 1 < args.size()) {
        value = args[++i];
      } else {
        return me + name + " needs a value (expected " + name + " " + info->arg + ")";
      }
    } else if (eq != std::string::npos) {
      return me + name + " takes no value (got " + a + ")";
    }
    switch (info->bit) {
      case kOut:
        if (value.empty()) return me + "--out needs a folder (expected --out DIR)";
        out.out_dir = value;
        break;
      case kSet: {
        Override o;
        if (std::string problem = parse_set_argument(value, o); !problem.empty()) return problem;
        out.overrides.push_back(std::move(o));
        break;
      }
      case kThreads:
      case kThreadsPerRun:
        out.threads = parse_count(value, 1, 1024);
        if (!out.threads) return me + name + " " + value + " is not a thread count (expected an integer 1..1024)";
        break;
      case kJobs:
        out.jobs = parse_count(value, 1, 256);
        if (!out.jobs) return me + "--jobs " + value + " is not a job count (expected an integer 1..256)";
        break;
      case kQuiet: out.quiet = true; break;
      case kForce: out.force = true; break;
      case kResume: out.resume = true; break;
      case kMarkdown: out.markdown = true; break;
      case kJson: out.json = true; break;
      case kView: out.view = value; break;
      case kField: out.field = value; break;
      case kAt: out.at = value; break;
    }
  }
  if (out.help) return "";
  const int n = static_cast<int>(out.positional.size());
  if (n < spec.min_positional || n > spec.max_positional)
    return me + (n < spec.min_positional ? "missing argument" : "unexpected argument " + out.positional.back()) +
           " (expected: railweld " + spec.usage + ")";
  if (out.force && out.resume) return me + "--force and --resume exclude each other (expected at most one)";
  return "";
}

std::string command_help(const CommandSpec& spec) {
  std::string s = "usage: railweld " + spec.usage + "\n\n" + spec.summary + ".\n";
  if (!spec.details.empty()) s += spec.details + "\n";
  s += "\noptions:\n";
  for (const OptionInfo& o : kOptions) {
    if (!(spec.options & o.bit)) continue;
    const std::string left = std::string(o.name) + (o.arg ? std::string(" ") + o.arg : "");
    s += "  " + left + std::string(left.size() < 20 ? 20 - left.size() : 1, ' ') + o.help + "\n";
  }
  s += "  -h, --help          this text\n";
  return s;
}

}  // namespace rw::cli
