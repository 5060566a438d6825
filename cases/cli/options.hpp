// Command-line options of the railweld subcommands: one CommandSpec per
// command (usage, help text, the options it takes, how many positional
// arguments), and the parser that fills a CommandLine from argv.
// Options: --out DIR, --set section.key=value (repeatable), --threads N,
// --jobs N, --threads-per-run N, --quiet, --force, --resume, --markdown, --json, --view NAME,
// --field NAME, --at x=X, -h/--help;
// "--opt=value" and "--opt value" are both accepted.
#pragma once

#include "cases/config/case_loader.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rw::cli {

enum Option : unsigned {
  kOut = 1u << 0,
  kSet = 1u << 1,
  kThreads = 1u << 2,
  kJobs = 1u << 3,
  kQuiet = 1u << 4,
  kForce = 1u << 5,
  kResume = 1u << 6,
  kMarkdown = 1u << 7,
  kJson = 1u << 8,
  kView = 1u << 9,
  kField = 1u << 10,
  kAt = 1u << 11,
  kThreadsPerRun = 1u << 12,
};

struct CommandSpec {
  std::string name;        // "run"
  std::string usage;       // "run CASE.toml [options]"
  std::string summary;     // one line for `railweld --help`
  std::string details;     // paragraphs for `railweld run --help`
  unsigned options = 0;    // Option bits
  int min_positional = 0;
  int max_positional = 0;
};

struct CommandLine {
  std::vector<std::string> positional;
  std::optional<std::string> out_dir;
  std::vector<Override> overrides;  // --set, in order
  std::optional<int> threads;  // --threads, or --threads-per-run of a sweep
  std::optional<int> jobs;
  std::optional<std::string> view, field, at;  // railweld render
  bool quiet = false, force = false, resume = false, markdown = false, json = false, help = false;
};

// Every command, in help order.
const std::vector<CommandSpec>& commands();
const CommandSpec* find_command(std::string_view name);

// Parses args (after the command name). Returns "" or one error line.
std::string parse_command_line(const CommandSpec& spec, const std::vector<std::string>& args, CommandLine& out);

// `railweld CMD --help`.
std::string command_help(const CommandSpec& spec);

}  // namespace rw::cli
