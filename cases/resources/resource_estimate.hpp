// Memory and disk a case needs, estimated from the mesh counts and the case's output
// settings before the run allocates its solver, and checked against the [limits]
// keys (and the free space where the output goes), so that an absurd case is refused
// up front with the reason instead of running out of memory or filling the disk.
// The byte costs per node, element, surface node and output item are counted from
// the data structures (resource_estimate.cpp says what each one holds); the
// checkpoint size is the exact layout of kernels/state_io.cpp and
// kernels/contact/contact_state_io.cpp but for the candidate lists (bounded).
// Units: bytes; GiB = 2^30 bytes in messages and limits. Free of CaseConfig (whose
// Hardening clashes with kernels/material.hpp's): case_resources.hpp maps a case.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace rw {

struct ModelCounts {
  std::size_t nodes = 0;
  std::size_t elements = 0;
  std::size_t blocks = 1;           // element blocks (one per material)
  std::size_t contact_nodes = 0;    // nodes of both contact surfaces
  std::size_t contact_faces = 0;    // quads of both contact surfaces
  std::size_t rigid_members = 0;    // nodes moving with rigid bodies
  std::size_t springs = 0;          // fastener pads, suspension
};

// What the case writes (case_resources.hpp: from the [run] and [output] keys).
struct OutputPlan {
  bool rolling = false;             // false: a static run (one field output)
  double distance_m = 0.0;          // rolled, end_x_m - start_x_m
  double history_interval_m = 0.0;  // > 0 when rolling
  double field_interval_m = 0.0;    // > 0 when rolling with fields
  bool fields = false, images = false, animation = false;
  int image_width_px = 0, image_height_px = 0;
};

struct ResourceEstimate {
  // Memory [B]: the mesh kept for output, the solver (Domain), the contact (surfaces,
  // search, per-slave state), the checkpoint buffers while one is written or read
  // (three copies of a snapshot at most), one field output frame, picture rendering,
  // and a fixed base (code, libraries, thread stacks).
  double mesh = 0, solver = 0, contact = 0, checkpoint_buffers = 0, output = 0, pictures = 0, base = 0;
  double memory() const { return mesh + solver + contact + checkpoint_buffers + output + pictures + base; }
  // Disk [B]: history.csv, fields (VTU frames), pictures, checkpoints (kept ones plus
  // the one being written), summary and resolved case.
  double history = 0, fields = 0, images = 0, checkpoints = 0, small_files = 0;
  double disk() const { return history + fields + images + checkpoints + small_files; }
  double checkpoint_file = 0;  // one checkpoint file [B]
  std::size_t field_frames = 0, history_rows = 0, picture_files = 0;

  std::string describe() const;  // "memory 1.2 GiB (solver 0.8, ...), disk 3.4 GiB (fields 3.0, ...)"
};

// The checkpoint files a run keeps on disk (CheckpointStore's keep).
inline constexpr int kCheckpointsKept = 2;

ResourceEstimate estimateResources(const ModelCounts& counts, const OutputPlan& plan);

// What the limits resolve to [B]: memory_limit_GiB or (0) the physical memory;
// disk_limit_GiB (0: none) and the free space at out_dir (its nearest existing parent).
struct ResourceLimits {
  double memory = 0, disk = 0, disk_free = 0;
  std::string memory_source, disk_source;  // "limits.memory_limit_GiB = 2.0", "the machine's physical memory"
};
ResourceLimits resolveLimits(double memory_limit_GiB, double disk_limit_GiB, const std::filesystem::path& out_dir);

// "" when the estimate fits, else one line: what is needed, the limit and its source,
// and what to change.
std::string checkResources(const ResourceEstimate& e, const ResourceLimits& l);

}  // namespace rw
