// `railweld render RUN_DIR [--out DIR] [--view NAME] [--field NAME] [--at x=X] [--quiet]`:
// re-draws a run's pictures from its saved fields (run_pictures.hpp) without
// re-running. Every input problem (RUN_DIR missing or incomplete, an unknown
// view or field — with a did-you-mean —, a malformed --at or one outside the
// saved range) is one line on stderr and exit code 2; a failed write or GL
// error exit code 1. Prints the files written unless quiet, and the notes.
#pragma once

#include <optional>
#include <string>

namespace rw::pictures {

struct RenderArgs {
  std::string run_dir;
  std::optional<std::string> out_dir, view, field, at;
  bool quiet = false;
};

int render_command(const RenderArgs& args);

}  // namespace rw::pictures
