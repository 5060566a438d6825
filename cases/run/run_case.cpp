#include "cases/run/run_case.hpp"

#include "cases/assembly/track_model_params.hpp"
#include "cases/checkpoint/checkpoint_file.hpp"
#include "cases/checkpoint/interrupt.hpp"
#include "cases/checkpoint/solver_snapshot.hpp"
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
#include "cases/resources/case_resources.hpp"
#include "cases/run/rolling.hpp"
#include "cases/run/run_state_io.hpp"
#include "mesh/build_track_model.hpp"
#include "mesh/mesh_error.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <optional>
#include <utility>
#include <stdexcept>

namespace rw {

namespace fs = std::filesystem;

namespace {

std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char s[256];
  std::snprintf(s, sizeof s, f, a, b, c, d);
  return s;
}

// What the resource estimate needs, from the mesh alone (before the Domain exists):
// the two extra nodes are the hub reference and the load mass.
ModelCounts mesh_counts(const mesh::TrackModelMesh& m) {
  ModelCounts c;
  c.nodes = m.node_count() + 2;
  c.elements = m.element_count();
  c.blocks = m.blocks.size();
  for (const char* name : {"wheel_tread", "rail_top"})
    if (const auto f = m.surfaces.find(name); f != m.surfaces.end()) {
      c.contact_faces += f->second.quads.size();
      c.contact_nodes += 4 * f->second.quads.size();  // an upper bound: shared corners counted per quad
    }
  if (const auto bore = m.node_sets.find("hub_bore"); bore != m.node_sets.end()) c.rigid_members = bore->second.size();
  c.springs = 1;  // the suspension, then the pad springs (slab-bottom and absorbing-end ones are left out: few)
  for (const mesh::Fastener& f : m.fasteners) c.springs += f.springs.size();
  return c;
}

// Thrown from the settling progress callback when a signal arrived: settling has no
// checkpoints, so it stops at the next check.
struct SettlingInterrupted {};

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
      mesh::TrackModelMesh mesh = mesh::build_track_model_mesh(track_model_params(s_.config));
      if (const std::string why = checkCaseResources(mesh_counts(mesh), s_.config, o_.out_dir); !why.empty()) {
        std::fprintf(stderr, "railweld run: %s: %s; nothing was written\n", s_.config.case_info.name.c_str(), why.c_str());
        return kRunExitInvalid;
      }
      s_.model = assemble_track_model(s_.config, std::move(mesh));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "railweld run: %s: cannot build the model: %s; nothing was written\n",
                   s_.config.case_info.name.c_str(), e.what());
      return kRunExitInvalid;
    }
    fs::create_directories(o_.out_dir);
    output::write_file_atomic(o_.out_dir / pictures::kCaseFile, case_to_toml(s_.config));
    store_.emplace(o_.out_dir / "checkpoints", caseHashValue(case_hash(s_.config)));
    const TrackModel& m = s_.model;
    s_.node_pressure.assign(m.domain->nodes.count, 0.0);
    s_.element_vm.assign(m.mesh.element_count(), 0.0);
    progress_.message("railweld run: case \"" + s_.config.case_info.name + "\" (hash " + case_hash(s_.config) + "): " +
                      std::to_string(m.mesh.element_count()) + " elements, " + std::to_string(m.mesh.node_count()) +
                      " nodes, " + std::to_string(threads_) + " thread(s); initial contact: " +
                      m.initial_penetration.describe());
    if (o_.resume) return resume();

    try {
      s_.settling = settle(s_.model, s_.config, [&](std::int64_t steps, double residual) {
        if (interruptRequested()) throw SettlingInterrupted{};
        if (steps % 1000 == 0) progress_.message(fmt("settling: %.0f steps, residual %.3g", static_cast<double>(steps), residual));
      });
    } catch (const SettlingInterrupted&) {
      flush("interrupted", "interrupted while settling (no checkpoint: they are taken while rolling; rerun without --resume)");
      std::fprintf(stderr, "railweld run: interrupted while settling; nothing to resume from (checkpoints are taken while "
                   "rolling); partial results in %s\n", o_.out_dir.c_str());
      return interruptExitCode();
    }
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
    return begin_rolling();
  }

 private:
  int begin_rolling() {
    progress_.begin();
    s_.history.reserve(static_cast<std::size_t>((s_.config.run.end_x_m - s_.config.run.start_x_m) /
                                                s_.config.run.history_interval_m) + 4);
    last_checkpoint_ = std::chrono::steady_clock::now();
    return roll();
  }

  // --resume: the newest checkpoint that decodes, whose run state reads and whose solver
  // snapshot fits the model just built; each refused one is reported, the previous tried.
  int resume() {
    std::vector<std::string> refusals;
    double wall_s = 0.0;
    const std::optional<Checkpoint> ck = store_->readNewest(refusals, [&](const Checkpoint& c) {
      wall_s = read_run_state(s_, c.user);
      std::vector<ContactInterface*> contacts{s_.model.contact.get()};
      restoreSolver(*s_.model.domain, contacts, c.solver);
    });
    for (const std::string& r : refusals) std::fprintf(stderr, "railweld run: %s\n", r.c_str());
    if (!ck) {
      std::fprintf(stderr, "railweld run: --resume: no valid checkpoint in %s (%zu refused); run without --resume to "
                   "start over\n", store_->dir().c_str(), refusals.size());
      return kRunExitInvalid;
    }
    resume_rolling(s_);
    wall_before_s_ = wall_s;
    progress_.message("resumed from " + ck->file.filename().string() +
                      fmt(": rolling step %.0f, x = %+.4f m", static_cast<double>(s_.step), wheel_x(s_)));
    return begin_rolling();
  }

  // Writes a checkpoint of the current (rolling, between steps) state. A failed write is
  // reported and the run goes on: the previous checkpoints stay valid.
  void checkpoint() {
    const auto t = std::chrono::steady_clock::now();
    try {
      std::vector<const ContactInterface*> contacts{s_.model.contact.get()};
      const Domain& d = *s_.model.domain;
      const std::vector<std::byte> solver = captureSolver(d, contacts);
      const fs::path f = store_->write(d.cycle(), d.time(), solver, write_run_state(s_, wall()));
      last_checkpoint_ = std::chrono::steady_clock::now();
      progress_.message(fmt("checkpoint at rolling step %.0f: %.1f MB in %.3f s", static_cast<double>(s_.step),
                            static_cast<double>(fs::file_size(f)) * 1e-6,
                            std::chrono::duration<double>(last_checkpoint_ - t).count()));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "railweld run: writing a checkpoint failed: %s; the run goes on\n", e.what());
    }
  }

  bool checkpoint_due() const {
    const RunConfig& rc = s_.config.run;
    if (rc.checkpoint_every_steps > 0 && s_.step % rc.checkpoint_every_steps == 0) return true;
    return rc.checkpoint_every_minutes > 0 &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint_).count() >=
               60.0 * rc.checkpoint_every_minutes;
  }

  int interrupted() {
    progress_.finish();
    const std::string why = "interrupted by signal " + std::to_string(interruptSignal()) + " at rolling step " +
                            std::to_string(s_.step) + "; continue with --resume";
    try {
      flush("interrupted", why);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "railweld run: writing the partial results failed: %s\n", e.what());
    }
    std::fprintf(stderr, "railweld run: %s (partial results in %s)\n", why.c_str(), o_.out_dir.c_str());
    return interruptExitCode();
  }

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
    for (;;) {
      const double x = wheel_x(s_);
      const bool at_end = x >= rc.end_x_m;
      if (x >= s_.next_history_x_m || at_end) {
        const HistoryRow row = sample(s_.model.domain->time() - s_.t0_s);
        if (!std::isfinite(row.fz_N + row.fx_N + row.fy_N + row.kinetic + row.balance + row.vm_max_Pa))
          return fail(fmt("non-finite contact force, energy or stress at x = %+.4f m (the row is not written); likely "
                          "cause: unstable contact (penalty too stiff for the time step)", x));
        s_.history.push_back(row);
        s_.next_history_x_m = s_.x0_m + static_cast<double>(++s_.history_count) * rc.history_interval_m;
        if (s_.step > 0 && std::abs(row.balance) > rc.max_energy_error)
          return fail(fmt("energy residual %.3g of the reference at x = %+.4f m exceeds run.max_energy_error = %.3g; "
                          "likely cause: time step near or above the critical step, hourglass modes or a penalty "
                          "contact jump", row.balance, x, rc.max_energy_error));
        if (x >= s_.next_field_x_m || at_end) {
          if (s_.config.output.fields) output::write_field_output(s_, o_.out_dir, row.t_s);
          s_.next_field_x_m = s_.x0_m + static_cast<double>(++s_.field_count) * rc.field_interval_m;
          flush("interrupted", "");
        }
      }
      if (at_end) break;
      const StepStatus st = roll_step(s_);
      if (!st.ok()) return fail(st.describe() + likely_cause(st));
      progress_.update(wheel_x(s_), st.dt, s_.step);
      // Between steps: a restart re-enters the loop here, at its top.
      if (interruptRequested() || checkpoint_due()) checkpoint();
      if (interruptRequested()) return interrupted();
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

  // Wall time of the run [s], sessions before a --resume included.
  double wall() const {
    return wall_before_s_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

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
  std::optional<CheckpointStore> store_;
  std::chrono::steady_clock::time_point last_checkpoint_;
  double wall_before_s_ = 0.0;
};

}  // namespace

int run_case(const CaseConfig& c, const RunOptions& o) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  InterruptGuard guard;
  Runner r(c, o);
  return r.run();
}

}  // namespace rw
