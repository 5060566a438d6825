// The only file that talks to Embree. Walkthrough of its life cycle:
//   device -> scene -> one triangle geometry (index + float4 vertex buffers)
//   -> commit -> point queries (many threads) -> on moving vertices: rewrite the
//   vertex buffer, mark it updated, commit geometry and scene (serial) -> release.
// Embree only culls: its callback is handed every triangle whose box overlaps the
// query sphere, and decides membership with an exact double-precision distance from
// NodeState, so the float copy can never change a result.
#include "kernels/contact/contact_search.hpp"

#include <embree3/rtcore.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rw {

std::string embreeVersion() {
  return std::to_string(RTC_VERSION_MAJOR) + "." + std::to_string(RTC_VERSION_MINOR) + "." +
         std::to_string(RTC_VERSION_PATCH);
}

namespace {

// What one point query needs inside the callback (Embree passes it as userPtr).
struct QueryState {
  const double* x;
  const double* y;
  const double* z;
  const std::int32_t* tri;  // 3 global node ids per triangle
  double p[3];              // slave position [m]
  double r2;                // exact radius squared [m^2]
  std::vector<std::int32_t>* out;
};

bool collectFace(RTCPointQueryFunctionArguments* args) {
  QueryState& q = *static_cast<QueryState*>(args->userPtr);
  const std::int32_t* t = q.tri + 3 * static_cast<std::size_t>(args->primID);
  const double a[3] = {q.x[t[0]], q.y[t[0]], q.z[t[0]]};
  const double b[3] = {q.x[t[1]], q.y[t[1]], q.z[t[1]]};
  const double c[3] = {q.x[t[2]], q.y[t[2]], q.z[t[2]]};
  if (contact::closestPointOnTriangle(q.p, a, b, c).dist2 <= q.r2)
    q.out->push_back(static_cast<std::int32_t>(args->primID >> 1));  // triangle -> face
  return false;  // the radius is never changed: we want every face within it
}

void throwOnEmbreeError(RTCDevice device, const char* what) {
  const RTCError e = rtcGetDeviceError(device);
  if (e != RTC_ERROR_NONE)
    throw std::runtime_error(std::string("contact search: Embree error ") + std::to_string(int(e)) + " in " + what);
}

}  // namespace

struct ContactSearch::Impl {
  BvhUpdate mode;
  std::vector<std::int32_t> vertex_node;  // local vertex -> node id
  std::vector<std::int32_t> tri_node;     // 3 node ids per triangle (double-precision distances)
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  RTCGeometry geom = nullptr;
  float* vertices = nullptr;  // owned by Embree: 4 floats per vertex
  double lo[3], hi[3];        // box of the surface at the last update [m]
  double slack = 0.0;         // float rounding allowance added to Embree's radius [m]
  bool updated = false;
  struct alignas(64) ThreadFaces {  // one cache line apart: push_back writes the header
    std::vector<std::int32_t> faces;
  };
  std::vector<ThreadFaces> thread_faces;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

ContactSearch::ContactSearch(std::span<const contact::Quad> quads, std::size_t node_count, BvhUpdate mode)
    : impl_(std::make_unique<Impl>()) {
  if (quads.empty()) throw std::invalid_argument("contact search: the master surface has no faces");
  for (std::size_t q = 0; q < quads.size(); ++q)
    for (std::int32_t n : quads[q])
      if (n < 0 || static_cast<std::size_t>(n) >= node_count)
        throw std::invalid_argument("contact search: face " + std::to_string(q) + " has node " + std::to_string(n) +
                                    ", expected in [0, " + std::to_string(node_count) + ")");
  Impl& s = *impl_;
  s.mode = mode;
  s.vertex_node = contact::quadNodes(quads);
  std::vector<std::int32_t> local(node_count, -1);
  for (std::size_t v = 0; v < s.vertex_node.size(); ++v) local[s.vertex_node[v]] = static_cast<std::int32_t>(v);

  // One device per search with one build thread: BVH updates run between OpenMP regions
  // whose idle workers still spin, and a TBB team would compete with them for the cores.
  // Errors are polled after each call.
  // Scene quality LOW in both modes: REFIT is honoured only there, and for a rebuild the
  // fast (Morton) builder beat MEDIUM by 1.5-5x on our surfaces (bench_contact.cpp).
  s.device = rtcNewDevice("threads=1");
  if (!s.device) throw std::runtime_error("contact search: rtcNewDevice failed");
  s.scene = rtcNewScene(s.device);
  rtcSetSceneFlags(s.scene, RTC_SCENE_FLAG_DYNAMIC);
  rtcSetSceneBuildQuality(s.scene, RTC_BUILD_QUALITY_LOW);
  s.geom = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetGeometryBuildQuality(s.geom, mode == BvhUpdate::kRefit ? RTC_BUILD_QUALITY_REFIT : RTC_BUILD_QUALITY_LOW);

  // Index buffer: triangle 2q+k is kQuadTriangle[k] of quad q, in local vertex ids.
  const std::size_t nt = 2 * quads.size();
  auto* idx = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(s.geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), nt));
  // Vertex buffer: float3 in a float4 stride, so the last vertex is readable with a 16-byte load.
  s.vertices = static_cast<float*>(rtcSetNewGeometryBuffer(s.geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                           4 * sizeof(float), s.vertex_node.size()));
  throwOnEmbreeError(s.device, "buffer allocation");
  s.tri_node.resize(3 * nt);
  for (std::size_t q = 0; q < quads.size(); ++q)
    for (int k = 0; k < 2; ++k)
      for (int c = 0; c < 3; ++c) {
        const std::int32_t n = quads[q][contact::kQuadTriangle[k][c]];
        idx[3 * (2 * q + k) + c] = static_cast<unsigned>(local[n]);
        s.tri_node[3 * (2 * q + k) + c] = n;
      }
  std::fill(s.vertices, s.vertices + 4 * s.vertex_node.size(), 0.0f);
  rtcAttachGeometry(s.scene, s.geom);
  rtcReleaseGeometry(s.geom);  // the scene keeps it alive
  throwOnEmbreeError(s.device, "scene set-up");
}

ContactSearch::~ContactSearch() = default;

std::size_t ContactSearch::faceCount() const { return impl_->tri_node.size() / 6; }
BvhUpdate ContactSearch::mode() const { return impl_->mode; }

void ContactSearch::update(const NodeState& nodes) {
  Impl& s = *impl_;
  double amax = 0.0;
  for (int k = 0; k < 3; ++k) s.lo[k] = std::numeric_limits<double>::infinity(), s.hi[k] = -s.lo[k];
  for (std::size_t v = 0; v < s.vertex_node.size(); ++v) {
    const std::int32_t n = s.vertex_node[v];
    const double p[3] = {nodes.x[n], nodes.y[n], nodes.z[n]};
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(p[k]))
        throw std::invalid_argument("contact search: node " + std::to_string(n) + " has a non-finite position");
      s.vertices[4 * v + k] = static_cast<float>(p[k]);
      s.lo[k] = std::min(s.lo[k], p[k]), s.hi[k] = std::max(s.hi[k], p[k]);
      amax = std::max(amax, std::abs(p[k]));
    }
  }
  // Rounding to float moves a vertex or the query point by <= 2^-24 |x| per axis;
  // 64 ulps of the largest coordinate covers both and Embree's own float box tests.
  s.slack = 64.0 * std::ldexp(1.0, -24) * amax;
  rtcUpdateGeometryBuffer(s.geom, RTC_BUFFER_TYPE_VERTEX, 0);
  rtcCommitGeometry(s.geom);
  rtcCommitScene(s.scene);
  throwOnEmbreeError(s.device, "commit");
  s.updated = true;
}

void ContactSearch::query(const NodeState& nodes, std::span<const std::int32_t> slaves, double radius,
                          ContactCandidates& out) {
  Impl& s = *impl_;
  if (!s.updated) throw std::logic_error("contact search: query before the first update");
  if (!(radius >= 0.0 && std::isfinite(radius)))
    throw std::invalid_argument("contact search: radius " + std::to_string(radius) + " m, expected finite and >= 0");
  const std::size_t n = slaves.size();
  for (std::int32_t sl : slaves)
    if (sl < 0 || static_cast<std::size_t>(sl) >= nodes.count)
      throw std::invalid_argument("contact search: slave node " + std::to_string(sl) + " out of range");
  const int max_threads = omp_get_max_threads();
  if (s.thread_faces.size() < static_cast<std::size_t>(max_threads)) s.thread_faces.resize(max_threads);
  out.offset.resize(n + 1);
  out.offset[0] = 0;
  const double r2 = radius * radius;
  const float rq = static_cast<float>(radius + s.slack);
  int used_threads = 1;

#pragma omp parallel if (n > 512)
  {
    // Contiguous slave ranges in thread order: concatenating the thread buffers in
    // that order gives the slave order whatever the thread count.
    const int tid = omp_get_thread_num(), nth = omp_get_num_threads();
#pragma omp single
    used_threads = nth;
    const std::size_t lo = n * tid / nth, hi = n * (tid + 1) / nth;
    std::vector<std::int32_t>& buf = s.thread_faces[tid].faces;
    buf.clear();
    QueryState q{nodes.x.data(), nodes.y.data(), nodes.z.data(), s.tri_node.data(), {0, 0, 0}, r2, &buf};
    RTCPointQueryContext ctx;
    for (std::size_t i = lo; i < hi; ++i) {
      const std::int32_t sl = slaves[i];
      q.p[0] = nodes.x[sl], q.p[1] = nodes.y[sl], q.p[2] = nodes.z[sl];
      // Exact cull by the surface's box: no face is nearer than the box.
      double d2 = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double d = std::max({s.lo[k] - q.p[k], 0.0, q.p[k] - s.hi[k]});
        d2 += d * d;
      }
      const std::size_t start = buf.size();
      if (d2 <= r2) {
        RTCPointQuery pq;
        pq.x = static_cast<float>(q.p[0]), pq.y = static_cast<float>(q.p[1]), pq.z = static_cast<float>(q.p[2]);
        pq.time = 0.0f;
        pq.radius = rq;
        rtcInitPointQueryContext(&ctx);
        rtcPointQuery(s.scene, &pq, &ctx, collectFace, &q);
        std::sort(buf.begin() + static_cast<std::ptrdiff_t>(start), buf.end());
        buf.erase(std::unique(buf.begin() + static_cast<std::ptrdiff_t>(start), buf.end()), buf.end());
      }
      out.offset[i + 1] = static_cast<std::int32_t>(buf.size() - start);
    }
  }
  for (std::size_t i = 0; i < n; ++i) out.offset[i + 1] += out.offset[i];
  out.face.resize(static_cast<std::size_t>(out.offset[n]));
  std::size_t pos = 0;
  for (int t = 0; t < used_threads; ++t) {
    const std::vector<std::int32_t>& f = s.thread_faces[t].faces;
    std::copy(f.begin(), f.end(), out.face.begin() + static_cast<std::ptrdiff_t>(pos));
    pos += f.size();
  }
  throwOnEmbreeError(s.device, "point query");
}

}  // namespace rw
