#include "cases/resources/resource_estimate.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <system_error>

namespace rw {

namespace {

constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;

// Rounded up to the SIMD padding of node arrays (8) and the element chunk (64).
double paddedNodes(std::size_t n) { return std::ceil(n / 8.0) * 8.0; }
double paddedElements(const ModelCounts& m) { return m.elements + 64.0 * m.blocks; }

// Checkpoint bytes, the layout of kernels/state_io.cpp and contact_state_io.cpp:
// 12 node arrays (x, v, f, mass scale, inertial and inverse mass), 22 element arrays
// (6 stresses, plastic strain and work, volume, dt factor, 12 hourglass forces), 24 B
// of offsets per rigid member; per contact slave node (each surface node is a slave
// once in two-way contact) 125 B (tangential force, stick energy, last result,
// candidate offset, near index) + 4 B per candidate face, bounded by 4 candidates per
// slave (the search radius is half the shortest edge); 4 KiB of fixed-size fields.
double checkpointBytes(const ModelCounts& m) {
  const double arrays = 8.0 * (12 + 22 * m.blocks + 3 + 6);  // u64 count before each array
  return 4096.0 + 64.0 + arrays + 96.0 * paddedNodes(m.nodes) + 176.0 * paddedElements(m) + 24.0 * m.rigid_members +
         (125.0 + 16.0) * m.contact_nodes;
}

// One VTU field frame (cases/output/vtu_writer.hpp: base64 of the binary arrays, 4/3):
// per node coordinates, displacement, velocity (3 doubles each) and contact pressure
// (1) = 80 B; per element connectivity 32, offset 4, type 1, von Mises and plastic
// strain 16, part and material ids 8 = 61 B; 4 KiB of XML (1.5 KiB measured with
// these 9 arrays).
double fieldFrameBytes(const ModelCounts& m) { return 4096.0 + 4.0 / 3.0 * (80.0 * m.nodes + 61.0 * m.elements); }

std::string gib(double b) {
  char s[32];
  std::snprintf(s, sizeof s, b < 0.095 * kGiB ? "%.3f" : "%.1f", b / kGiB);
  return s;
}

// Whole intervals of `step` in `distance`, robust to 1.7 / 0.05 = 33.99999999999999.
std::size_t intervals(double distance, double step) {
  return static_cast<std::size_t>(std::floor(distance / step * (1.0 + 1e-12)));
}

double physicalMemory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? double(pages) * double(size) : 0.0;
}

}  // namespace

ResourceEstimate estimateResources(const ModelCounts& m, const OutputPlan& c) {
  ResourceEstimate e;
  const double nn = paddedNodes(m.nodes), ne = paddedElements(m);
  // Mesh kept for the outputs: coordinates 24 B per node, connectivity 32 + part and
  // material 8 B per element, node sets and surfaces about 16 B per node.
  e.mesh = 40.0 * m.nodes + 40.0 * m.elements;
  // Domain: node state 104 B (13 doubles), mass scaling 24 B, node-corner list 40 B per
  // node, finalize's scratch 16 B; per element connectivity 32, state 184 (23 doubles),
  // corner forces 192 and the block's input connectivity 32 B; 80 B per spring,
  // 28 B per rigid member.
  e.solver = 184.0 * nn + 440.0 * ne + 80.0 * m.springs + 28.0 * m.rigid_members;
  // Contact: per surface node topology 61 B, Embree vertex 20 B, pass state 124 B,
  // candidates 16 B; per face topology and copies 136 B, Embree triangles and BVH
  // about 184 B; node id -> surface vertex maps 12 B per model node.
  e.contact = 221.0 * m.contact_nodes + 320.0 * m.contact_faces + 12.0 * m.nodes;
  e.checkpoint_file = checkpointBytes(m);
  e.checkpoint_buffers = 3.0 * e.checkpoint_file;  // snapshot, encoded file; on resume file, decoded, backup
  const bool rolling = c.rolling;
  const double distance = rolling ? std::max(0.0, c.distance_m) : 0.0;
  e.history_rows = rolling ? intervals(distance, c.history_interval_m) + 2 : 2;
  e.field_frames = !c.fields ? 0 : rolling ? intervals(distance, c.field_interval_m) + 2 : 1;
  // One frame's arrays (56 B per node, 16 per element) and its encoded file.
  e.output = c.fields ? 56.0 * m.nodes + 16.0 * m.elements + fieldFrameBytes(m) : 0.0;
  const double pixels = double(c.image_width_px) * double(c.image_height_px);
  const bool pictures = c.images && c.fields;
  // Rendering: colour and depth buffers and a PNG row buffer (11 B per pixel), the
  // scene from a field file (about 150 B per node and 60 per element).
  e.pictures = pictures ? 11.0 * pixels + 150.0 * m.nodes + 60.0 * m.elements : 0.0;
  e.base = 96.0 * 1024 * 1024;  // code, libraries (OSMesa, Embree), thread stacks

  // history.csv: 24 columns of at most 24 characters.
  e.history = 576.0 * double(e.history_rows);
  e.fields = double(e.field_frames) * (fieldFrameBytes(m) + 128.0);  // + the .pvd entry
  if (pictures) {
    // PNG at most the raw RGB pixels (+ 1 KiB): 3 views x 3 instants, the weld view
    // and the force plot when rolling (static: 3 views + force); the animation's
    // frames, its GIF (1 B per pixel and frame) and an MP4 bounded by the GIF.
    const double png = 3.0 * pixels + 1024.0;
    e.picture_files = rolling ? 11 : 4;
    e.images = double(e.picture_files) * png;
    if (c.animation) {
      e.picture_files += e.field_frames + 2;
      e.images += double(e.field_frames) * (png + 2.0 * pixels);
    }
  }
  e.checkpoints = (kCheckpointsKept + 1) * e.checkpoint_file;  // kept + the one being written
  e.small_files = 1024.0 * 1024.0;                             // summary.json, case.toml, logs
  return e;
}

std::string ResourceEstimate::describe() const {
  return "memory " + gib(memory()) + " GiB (mesh " + gib(mesh) + ", solver " + gib(solver) + ", contact " +
         gib(contact) + ", checkpoint buffers " + gib(checkpoint_buffers) + ", output " + gib(output + pictures) +
         ", base " + gib(base) + "), disk " + gib(disk()) + " GiB (fields " + gib(fields) + " in " +
         std::to_string(field_frames) + " frames, images " + gib(images) + ", history " + gib(history) +
         ", checkpoints " + gib(checkpoints) + ")";
}

ResourceLimits resolveLimits(double memory_limit_GiB, double disk_limit_GiB, const std::filesystem::path& out_dir) {
  ResourceLimits l;
  if (memory_limit_GiB > 0.0) {
    l.memory = memory_limit_GiB * kGiB;
    l.memory_source = "limits.memory_limit_GiB = " + gib(l.memory);
  } else {
    l.memory = physicalMemory();
    l.memory_source = "the machine's physical memory";
  }
  l.disk = disk_limit_GiB > 0.0 ? disk_limit_GiB * kGiB : 0.0;
  l.disk_source = "limits.disk_limit_GiB = " + gib(l.disk);
  std::filesystem::path p = std::filesystem::absolute(out_dir);
  while (!p.empty() && !std::filesystem::exists(p) && p != p.parent_path()) p = p.parent_path();
  std::error_code ec;
  const auto space = std::filesystem::space(p, ec);
  l.disk_free = ec ? 0.0 : double(space.available);
  return l;
}

std::string checkResources(const ResourceEstimate& e, const ResourceLimits& l) {
  if (l.memory > 0.0 && e.memory() > l.memory)
    return "the case needs about " + gib(e.memory()) + " GiB of memory, above " + l.memory_source + " (" +
           gib(l.memory) + " GiB): " + e.describe() + "; use a coarser mesh (mesh.preset, mesh.contact_size_m) or " +
           "raise limits.memory_limit_GiB";
  if (l.disk > 0.0 && e.disk() > l.disk)
    return "the case would write about " + gib(e.disk()) + " GiB, above " + l.disk_source + " GiB: " + e.describe() +
           "; write fewer field outputs (run.field_interval_m, output.fields, output.animation) or raise "
           "limits.disk_limit_GiB";
  if (e.disk() > l.disk_free)
    return "the case would write about " + gib(e.disk()) + " GiB, but only " + gib(l.disk_free) +
           " GiB are free where the output goes: " + e.describe() +
           "; free space, choose another --out or write fewer field outputs (run.field_interval_m, output.fields)";
  return "";
}

}  // namespace rw
