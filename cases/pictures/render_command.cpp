#include "cases/pictures/render_command.hpp"

#include "cases/config/suggest.hpp"
#include "cases/pictures/run_folder.hpp"
#include "cases/pictures/run_pictures.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace rw::pictures {

namespace {

constexpr int kExitFailed = 1;
constexpr int kExitUsage = 2;

int usage_error(const std::string& line) {
  std::fprintf(stderr, "railweld render: %s\n", line.c_str());
  return kExitUsage;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// "unknown view "sectoin" (did you mean section?)" or "(expected one of ...)".
std::string unknown(const char* what, const std::string& value, const std::vector<std::string>& names) {
  const std::string near = closest_match(value, names);
  return std::string("unknown ") + what + " \"" + value + "\" (" +
         (near.empty() ? "expected one of " + joined(names) : "did you mean " + near + "?") + ")";
}

}  // namespace

int render_command(const RenderArgs& args) {
  PictureRequest req;
  if (args.view) {
    const std::optional<PictureRequest> r = request_for_view(*args.view);
    if (!r) return usage_error(unknown("view", *args.view, request_view_names()));
    req = *r;
  }
  if (args.field) {
    req.field = field_from_name(*args.field);
    if (!req.field) return usage_error(unknown("field", *args.field, field_names()));
  }
  if (args.at) {
    const std::string& a = *args.at;
    double x = 0;
    const bool prefixed = a.size() > 2 && a.compare(0, 2, "x=") == 0;
    const auto [end, ec] = prefixed ? std::from_chars(a.data() + 2, a.data() + a.size(), x)
                                    : std::from_chars_result{a.data(), std::errc::invalid_argument};
    if (!prefixed || ec != std::errc() || end != a.data() + a.size() || !std::isfinite(x))
      return usage_error("--at " + a + " is not a wheel position (expected x=X in metres from the weld, e.g. --at x=0.05)");
    req.at_x_m = x;
  }
  try {
    const PicturesResult r =
        write_run_pictures(args.run_dir, std::nullopt, req, args.out_dir ? std::filesystem::path(*args.out_dir) : "");
    for (const std::string& n : r.notes) std::fprintf(stderr, "railweld render: %s\n", n.c_str());
    if (!args.quiet)
      for (const auto& f : r.files) std::printf("%s\n", f.string().c_str());
    return 0;
  } catch (const RunFolderError& e) {
    return usage_error(e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "railweld render: %s\n", e.what());
    return kExitFailed;
  }
}

}  // namespace rw::pictures
