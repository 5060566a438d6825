// Terminal progress of a run on stderr: on a TTY one bar redrawn in place (at most
// 5 times a second) with the wheel position, the time step, steps per second and
// the ETA; otherwise a plain line per 10 % of the distance; nothing when quiet.
// Wall-clock reads only: nothing here changes a result.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace rw {

class Progress {
 public:
  Progress(bool quiet, double x_start_m, double x_end_m);
  void begin();  // the rolling starts: rates and ETA count from here
  void update(double x_m, double dt_s, std::int64_t steps);
  void message(const std::string& line);  // a line of its own (clears the bar)
  void finish();

 private:
  bool quiet_, tty_;
  double x0_, x1_;
  int last_decile_ = -1;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace rw
