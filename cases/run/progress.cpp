#include "cases/run/progress.hpp"

#include <algorithm>
#include <cstdio>
#include <unistd.h>

namespace rw {

namespace {

std::string duration(double s) {
  char b[32];
  if (!(s >= 0) || s > 1e7) return "--";
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600) std::snprintf(b, sizeof b, "%ldh%02ldm", t / 3600, t / 60 % 60);
  else std::snprintf(b, sizeof b, "%ldm%02lds", t / 60, t % 60);
  return b;
}

}  // namespace

Progress::Progress(bool quiet, double x_start_m, double x_end_m)
    : quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0), x0_(x_start_m), x1_(x_end_m),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

void Progress::begin() { start_ = last_draw_ = std::chrono::steady_clock::now(); }

void Progress::update(double x, double dt, std::int64_t steps) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double frac = std::clamp((x - x0_) / (x1_ - x0_), 0.0, 1.0);
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double rate = wall > 0 ? static_cast<double>(steps) / wall : 0.0;
  const double eta = frac > 0 ? wall * (1 - frac) / frac : -1;
  char line[200];
  if (tty_) {
    if (std::chrono::duration<double>(now - last_draw_).count() < 0.2) return;
    last_draw_ = now;
    char bar[31];
    const int filled = static_cast<int>(frac * 30);
    for (int i = 0; i < 30; ++i) bar[i] = i < filled ? '=' : (i == filled ? '>' : ' ');
    bar[30] = 0;
    std::snprintf(line, sizeof line, "\r[%s] x = %+.3f m  dt = %.3g s  %.0f steps/s  ETA %s   ", bar, x, dt, rate,
                  duration(eta).c_str());
    std::fputs(line, stderr);
    drawn_ = true;
    return;
  }
  const int decile = static_cast<int>(frac * 10);
  if (decile == last_decile_) return;
  last_decile_ = decile;
  std::snprintf(line, sizeof line, "rolling: %3d %%  x = %+.3f m  dt = %.3g s  %.0f steps/s  ETA %s\n", decile * 10, x,
                dt, rate, duration(eta).c_str());
  std::fputs(line, stderr);
}

void Progress::message(const std::string& s) {
  if (quiet_) return;
  if (drawn_) std::fputs("\n", stderr), drawn_ = false;
  std::fprintf(stderr, "%s\n", s.c_str());
}

void Progress::finish() {
  if (!quiet_ && drawn_) std::fputs("\n", stderr);
  drawn_ = false;
}

}  // namespace rw
