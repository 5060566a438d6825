#include "cases/run/run_case.hpp"

#include "cases/config/case_writer.hpp"
#include "cases/output/atomic_file.hpp"
#include "cases/output/field_output.hpp"
#include "cases/output/history_csv.hpp"
#include "cases/output/summary_json.hpp"
#include "cases/pictures/run_layout.hpp"
#include "cases/run/output_folder.hpp"
#include "cases/run/probes/contact_force_probe.hpp"
#include "cases/run/probes/element_stress.hpp"
#include "cases/run/probes/energy_probe.hpp"
#include "cases/run/probes/force_peaks.hpp"
#include "cases/run/probes/stress_figures.hpp"
#include "cases/run/probes/von_mises_probe.hpp"
#include "cases/run/progress.hpp"
#include "cases/run/run_images.hpp"
#include "cases/run/rolling.hpp"
#include "mesh/mesh_error.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>

namespace rw {

namespace fs = std::filesystem;

namespace {

std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char s[256];
  std::snprintf(s, sizeof s, f, a, b, c, d);
  return s;
}

class Runner {
 public:
  Runner(const CaseConfig& c, const RunOptions& o)
      : o_(o), start_(std::chrono::steady_clock::now()), threads_(o.threads > 0 ? o.threads : omp_get_max_threads()),
        progress_(o.quiet, c.run.start_x_m, c.run.end_x_m) {
    s_.config = c;
  }

  int run() {
    if (const std::string why = check_output_folder(o_.out_dir, s_.config, o_.force); !why.empty()) {
      std::fprintf(stderr, "railweld run: %s\n", why.c_str());
      return kRunExitInvalid;
    }
    try {
      s_.model = assemble_track_model(s_.config);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "railweld run: %s: cannot build the model: %s; nothing was written\n",
                   s_.config.case_info.name.c_str(), e.what());
      return kRunExitInvalid;
    }
    fs::create_directories(o_.out_dir);
    output::write_file_atomic(o_.out_dir / pictures::kCaseFile, case_to_toml(s_.config));
    const TrackModel& m = s_.model;
    s_.node_pressure.assign(m.domain->nodes.count, 0.0);
    s_.element_vm.assign(m.mesh.element_count(), 0.0);
    progress_.message("railweld run: case \"" + s_.config.case_info.name + "\" (hash " + case_hash(s_.config) + "): " +
                      std::to_string(m.mesh.element_count()) + " elements, " + std::to_string(m.mesh.node_count()) +
                      " nodes, " + std::to_string(threads_) + " thread(s); initial contact: " +
                      m.initial_penetration.describe());

    s_.settling = settle(s_.model, s_.config, [&](std::int64_t steps, double residual) {
      if (steps % 1000 == 0) progress_.message(fmt("settling: %.0f steps, residual %.3g", static_cast<double>(steps), residual));
    });
    const SettleResult& r = s_.settling;
    s_.static_load_N = r.wheel_load_N;
    if (!r.failure.ok()) return fail("settling: " + r.failure.describe() + likely_cause(r.failure));
    if (!r.converged)
      return fail(fmt("settling did not converge in %.0f steps (residual %.3g, kinetic %.3g of the tolerance %.3g); "
                      "likely cause: solver.settle_max_steps too small or run.settle_tolerance too tight",
                      static_cast<double>(r.steps), r.residual_ratio, r.kinetic_ratio, s_.config.run.settle_tolerance));
    s_.phase = RunPhase::kSettled;
    progress_.message(fmt("settled in %.0f steps: wheel load %.2f kN (weight carried %.2f kN), residual %.2g", 
                          static_cast<double>(r.steps), r.wheel_load_N * 1e-3, m.static_load_N() * 1e-3,
                          r.residual_ratio));

    if (s_.config.run.mode == RunMode::kStatic) {
      HistoryRow row = sample(0.0);
      s_.history.push_back(row);
      if (s_.config.output.fields) output::write_field_output(s_, o_.out_dir, 0.0);
      return finish();
    }
    start_rolling(s_);
    progress_.begin();
    s_.history.reserve(static_cast<std::size_t>((s_.config.run.end_x_m - s_.config.run.start_x_m) /
                                                s_.config.run.history_interval_m) + 4);
    return roll();
  }

 private:
  std::string likely_cause(const StepStatus& st) const {
    std::string where;
    if (st.element >= 0) where = " (mesh element " + std::to_string(mesh_element(s_.model, static_cast<std::size_t>(st.block), static_cast<std::size_t>(st.element))) + ", body " + element_body(s_.model, mesh_element(s_.model, static_cast<std::size_t>(st.block), static_cast<std::size_t>(st.element))) + ")";
    const std::string pos = fmt(" at (%.4f, %.4f, %.4f) m", st.position[0], st.position[1], st.position[2]);
    const char* cause = s_.config.solver.fixed_time_step_s > 0
                            ? "; likely cause: solver.fixed_time_step_s above the critical step"
                            : "; likely cause: the time step exceeded the stable one (contact penalty too stiff, "
                              "or an element distorted: hourglassing)";
    return where + pos + cause;
  }

  HistoryRow sample(double t) {
    HistoryRow row;
    row.t_s = t;
    row.x_m = wheel_x(s_);
    row.dt_s = s_.model.domain->lastDt();
    probe_contact_force(s_.model, row);
    probe_energy(s_, row);
    probe_von_mises(s_, row);
    return row;
  }

  int roll() {
    const RunConfig& rc = s_.config.run;
    const double x0 = wheel_x(s_);
    std::int64_t history_count = 0, field_count = 0;
    for (;;) {
      const double x = wheel_x(s_);
      const bool at_end = x >= rc.end_x_m;
      if (x >= s_.next_history_x_m || at_end) {
        const HistoryRow row = sample(s_.model.domain->time() - s_.t0_s);
        if (!std::isfinite(row.fz_N + row.fx_N + row.fy_N + row.kinetic + row.balance + row.vm_max_Pa))
          return fail(fmt("non-finite contact force, energy or stress at x = %+.4f m (the row is not written); likely "
                          "cause: unstable contact (penalty too stiff for the time step)", x));
        s_.history.push_back(row);
        s_.next_history_x_m = x0 + static_cast<double>(++history_count) * rc.history_interval_m;
        if (s_.step > 0 && std::abs(row.balance) > rc.max_energy_error)
          return fail(fmt("energy residual %.3g of the reference at x = %+.4f m exceeds run.max_energy_error = %.3g; "
                          "likely cause: time step near or above the critical step, hourglass modes or a penalty "
                          "contact jump", row.balance, x, rc.max_energy_error));
        if (x >= s_.next_field_x_m || at_end) {
          if (s_.config.output.fields) output::write_field_output(s_, o_.out_dir, row.t_s);
          s_.next_field_x_m = x0 + static_cast<double>(++field_count) * rc.field_interval_m;
          flush("interrupted", "");
        }
      }
      if (at_end) break;
      const StepStatus st = roll_step(s_);
      if (!st.ok()) return fail(st.describe() + likely_cause(st));
      progress_.update(wheel_x(s_), st.dt, s_.step);
    }
    progress_.finish();
    return finish();
  }

  void flush(const std::string& status, const std::string& failure) {
    output::write_file_atomic(o_.out_dir / pictures::kHistoryFile, output::history_csv(s_.history));
    if (s_.config.output.fields) output::write_fields_index(s_, o_.out_dir);
    const ForceFigures f = force_figures(s_.config, s_.history);
    const StressFigures sf = stress_figures(s_, f.windows);
    output::RunStatus st{status, failure, wall(), threads_};
    output::write_file_atomic(o_.out_dir / pictures::kSummaryFile, output::summary_json(s_, f, sf, st));
  }

  double wall() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

  int fail(const std::string& why) {
    progress_.finish();
    s_.phase = RunPhase::kFailed;
    s_.failure = why;
    std::fprintf(stderr, "railweld run: stopped: %s\n", why.c_str());
    try {
      flush("failed", why);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "railweld run: writing the partial results failed: %s\n", e.what());
    }
    std::fprintf(stderr, "railweld run: partial results in %s (summary status \"failed\")\n", o_.out_dir.c_str());
    return kRunExitUnstable;
  }

  int finish() {
    s_.phase = RunPhase::kDone;
    flush("complete", "");
    progress_.message(fmt("done: %.0f steps in %.1f s", static_cast<double>(s_.step), wall()));
    if (s_.config.output.images) {
      std::vector<std::string> notes;
      const std::size_t files = write_run_images(o_.out_dir, s_.config, notes);
      for (const std::string& n : notes) progress_.message(n);
      progress_.message("pictures: " + std::to_string(files) + " files in " +
                        (o_.out_dir / pictures::kImagesDir).string());
    }
    return kRunExitOk;
  }

  RunOptions o_;
  std::chrono::steady_clock::time_point start_;
  int threads_;
  Progress progress_;
  RunState s_;
};

}  // namespace

int run_case(const CaseConfig& c, const RunOptions& o) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  Runner r(c, o);
  return r.run();
}

}  // namespace rw
