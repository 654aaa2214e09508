#include "engine/query/mesh_query.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>

#include <embree3/rtcore.h>
#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace bm {
namespace {

// One Embree device for the process; Embree devices are thread-safe.
RTCDevice device() {
  static RTCDevice d = rtcNewDevice("verbose=0");
  return d;
}

std::string deviceErrorText() {
  switch (rtcGetDeviceError(device())) {
    case RTC_ERROR_NONE: return "no error";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
    default: return "unknown Embree error";
  }
}

bool usable(const glm::vec3& p) {
  return std::fabs(p.x) <= kMaxQueryCoordinate && std::fabs(p.y) <= kMaxQueryCoordinate &&
         std::fabs(p.z) <= kMaxQueryCoordinate;  // false for NaN too
}

// Why the geometry cannot go into a scene; empty when it can.
std::string geometryProblem(const std::vector<glm::vec3>& positions,
                            const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  for (size_t i = 0; i < positions.size(); ++i)
    if (!usable(positions[i]))
      return "vertex " + std::to_string(i) + " is not finite or beyond " + std::to_string(double(kMaxQueryCoordinate)) +
             " m";
  for (const auto& t : triangles)
    for (std::uint32_t v : t)
      if (v >= positions.size()) return "triangle index out of range";
  return {};
}

}  // namespace

glm::vec3 closestPointOnTriangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                                 const glm::vec3& c, glm::vec3* bary) {
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  auto out = [&](float u, float v, float w) {
    if (bary) *bary = {u, v, w};
    return a * u + b * v + c * w;
  };
  if (d1 <= 0 && d2 <= 0) return out(1, 0, 0);
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return out(0, 1, 0);
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const float v = d1 / (d1 - d3);
    return out(1 - v, v, 0);
  }
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return out(0, 0, 1);
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const float w = d2 / (d2 - d6);
    return out(1 - w, 0, w);
  }
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const float w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return out(0, 1 - w, w);
  }
  const float denom = va + vb + vc;
  if (!(std::fabs(denom) > 0)) return out(1, 0, 0);  // degenerate triangle
  const float v = vb / denom, w = vc / denom;
  return out(1 - v - w, v, w);
}

struct MeshQueryAccess {
  struct Search {
    const MeshQuery* q;
    ClosestPoint best;
  };
  static bool pointQuery(RTCPointQueryFunctionArguments* args) {
    auto* s = static_cast<Search*>(args->userPtr);
    const auto& g = s->q->geometries_[args->geomID];
    const auto& t = g.triangles[args->primID];
    glm::vec3 p(args->query->x, args->query->y, args->query->z);
    glm::vec3 bary;
    glm::vec3 c = closestPointOnTriangle(p, g.positions[t[0]], g.positions[t[1]], g.positions[t[2]], &bary);
    float d = glm::length(c - p);
    // Ties go to the lowest (geometry, triangle) so results do not depend on traversal order.
    bool better = d < s->best.distance ||
                  (d == s->best.distance && s->best.found &&
                   (args->geomID < s->best.geometry ||
                    (args->geomID == s->best.geometry && args->primID < s->best.triangle)));
    if (!better) return false;
    s->best = {true, args->geomID, args->primID, bary, c, d};
    if (d < args->query->radius) {
      args->query->radius = d;
      return true;
    }
    return false;
  }
};

std::unique_ptr<MeshQuery> MeshQuery::build(const TriMesh& mesh, std::string* error) {
  return build({MeshQueryInput{&mesh.positions, &mesh.triangles}}, error);
}

std::unique_ptr<MeshQuery> MeshQuery::build(const std::vector<MeshQueryInput>& inputs,
                                            std::string* error) {
  std::unique_ptr<MeshQuery> q(new MeshQuery());
  RTCDevice dev = device();
  if (!dev) {
    if (error) *error = "Embree could not start: " + deviceErrorText();
    return nullptr;
  }
  RTCScene scene = rtcNewScene(dev);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_MEDIUM);
  // Context filters: crossings() collects every hit along a ray in one traversal.
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  q->scene_ = scene;
  q->geometries_.reserve(inputs.size());
  for (const MeshQueryInput& in : inputs) {
    Geometry g;
    if (in.positions) g.positions = *in.positions;
    if (in.triangles) g.triangles = *in.triangles;
    if (std::string why = geometryProblem(g.positions, g.triangles); !why.empty()) {
      if (error) *error = "geometry " + std::to_string(q->geometries_.size()) + ": " + why;
      return nullptr;
    }
    RTCGeometry geom = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
    // Embree allocates its own (padded) copies; an empty geometry still gets one element so the
    // geometry ids stay aligned with the input order.
    size_t nv = std::max<size_t>(1, g.positions.size());
    auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                           RTC_FORMAT_FLOAT3, 3 * sizeof(float), nv));
    auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), g.triangles.size()));
    if (!vb || (!ib && !g.triangles.empty())) {
      rtcReleaseGeometry(geom);
      if (error) *error = "Embree could not allocate geometry: " + deviceErrorText();
      return nullptr;
    }
    std::memset(vb, 0, nv * 3 * sizeof(float));
    if (!g.positions.empty()) std::memcpy(vb, g.positions.data(), g.positions.size() * sizeof(glm::vec3));
    if (!g.triangles.empty()) std::memcpy(ib, g.triangles.data(), g.triangles.size() * 3 * sizeof(unsigned));
    rtcCommitGeometry(geom);
    rtcAttachGeometry(scene, geom);
    rtcReleaseGeometry(geom);
    q->geometries_.push_back(std::move(g));
  }
  rtcCommitScene(scene);
  if (rtcGetDeviceError(dev) != RTC_ERROR_NONE) {
    if (error) *error = "Embree scene build failed: " + deviceErrorText();
    return nullptr;
  }
  return q;
}

MeshQuery::~MeshQuery() {
  if (scene_) rtcReleaseScene(static_cast<RTCScene>(scene_));
}

ClosestPoint MeshQuery::closest(const glm::vec3& p, float maxDistance) const {
  if (!usable(p) || std::isnan(maxDistance)) return {};
  MeshQueryAccess::Search s{this, {}};
  RTCPointQuery query;
  query.x = p.x;
  query.y = p.y;
  query.z = p.z;
  query.time = 0;
  query.radius = std::isfinite(maxDistance) ? maxDistance : std::numeric_limits<float>::max();
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  rtcPointQuery(static_cast<RTCScene>(scene_), &query, &ctx, &MeshQueryAccess::pointQuery, &s);
  if (s.best.found && s.best.distance > maxDistance) return {};
  return s.best;
}

std::vector<ClosestPoint> MeshQuery::closest(const std::vector<glm::vec3>& points,
                                             float maxDistance) const {
  std::vector<ClosestPoint> out(points.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, points.size(), 256),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t i = r.begin(); i != r.end(); ++i) out[i] = closest(points[i], maxDistance);
                    });
  return out;
}

namespace {

// A ray from `origin` along unit `d` over [tNear, tFar], with no hit yet.
RTCRayHit rayHit(const glm::vec3& origin, const glm::vec3& d, float tNear, float tFar) {
  RTCRayHit rh;
  rh.ray.org_x = origin.x, rh.ray.org_y = origin.y, rh.ray.org_z = origin.z;
  rh.ray.dir_x = d.x, rh.ray.dir_y = d.y, rh.ray.dir_z = d.z;
  rh.ray.tnear = tNear;
  rh.ray.tfar = std::isfinite(tFar) ? tFar : std::numeric_limits<float>::infinity();
  rh.ray.time = 0;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

}  // namespace

RayHit MeshQuery::intersect(const glm::vec3& origin, const glm::vec3& direction, float tNear,
                            float tFar) const {
  if (!usable(origin) || !usable(direction) || std::isnan(tNear) || std::isnan(tFar)) return {};
  float len = glm::length(direction);
  if (!(len > 0) || !std::isfinite(len)) return {};
  glm::vec3 d = direction / len;
  tNear = std::max(tNear, 0.0f);
  if (!(tNear <= kMaxQueryCoordinate) || tFar < tNear) return {};
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh = rayHit(origin, d, tNear, tFar);
  rtcIntersect1(static_cast<RTCScene>(scene_), &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return {};
  RayHit h;
  h.hit = true;
  h.geometry = rh.hit.geomID;
  h.triangle = rh.hit.primID;
  h.t = rh.ray.tfar;
  h.point = origin + d * h.t;
  const auto& g = geometries_[h.geometry];
  const auto& t = g.triangles[h.triangle];
  glm::vec3 n = glm::cross(g.positions[t[1]] - g.positions[t[0]], g.positions[t[2]] - g.positions[t[0]]);
  float nl = glm::length(n);
  h.normal = nl > 0 ? n / nl : glm::vec3(0);
  return h;
}

namespace {

// Hits closer than this (relative to 1 + t) along a ray are one place on it: a ray through a
// shared edge or vertex meets two or more triangles there, their t apart by float rounding (seen:
// 4e-6 at t = 1.8), all facing the ray alike on a consistently oriented surface (one crossing).
// Hits this close that face opposite ways are an entry and an exit through a sliver of skin
// (seen: 10 micrometres where a cap fan meets a fold), or a touch of a fold's edge: two.
constexpr float kSameCrossing = 1e-5f;
// The restarting count starts its next query this far (relative) past each hit.
constexpr float kRestartPast = 1e-6f;
// Hits collected per ray in one traversal; a ray through more layers of skin than this is
// counted by restarting after each hit instead.
constexpr int kMaxCollected = 64;

struct CrossingContext {
  RTCIntersectContext base;  // first: Embree hands back a pointer to it
  int count = 0;
  bool overflow = false;
  glm::vec3 direction{0};  // the ray's, to tell which way each hit triangle faces
  struct Hit {
    float t;
    unsigned geometry, triangle;
    bool front;  // the ray leaves through the triangle's CCW front (its normal along the ray)
  } hits[kMaxCollected];
};

// Records the hit and rejects it, so the traversal goes on to every other hit along the ray.
void collectHit(const RTCFilterFunctionNArguments* args) {
  auto* c = reinterpret_cast<CrossingContext*>(const_cast<RTCIntersectContext*>(args->context));
  if (args->valid[0] == 0) return;
  args->valid[0] = 0;
  if (c->count == kMaxCollected) {
    c->overflow = true;
    return;
  }
  const glm::vec3 ng(RTCHitN_Ng_x(args->hit, args->N, 0), RTCHitN_Ng_y(args->hit, args->N, 0),
                    RTCHitN_Ng_z(args->hit, args->N, 0));
  c->hits[c->count++] = {RTCRayN_tfar(args->ray, args->N, 0), RTCHitN_geomID(args->hit, args->N, 0),
                         RTCHitN_primID(args->hit, args->N, 0), glm::dot(ng, c->direction) > 0};
}

}  // namespace

int MeshQuery::crossingsByRestart(const glm::vec3& origin, const glm::vec3& direction) const {
  return countByRestart(origin, direction).crossings;
}

MeshQuery::RayCount MeshQuery::countAlong(const glm::vec3& origin, const glm::vec3& direction) const {
  if (!usable(origin) || !usable(direction)) return {};
  const float len = glm::length(direction);
  if (!(len > 0) || !std::isfinite(len)) return {};
  const glm::vec3 d = direction / len;
  CrossingContext ctx;
  rtcInitIntersectContext(&ctx.base);
  ctx.base.filter = &collectHit;
  ctx.direction = d;
  RTCRayHit rh = rayHit(origin, d, 0, std::numeric_limits<float>::infinity());
  rtcIntersect1(static_cast<RTCScene>(scene_), &ctx.base, &rh);
  if (ctx.overflow) return countByRestart(origin, direction);
  // Hits within kSameCrossing of a cluster's first one are one place on the ray: where they all
  // face one way the ray crosses there once (through a shared edge or vertex); where they face
  // both ways, twice (in and out through a sliver, or touching a fold's edge: no change of side).
  auto* end = ctx.hits + ctx.count;
  std::sort(ctx.hits, end, [](const auto& a, const auto& b) {
    return a.t != b.t ? a.t < b.t : (a.geometry != b.geometry ? a.geometry < b.geometry : a.triangle < b.triangle);
  });
  RayCount n;
  for (auto* h = ctx.hits; h != end;) {
    const float until = h->t + kSameCrossing * (1.0f + h->t);
    bool front = false, back = false;
    for (; h != end && h->t < until; ++h) (h->front ? front : back) = true;
    n.crossings += int(front) + int(back);
    n.winding += int(front) - int(back);
  }
  return n;
}

MeshQuery::RayCount MeshQuery::countByRestart(const glm::vec3& origin, const glm::vec3& direction) const {
  RayCount n;
  float t = 0;
  for (int guard = 0; guard < 4096; ++guard) {
    RayHit h = intersect(origin, direction, t);
    if (!h.hit) break;
    ++n.crossings;
    n.winding += glm::dot(h.normal, direction) > 0 ? 1 : -1;
    t = h.t + kRestartPast * (1.0f + h.t);
  }
  return n;
}

int MeshQuery::crossings(const glm::vec3& origin, const glm::vec3& direction) const {
  return countAlong(origin, direction).crossings;
}

int MeshQuery::winding(const glm::vec3& origin, const glm::vec3& direction) const {
  // The traversal's facing is Embree's geometric normal, the restart's the CCW front: the same
  // up to one sign for the whole surface, so only whether the sum is zero is compared.
  return countAlong(origin, direction).winding;
}

const std::array<glm::vec3, 3>& MeshQuery::insideDirections() {
  // Irrational-looking directions make it unlikely for a ray to run along an edge. The set is
  // its own mirror image in the x = 0 plane (the first two mirror each other, the third lies in
  // it), so a point mirrored in an animal's midplane gets the mirrored answer: the two sides of
  // a symmetric creature are pushed alike. A point on the midplane never needs the third, whose
  // ray would run along the midplane's edges: its first two rays mirror each other and agree.
  static const std::array<glm::vec3, 3> dirs = {glm::normalize(glm::vec3(0.5773f, 0.6123f, 0.5401f)),
                                                glm::normalize(glm::vec3(-0.5773f, 0.6123f, 0.5401f)),
                                                glm::normalize(glm::vec3(0.0f, -0.9012f, 0.3785f))};
  return dirs;
}

bool MeshQuery::inside(const glm::vec3& p) const {
  const std::array<glm::vec3, 3>& dirs = insideDirections();
  // Majority of three: when the first two agree the third cannot change the outcome.
  const bool a = winding(p, dirs[0]) != 0, b = winding(p, dirs[1]) != 0;
  if (a == b) return a;
  return winding(p, dirs[2]) != 0;
}

}  // namespace bm
