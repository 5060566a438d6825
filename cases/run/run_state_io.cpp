#include "cases/run/run_state_io.hpp"

#include "kernels/byte_stream.hpp"

#include <string>

namespace rw {

namespace {

constexpr std::uint64_t kRunStateVersion = 1;
constexpr std::size_t kMaxRows = std::size_t{1} << 32;
constexpr std::size_t kMaxName = 4096;

void text(ByteWriter& io, std::string& t) {
  io.value(static_cast<std::uint64_t>(t.size()));
  io.bytes(t.data(), t.size());
}
void text(ByteReader& io, std::string& t) {
  std::uint64_t n = 0;
  io.value(n);
  if (n > kMaxName || n > io.remaining()) throw StateFormatError("run state: a file name of " + std::to_string(n) + " bytes");
  t.resize(static_cast<std::size_t>(n));
  io.bytes(t.data(), t.size(), "a file name");
}

template <class Io>
std::uint64_t list_size(Io& io, std::size_t size, const char* what) {
  std::uint64_t n = size;
  io.value(n);
  if constexpr (Io::kReading)
    if (n > kMaxRows) throw StateFormatError(std::string("run state: ") + what + ": " + std::to_string(n) + " stored");
  return n;
}

template <class Io>
void visit(Io& io, RunState& s, double& wall_s) {
  io.tag("RWRS");
  io.count(kRunStateVersion, "run state version");
  io.value(wall_s);
  SettleResult& r = s.settling;
  io.value(r.converged), io.value(r.steps), io.value(r.residual_ratio), io.value(r.kinetic_ratio);
  io.value(r.wheel_load_N), io.value(r.omega_per_s), io.value(r.dt_s), io.value(r.physical_dt_s);
  io.value(s.static_load_N);
  io.value(s.phase);
  if constexpr (Io::kReading)
    if (s.phase != RunPhase::kRolling) throw StateFormatError("run state: the checkpoint was not taken while rolling");
  io.value(s.step), io.value(s.t0_s), io.value(s.speed_m_per_s), io.value(s.spin_rad_per_s);
  io.value(s.x0_m), io.value(s.next_history_x_m), io.value(s.next_field_x_m);
  io.value(s.history_count), io.value(s.field_count);
  io.value(s.residual0_J), io.value(s.max_balance);

  io.tag("HIST");
  s.history.resize(static_cast<std::size_t>(list_size(io, s.history.size(), "history rows")));
  for (HistoryRow& h : s.history) {
    for (double* v : {&h.t_s, &h.x_m, &h.fz_N, &h.fx_N, &h.fy_N, &h.area_m2, &h.axle_dz_m, &h.load_dz_m, &h.dt_s,
                      &h.kinetic, &h.internal, &h.plastic, &h.hourglass, &h.bulk_viscosity, &h.spring, &h.damping,
                      &h.contact, &h.friction, &h.external_work, &h.balance, &h.vm_max_Pa, &h.vm_x_m, &h.vm_y_m})
      io.value(*v);
    io.value(h.vm_element);
  }
  io.tag("FLDS");
  s.fields.resize(static_cast<std::size_t>(list_size(io, s.fields.size(), "field outputs")));
  for (FieldRecord& f : s.fields) {
    io.value(f.t_s);
    text(io, f.file);
  }
  io.tag("END.");
}

}  // namespace

std::vector<std::byte> write_run_state(const RunState& s, double wall_s) {
  ByteWriter w;
  visit(w, const_cast<RunState&>(s), wall_s);  // the writer only reads
  return w.take();
}

double read_run_state(RunState& s, std::span<const std::byte> bytes) {
  ByteReader r(bytes);
  double wall_s = 0.0;
  visit(r, s, wall_s);
  if (r.remaining() != 0)
    throw StateFormatError("run state: " + std::to_string(r.remaining()) + " trailing bytes");
  return wall_s;
}

}  // namespace rw
