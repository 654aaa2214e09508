// Skin weights for the rig (issue 14 item 2): every vertex of the welded skin weighted to at most
// four joints, by bone heat diffusion over the surface (Baran and Popovic 2007, "Automatic rigging
// and animation of 3D characters"), restricted by the parts.
//
// Method:
//  1. Each vertex belongs to the parts whose quads use it (a seam vertex to both). Its heat
//     source is the nearest joint (distance to the joint's head-tail segment) among the joints
//     of its own parts, so a belly vertex beside the thigh takes the pelvis or a lumbar, never
//     the femur, and the leg's skin takes its leg's bones.
//  2. For each joint j, solve (L + A H) w_j = A H p_j over the whole surface: L the surface's
//     Laplacian (the stiffness of the quad edges, each weighted by its two quads' area over its
//     length squared, exact for a grid of rectangles and never negative, so the weights stay in
//     [0, 1] and sum to 1 at every vertex), A the vertex areas, H = kHeat / d^2 with d the
//     vertex's distance to its source joint but at least half its mean edge length (the blend
//     between two sources is about d wide: where the skin lies closer to its bone than that, as
//     a claw's sheath does, it would end within one edge), p_j = 1 where j is the source. The heat spreads
//     across seams and along the surface, not through the air: two legs side by side exchange
//     none except over the belly, and a finger none with the next finger but round the web.
//  3. A joint may weigh only on the vertices of its own part and of the parts bordering it (a
//     femur on the thigh, the abdomen and the lower leg), and not on a seam vertex of any other
//     part (the right hip's ring is the right thigh's too), so no weight reaches the other leg,
//     the tail or the head however the heat ran. So that this cut leaves no crease, a joint's
//     weight fades in smoothly over a skin's thickness (the mean distance of its part's skin
//     to its bones) of surface path away from the vertices it may not weigh on. Then each vertex
//     keeps its four largest weights, drops those under kMinWeight times its largest and is
//     normalised to sum to 1.
//  4. The blend across each helper joint's joint (joints.h: an elbow, knee, wrist or ankle) goes
//     to the helper: of a vertex's weight a on the joint's parent and b on the joint and below
//     it, min(a, b) from each side, so the middle of the bend turns with the helper alone (half
//     the bend); on the joint's side the bend's skin turns with the joint, not with its children
//     (what stays there on a finger or toe joint goes to the joint, in full once a quarter of the
//     vertex's bend weight is on the parent); then the four largest are kept and normalised
//     again. Helpers are no heat source.
// One sparse Cholesky factorisation (Eigen's SimplicialLDLT) and one solve per source joint;
// deterministic (no threads, a fixed order), 12-25 ms for an example creature's cage
// (docs/performance.md).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/rig/joints.h"
#include "engine/skin/merge.h"

namespace bm {

inline constexpr int kMaxInfluences = 4;  // glTF's JOINTS_0 / WEIGHTS_0, what every engine reads
// Heat strength against diffusion; Baran and Popovic's value, which puts the falloff between two
// bones at about their distance from the skin.
inline constexpr double kHeat = 1.0;
// Weights smaller than this times a vertex's largest are dropped before normalising: one percent moves the skin by a hundredth of
// the joint's motion, below what shows, and keeps joints from weighing on far-off skin.
inline constexpr float kMinWeight = 0.01f;

struct VertexWeights {
  std::array<std::uint16_t, kMaxInfluences> joint{};  // Rig::joints indices; unused: 0
  std::array<float, kMaxInfluences> weight{};         // largest first; unused: 0; the used sum to 1
  int count = 0;
};

struct SkinWeights {
  std::vector<VertexWeights> vertices;  // one per surface vertex
  std::string error;                    // non-empty: no weights (no rig, an empty skin, a group that is not a slot)
  bool ok() const { return error.empty(); }
};

// `surface`'s groups must be named after slots (mergeCreature, exportSurface). A vertex used by no
// quad takes its nearest joint alone.
SkinWeights computeSkinWeights(const Rig& rig, const MergedSurface& surface);

// `weights` of `parent`'s vertices carried to one Catmull-Clark level of it, in the subdivided
// mesh's vertex order (engine/skin/subdivide.h: the original vertices, then one edge point per
// edge by (smaller, larger) index, then one face point per quad): an original vertex keeps its
// weights, an edge point takes the mean of its edge's two, a face point the mean of its quad's
// four, then the four largest are kept and normalised as above. So a smooth export has its cage's
// weights, spread linearly, as its UVs are (engine/skin/export_surface.h), at the cage's cost.
SkinWeights subdivideWeights(const QuadMesh& parent, const SkinWeights& weights);

// The weights of the export surface made from `cage` at `levels` smoothing levels
// (engine/skin/export_surface.h): computeSkinWeights on the cage, then subdivideWeights per level.
SkinWeights smoothSkinWeights(const Rig& rig, const MergedSurface& cage, int levels);

// The slots whose quads use each vertex, as bit masks (bit = slot index).
std::vector<std::uint32_t> vertexSlots(const MergedSurface& surface, std::string* error = nullptr);

}  // namespace bm
