// railweld: the command line. Dispatches to one subcommand per job.
// Exit codes: 0 done, 1 a sweep with failed runs, 2 bad usage or invalid input
// (nothing written), 4 a run stopped by a stability guard (partial results valid,
// summary "failed").
#include "cases/cli/options.hpp"
#include "cases/config/case_loader.hpp"
#include "cases/config/case_writer.hpp"
#include "cases/config/key_docs.hpp"
#include "cases/config/schema.hpp"
#include "cases/config/suggest.hpp"
#include "cases/config/sweep.hpp"
#include "cases/run/mesh_command.hpp"
#include "cases/run/run_case.hpp"
#include "cases/pictures/render_command.hpp"
#include "cases/sweep/sweep_command.hpp"
#include "kernels/build_info.hpp"
#include "kernels/contact/contact_search.hpp"
#include "render/build_info.hpp"

#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace {

namespace fs = std::filesystem;
using rw::cli::CommandLine;
using rw::cli::CommandSpec;

constexpr int kExitOk = 0;
constexpr int kExitUsage = 2;

void print_help() {
  std::string s = "railweld " RAILWELD_VERSION
                  " - explicit-dynamics FE model of a wheel rolling over a rail weld\n\n"
                  "usage: railweld <command> [options]\n\ncommands:\n";
  for (const CommandSpec& c : rw::cli::commands()) {
    std::string left = c.name;
    left.resize(10, ' ');
    s += "  " + left + c.summary + "\n";
  }
  s += "\noptions:\n  -h, --help  this text (also: railweld <command> --help)\n\n"
       "Units are SI (m, kg, s, N, Pa) unless a key's name says otherwise (speed_kmh, depth_mm).\n"
       "Exit codes: 0 done, 1 a sweep had failed runs, 2 bad usage or invalid input (nothing written),\n"
       "4 run stopped by a stability guard (partial results kept, summary status \"failed\").";
  std::puts(s.c_str());
}

int print_info() {
  std::printf("railweld %s\n", RAILWELD_VERSION);
  auto rows = rw::kernels_build_info();
  rows.emplace_back("Embree", rw::embreeVersion());
  rows.emplace_back("toml++", rw::toml_library_version());
  for (auto& row : rw::render_build_info()) rows.push_back(std::move(row));
  for (const auto& [label, value] : rows) std::printf("  %-12s %s\n", label.c_str(), value.c_str());
  return kExitOk;
}

int fail(const std::vector<std::string>& errors, const std::string& what) {
  for (const std::string& e : errors) std::fprintf(stderr, "%s\n", e.c_str());
  std::fprintf(stderr, "railweld: %zu error%s in %s; nothing was written\n", errors.size(),
               errors.size() == 1 ? "" : "s", what.c_str());
  return kExitUsage;
}

// The results folder: --out, or out/<stem of the input>. It must not be a file.
bool resolve_out_dir(const CommandSpec& spec, const CommandLine& cl, fs::path& out) {
  out = cl.out_dir ? fs::path(*cl.out_dir) : fs::path("out") / fs::path(cl.positional[0]).stem();
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec)) {
    std::fprintf(stderr, "railweld %s: --out %s is a file (expected a folder, new or existing)\n", spec.name.c_str(),
                 out.string().c_str());
    return false;
  }
  return true;
}

int run_keys(const CommandLine& cl) {
  if (cl.markdown) {
    std::fputs(rw::schema_markdown().c_str(), stdout);
    return kExitOk;
  }
  const std::string prefix = cl.positional.empty() ? "" : cl.positional[0];
  const std::string listing = rw::schema_listing(prefix);
  if (listing.empty()) {
    std::vector<std::string> names;
    for (const rw::KeySpec& k : rw::case_schema()) names.push_back(k.name);
    const std::string near = rw::closest_match(prefix, names);
    std::fprintf(stderr, "railweld keys: no key starts with %s%s\n", prefix.c_str(),
                 near.empty() ? "" : (" (did you mean " + near + "?)").c_str());
    return kExitUsage;
  }
  std::fputs(listing.c_str(), stdout);
  return kExitOk;
}

void print_notes(const std::vector<std::string>& notes) {
  for (const std::string& n : notes) std::fprintf(stderr, "%s\n", n.c_str());
}

int run_case_command(const CommandSpec& spec, const CommandLine& cl) {
  const std::string& file = cl.positional[0];
  const rw::CaseLoad load = rw::load_case(file, cl.overrides);
  if (!load.ok()) return fail(load.errors, file);
  print_notes(load.notes);
  if (spec.name == "check") {
    std::fputs((cl.json ? rw::case_to_json(load.config) + "\n" : rw::case_to_toml(load.config)).c_str(), stdout);
    return kExitOk;
  }
  fs::path out;
  if (!resolve_out_dir(spec, cl, out)) return kExitUsage;
  if (spec.name == "mesh") return rw::mesh_case(load.config, out, cl.force, cl.quiet);
  return rw::run_case(load.config, {out, cl.threads.value_or(0), cl.quiet, cl.force, cl.resume});
}

int run_render(const CommandSpec& spec, const CommandLine& cl) {
  fs::path out;
  if (cl.out_dir && !resolve_out_dir(spec, cl, out)) return kExitUsage;
  return rw::pictures::render_command({cl.positional[0], cl.out_dir, cl.view, cl.field, cl.at, cl.quiet});
}

int run_sweep(const CommandSpec& spec, const CommandLine& cl) {
  const std::string& file = cl.positional[0];
  const rw::SweepLoad load = rw::load_sweep(file);
  if (!load.ok()) return fail(load.errors, file);
  const std::vector<rw::SweepRun> runs = rw::expand_sweep(load.sweep);
  std::vector<std::string> notes;
  if (const std::vector<std::string> errors = rw::check_sweep_runs(load.sweep, runs, &notes); !errors.empty())
    return fail(errors, file);
  print_notes(notes);
  fs::path out;
  if (!resolve_out_dir(spec, cl, out)) return kExitUsage;
  return rw::sweep::sweep_command(load.sweep, runs, {out, cl.jobs, cl.threads, cl.quiet});
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_help();
    return kExitUsage;
  }
  const std::string_view command = argv[1];
  if (command == "-h" || command == "--help" || command == "help") {
    print_help();
    return kExitOk;
  }
  const CommandSpec* spec = rw::cli::find_command(command);
  if (!spec) {
    std::vector<std::string> names;
    for (const CommandSpec& c : rw::cli::commands()) names.push_back(c.name);
    const std::string near = rw::closest_match(command, names);
    std::fprintf(stderr, "railweld: unknown command '%.*s'%s (try: railweld --help)\n", int(command.size()),
                 command.data(), near.empty() ? "" : (" (did you mean " + near + "?)").c_str());
    return kExitUsage;
  }
  CommandLine cl;
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (const std::string problem = rw::cli::parse_command_line(*spec, args, cl); !problem.empty()) {
    std::fprintf(stderr, "%s\n(try: railweld %s --help)\n", problem.c_str(), spec->name.c_str());
    return kExitUsage;
  }
  if (cl.help) {
    std::fputs(rw::cli::command_help(*spec).c_str(), stdout);
    return kExitOk;
  }
  if (spec->name == "info") return print_info();
  if (spec->name == "keys") return run_keys(cl);
  if (spec->name == "render") return run_render(*spec, cl);
  if (spec->name == "sweep") return run_sweep(*spec, cl);
  return run_case_command(*spec, cl);  // check, mesh, run
}
