// Skin follow (contract in skin_follow.h).
#include "engine/skin/skin_follow.h"

#include <chrono>

#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "engine/query/mesh_query.h"
#include "engine/skin/skin_graph.h"

namespace bm {

SkinBinding bindSkin(const std::vector<glm::vec3>& skin, const std::vector<const TriMesh*>& reference,
                     float maxBindDistance) {
  SkinBinding b;
  b.anchors.assign(skin.size(), BoneAnchor{});
  std::vector<MeshQueryInput> inputs;
  inputs.reserve(reference.size());
  bool anyTriangle = false;
  for (std::size_t i = 0; i < reference.size(); ++i) {
    if (!reference[i]) {
      b.error = "reference bone " + std::to_string(i) + " is missing";
      return b;
    }
    inputs.push_back({&reference[i]->positions, &reference[i]->triangles});
    anyTriangle = anyTriangle || !reference[i]->triangles.empty();
  }
  if (!anyTriangle) return b;  // nothing to bind to: every vertex stays unbound
  std::string err;
  auto query = MeshQuery::build(inputs, &err);
  if (!query) {
    b.error = "cannot build the bone query: " + err;
    return b;
  }
  const std::vector<ClosestPoint> cps = query->closest(skin, maxBindDistance);
  for (std::size_t v = 0; v < skin.size(); ++v) {
    const ClosestPoint& c = cps[v];
    if (!c.found) continue;
    b.anchors[v] = {true, c.geometry, c.triangle, c.barycentric, c.distance};
  }
  return b;
}

namespace {

glm::vec3 anchorPoint(const TriMesh& m, const BoneAnchor& a) {
  const auto& t = m.triangles[a.triangle];
  return m.positions[t[0]] * a.barycentric.x + m.positions[t[1]] * a.barycentric.y +
         m.positions[t[2]] * a.barycentric.z;
}

std::string checkBones(const std::vector<const TriMesh*>& reference,
                       const std::vector<const TriMesh*>& current) {
  if (reference.size() != current.size())
    return "reference and current bone lists differ in length (" + std::to_string(reference.size()) +
           " vs " + std::to_string(current.size()) + ")";
  for (std::size_t i = 0; i < reference.size(); ++i) {
    if (!reference[i] || !current[i]) return "bone " + std::to_string(i) + " is missing";
    if (reference[i]->positions.size() != current[i]->positions.size() ||
        reference[i]->triangles != current[i]->triangles)
      return "bone " + std::to_string(i) + ": current mesh has another topology than the reference";
  }
  return {};
}

}  // namespace

std::vector<glm::vec3> boneDisplacements(const SkinBinding& binding,
                                         const std::vector<const TriMesh*>& reference,
                                         const std::vector<const TriMesh*>& current,
                                         std::string* error) {
  std::string err = checkBones(reference, current);
  for (const BoneAnchor& a : binding.anchors) {
    if (!err.empty()) break;
    if (a.bound && (a.bone >= reference.size() || a.triangle >= reference[a.bone]->triangles.size()))
      err = "binding refers to a bone or triangle that does not exist";
  }
  if (!err.empty()) {
    if (error) *error = err;
    return {};
  }
  std::vector<glm::vec3> d(binding.anchors.size(), glm::vec3(0.0f));
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, d.size(), 512),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t v = r.begin(); v != r.end(); ++v) {
                        const BoneAnchor& a = binding.anchors[v];
                        if (!a.bound) continue;
                        d[v] = anchorPoint(*current[a.bone], a) - anchorPoint(*reference[a.bone], a);
                      }
                    });
  return d;
}

std::shared_ptr<const SkinBinding> assetBinding(const PartAsset& asset) {
  std::lock_guard<std::mutex> lock(asset.cache.mutex);
  if (!asset.cache.skinBinding) {
    std::vector<const TriMesh*> bones;
    for (const Bone& b : asset.bones) bones.push_back(&b.mesh);
    asset.cache.skinBinding = std::make_shared<const SkinBinding>(bindSkin(asset.skin.positions, bones));
  }
  return asset.cache.skinBinding;
}

SkinFollowStats followBones(QuadMesh& skin, const std::vector<const TriMesh*>& reference,
                            const std::vector<const TriMesh*>& current,
                            const SkinFollowOptions& options, const SkinBinding* given) {
  const auto t0 = std::chrono::steady_clock::now();
  SkinFollowStats stats;
  const std::size_t n = skin.positions.size();
  auto inRange = [&](const std::vector<std::uint32_t>& list) {
    for (std::uint32_t v : list)
      if (v >= n) return false;
    return true;
  };
  if (!inRange(options.staticVertices)) stats.error = "a static vertex index is out of range";
  for (const auto& loop : options.rigidBorders)
    if (!inRange(loop)) stats.error = "a rigid border vertex index is out of range";
  if (stats.error.empty()) stats.error = checkBones(reference, current);
  if (!stats.error.empty()) {
    stats.milliseconds = skin::millisecondsSince(t0);
    return stats;
  }
  SkinBinding made;
  if (!given || given->anchors.size() != n) made = bindSkin(skin.positions, reference, options.maxBindDistance);
  const SkinBinding& binding = given && given->anchors.size() == n ? *given : made;
  if (!binding.ok()) {
    stats.error = binding.error;
    stats.milliseconds = skin::millisecondsSince(t0);
    return stats;
  }
  std::vector<glm::vec3> d = boneDisplacements(binding, reference, current, &stats.error);
  if (!stats.error.empty()) {
    stats.milliseconds = skin::millisecondsSince(t0);
    return stats;
  }
  for (const BoneAnchor& a : binding.anchors) stats.verticesUnbound += a.bound ? 0 : 1;

  // Rigid borders keep their shape: every vertex takes the loop's longest displacement (the
  // first one in loop order on ties, so the result is deterministic).
  for (const auto& loop : options.rigidBorders) {
    glm::vec3 longest(0.0f);
    float best = -1.0f;
    for (std::uint32_t v : loop) {
      const float l = glm::dot(d[v], d[v]);
      if (l > best) {
        best = l;
        longest = d[v];
      }
    }
    for (std::uint32_t v : loop) d[v] = longest;
  }
  for (std::uint32_t v : options.staticVertices) d[v] = glm::vec3(0.0f);

  for (std::size_t v = 0; v < n; ++v) {
    const float l = glm::length(d[v]);
    if (l > options.movedThreshold) ++stats.verticesMoved;
    if (l > stats.maxDisplacement) stats.maxDisplacement = l;
    skin.positions[v] += d[v];
  }
  ++skin.version;
  stats.milliseconds = skin::millisecondsSince(t0);
  return stats;
}

}  // namespace bm
