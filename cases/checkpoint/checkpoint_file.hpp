// The checkpoint file: one solver snapshot (kernels/state_io.hpp + contact_state_io.hpp
// bytes) and an opaque user section (the run driver's own state), with a header and
// CRC-32 checksums, in a folder that keeps the last few (CheckpointStore).
// Layout, little-endian, 64-byte header then the payload:
//    0  magic "RWCHKPT\n"            8 bytes
//    8  format version              u32 (kCheckpointFormatVersion)
//   12  header size                 u32 (64)
//   16  case hash                   u64 (the 16 hex digits of cases/config case_hash)
//   24  step (Domain::cycle)        i64
//   32  time [s]                    f64
//   40  solver payload size [B]     u64
//   48  user section size [B]       u64
//   56  payload CRC-32              u32 over the solver payload then the user section
//   60  header CRC-32               u32 over bytes 0-59
//   64  solver payload, then the user section; the file ends there.
// A file is refused (CheckpointError, one line naming the file and why) when it is
// short, has another magic, a header or payload checksum mismatch, another format
// version, another case hash, or sizes that do not match the file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace rw {

inline constexpr std::uint32_t kCheckpointFormatVersion = 1;
inline constexpr std::size_t kCheckpointHeaderSize = 64;

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CheckpointHeader {
  std::uint32_t version = kCheckpointFormatVersion;
  std::uint64_t case_hash = 0;
  std::int64_t step = 0;
  double time = 0.0;
  std::uint64_t solver_size = 0;
  std::uint64_t user_size = 0;
};

struct Checkpoint {
  std::filesystem::path file;
  CheckpointHeader header;
  std::vector<std::byte> solver;  // for restoreSolver (solver_snapshot.hpp)
  std::vector<std::byte> user;    // the run driver's section, as written
};

// The 16 hex digits of case_hash() as a number; throws std::invalid_argument otherwise.
std::uint64_t caseHashValue(const std::string& hex);

// Header and checksums around the two sections (the sizes in `h` are set from them).
std::vector<std::byte> encodeCheckpoint(CheckpointHeader h, std::span<const std::byte> solver,
                                        std::span<const std::byte> user);
// Checks everything listed above; `name` is used in the messages ("checkpoint NAME: why").
Checkpoint decodeCheckpoint(std::span<const std::byte> bytes, std::uint64_t expected_case_hash, const std::string& name);

// Writes `bytes` to `file` atomically: a temporary file in the same folder, fsync,
// rename over the target, fsync of the folder. Either the old or the new file exists
// afterwards, never a part. Throws std::runtime_error naming the file and errno text.
void writeFileAtomically(const std::filesystem::path& file, std::span<const std::byte> bytes);

// The checkpoints of one run folder: DIR/checkpoint-<step, 12 digits>.rwck.
class CheckpointStore {
 public:
  // keep >= 1: how many of the newest checkpoints stay on disk. Creates dir if needed.
  CheckpointStore(std::filesystem::path dir, std::uint64_t case_hash, int keep = 2);

  // Writes the checkpoint of `step` atomically, then removes all but the `keep` newest
  // (and any with a later step: left from before a resume, they are not this run's
  // future) and temporary files left by an interrupted write. Returns the file.
  std::filesystem::path write(std::int64_t step, double time, std::span<const std::byte> solver,
                              std::span<const std::byte> user);

  // The newest checkpoint that decodes and that `apply` accepts (apply may restore the
  // model and throw to refuse it; empty: accept). Each refused file adds one line to
  // `refusals` ("checkpoint FILE refused: why"), then the previous one is tried.
  // nullopt when none is valid (or there is none).
  std::optional<Checkpoint> readNewest(std::vector<std::string>& refusals,
                                       const std::function<void(const Checkpoint&)>& apply = {}) const;

  // Checkpoint files by step, newest first.
  std::vector<std::filesystem::path> files() const;
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  std::uint64_t case_hash_;
  int keep_;
};

}  // namespace rw
