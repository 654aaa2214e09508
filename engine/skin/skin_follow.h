// Skin follow (thesis 4.5.1): after a connection deformed a part's bones, each skin vertex moves
// by the displacement of its closest point on the bones. The binding is made against the
// reference bones (the part's bones before the connection): for each skin vertex, the closest
// point over all bones, as (bone, triangle, barycentrics). The same bone, triangle and weights
// evaluated on the current bones give the point's new place; the difference is the vertex's
// displacement. Only the position of the bone point counts, not its rotation: changes of
// orientation at a joint slide under the skin instead of dragging it (the thesis' argument).
//
// Two border rules before the displacements are applied:
//  - static vertices (borders already connected to another part) get zero displacement;
//  - rigid borders (the in part's border when its vertebrae shifted) move as a whole by the
//    displacement of largest magnitude among their vertices, so the loop keeps its shape.
// A vertex in both lists stays static.
//
// Preconditions (checked; a failure changes nothing and sets stats.error): reference[i] and
// current[i] are the same bone, with the same vertex count and the same triangles.
// Cost: MeshQuery build O(T log T) over the bone triangles, then O(V log T) queries run in
// parallel (TBB); results do not depend on the thread count. Never throws, never prints.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/mesh.h"
#include "engine/part.h"

namespace bm {

// One skin vertex's anchor on the reference bones.
struct BoneAnchor {
  bool bound = false;        // false: no bone within maxBindDistance; the vertex does not move
  std::uint32_t bone = 0;    // index into the bone lists
  std::uint32_t triangle = 0;
  glm::vec3 barycentric{0};  // weights of the triangle's vertices 0, 1, 2
  float distance = 0;        // skin vertex to anchor, metres (at bind time)
};

struct SkinBinding {
  std::vector<BoneAnchor> anchors;  // one per skin vertex
  std::string error;                // non-empty when the binding could not be made
  bool ok() const { return error.empty(); }
};

// Binds every skin position to its closest point on `reference` (one query geometry per bone).
SkinBinding bindSkin(const std::vector<glm::vec3>& skin, const std::vector<const TriMesh*>& reference,
                     float maxBindDistance = std::numeric_limits<float>::infinity());

// The binding of `asset`'s skin to all its bones, in asset space, made on first use and kept in
// asset.cache. The closest point is unchanged by a rigid move or a uniform scale, so it binds
// any part that is still its asset as placed (engine/skin/skin_stage.cpp checks that).
std::shared_ptr<const SkinBinding> assetBinding(const PartAsset& asset);

// Per skin vertex: anchor on `current` minus anchor on `reference` (zero for unbound vertices).
// Empty with `error` set when the bone lists do not match the binding.
std::vector<glm::vec3> boneDisplacements(const SkinBinding& binding,
                                         const std::vector<const TriMesh*>& reference,
                                         const std::vector<const TriMesh*>& current,
                                         std::string* error = nullptr);

struct SkinFollowOptions {
  std::vector<std::uint32_t> staticVertices;              // displacement forced to zero
  std::vector<std::vector<std::uint32_t>> rigidBorders;   // each moves by its largest displacement
  float maxBindDistance = std::numeric_limits<float>::infinity();
  float movedThreshold = 1e-7f;  // metres; a vertex "moved" when its displacement is longer
};

struct SkinFollowStats {
  int verticesMoved = 0;
  int verticesUnbound = 0;
  float maxDisplacement = 0;  // metres
  double milliseconds = 0;
  std::string error;          // non-empty: nothing was moved
};

// Binds, computes the displacements, applies the border rules and moves the skin (bumps version).
// With `binding` given (made for this skin and `reference`, e.g. assetBinding), it is used instead
// of binding anew.
SkinFollowStats followBones(QuadMesh& skin, const std::vector<const TriMesh*>& reference,
                            const std::vector<const TriMesh*>& current,
                            const SkinFollowOptions& options = {}, const SkinBinding* binding = nullptr);

}  // namespace bm
