// Quad skin kit: the construction moves every skin part is built from (rings, tubes, grid caps,
// holes pulled onto round sockets, small extrusions, mirror pairing). Every move keeps the mesh
// all quads, counter-clockwise seen from outside (docs/formats.md). Topology recipe: shared
// design note animal-builder.md; the conventions chosen for it are the contract written here.
//
// Index stability. Moves only ever APPEND vertices; no move renumbers or deletes a vertex, so a
// VertexLoop, Tube or Cap stays valid for the whole build. Cutting a hole leaves the vertices
// inside the removed patch unreferenced; call dropUnusedVertices() once at the very end (before
// borders are recorded and before mirroring) and remap what you still hold. Face indices are
// less stable: cutHole / cutTubeHole / cutCapHole erase quads and shift later face indices, so
// select faces (tubeFaces, capFaces) after the last cut or right before using them.
//
// Ring convention (what makes borders of two parts pair up index for index). A frame has a
// centre, a tangent t (along the body: the direction the part runs, e.g. +Z for the trunk,
// out of the chest for a limb's socket) and an up u (dorsal; made orthogonal to t). Its side
// is s = u x t (for the trunk, t = +Z, u = +Y: s = +X, the animal's left). Ring vertex k of K
// sits at angle theta_k = 2 pi k / K from u towards s:
//   vertex 0 on the +u axis (top centre), vertex K/4 on +s, K/2 on -u (bottom), 3K/4 on -s.
// So the ring runs counter-clockwise when seen from behind (looking along +t), clockwise seen
// from the tip of t. Two rings built with the same frame and cross-section coincide vertex for
// vertex. A hole's loop is brought into the same convention by orderLikeRing / shapeSocket,
// so a socket on the chest and the proximal ring of the limb built with the same frame pair up.
// Border loops are stored in this order (start at the dorsal-most vertex, then towards s).
//
// Mirroring. Build the left (+X) side, then bm::mirrored() (engine/mesh.h) for the right: the
// right part's border loops are the SAME index lists as the left's (their direction is the
// mirror image). A centre part (chest, abdomen) is built whole; pairMirrorVertices() finds each
// vertex's mirror partner, mirrorLoop() turns the left socket's loop into the right one that
// pairs index for index with the mirrored right limb, and symmetrize() makes the part exactly
// symmetric after relaxation.
//
// All functions are deterministic, O(vertices + faces) unless stated, never throw and never
// print. Preconditions are asserts (misuse); lengths are metres.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/mesh.h"

namespace bm::quad {

// An ordered closed loop of vertex indices (a ring, a hole's boundary, a border).
using VertexLoop = std::vector<std::uint32_t>;

// ---------------------------------------------------------------------------------------------
// Cross-section rings

struct RingFrame {
  glm::vec3 centre{0.0f};
  glm::vec3 tangent{0.0f, 0.0f, 1.0f};  // along the body; need not be unit
  glm::vec3 up{0.0f, 1.0f, 0.0f};       // dorsal; need not be unit nor orthogonal to tangent
};

// The orthonormal basis of a frame: t = unit tangent, u = up made orthogonal to t, s = u x t.
// Precondition: tangent and up are not parallel.
struct RingBasis {
  glm::vec3 tangent, up, side;
};
RingBasis ringBasis(const RingFrame& frame);

// A superellipse |x / halfWidth|^e + |y / halfHeight|^e = 1 in the (side, up) plane, with its
// centre shifted by `offset` along up from the frame's centre (skin sits off the bone axis).
struct CrossSection {
  float halfWidth = 0.1f;   // along side, > 0
  float halfHeight = 0.1f;  // along up, > 0
  float exponent = 2.0f;    // 2: ellipse; > 2: boxier (a trunk ~2.5); in [1, 16]
  float offset = 0.0f;      // along up
};

// Position of ring vertex k of `count` (count = 4n, n >= 1). Vertices are spaced by equal arc
// length within each quadrant, so vertex 0, K/4, K/2, 3K/4 sit exactly on the axes (see the
// ring convention above) and the ring is mirror-symmetric about the up axis.
glm::vec3 ringPoint(const RingFrame& frame, const CrossSection& section, int count, int k);

// Appends `count` vertices in ring order; returns their indices (consecutive, new).
VertexLoop addRing(QuadMesh& mesh, const RingFrame& frame, const CrossSection& section, int count);

// Moves existing loop vertices onto ring positions: loop[k] -> ringPoint(frame, section, K, k).
void placeRing(QuadMesh& mesh, const VertexLoop& loop, const RingFrame& frame,
               const CrossSection& section);

glm::vec3 loopCentroid(const QuadMesh& mesh, const VertexLoop& loop);

// ---------------------------------------------------------------------------------------------
// Tubes

// Rings of equal size, in order along the body; rings[r][k] follows the ring convention.
struct Tube {
  std::vector<VertexLoop> rings;
  int ringSize() const { return rings.empty() ? 0 : static_cast<int>(rings.front().size()); }
};

// Appends one quad per ring edge between rings a and b (equal sizes, >= 3), a[k] joined to b[k].
// The quads face away from the line through the two rings' centroids (outward for any
// star-shaped cross-section), whichever order a and b come in. Returns the first new quad index.
std::uint32_t bridgeRings(QuadMesh& mesh, const VertexLoop& a, const VertexLoop& b);

// One ring per frame (sections[i] for frames[i]; both the same length >= 2), bridged in order.
Tube addTube(QuadMesh& mesh, const std::vector<RingFrame>& frames,
             const std::vector<CrossSection>& sections, int count);

// The quads of the tube's side patch: ring spans [firstRing, firstRing + ringSpans) and columns
// [firstColumn, firstColumn + columnSpans) (mod K). Column j is the strip between ring vertices
// j and j + 1. Faces already removed are skipped; a ring range outside the tube gives nothing.
// Cost O(faces).
std::vector<std::uint32_t> tubeFaces(const QuadMesh& mesh, const Tube& tube, int firstRing,
                                     int ringSpans, int firstColumn, int columnSpans);

// ---------------------------------------------------------------------------------------------
// Grid caps

struct CapOptions {
  float height = 0.0f;          // dome height along the cap's outward normal; 0: flat
  glm::vec3 outward{0.0f};      // only needed when no face uses the ring yet; else inferred
  int relaxIterations = 12;     // Laplacian smoothing of the interior, ring fixed
  int cornerOffset = -1;        // ring index of grid corner (0, 0); -1: n / 2
};

// An n x n quad grid closing a ring of 4n. grid(i, j), 0 <= i, j <= n; the boundary is the
// ring: walking from grid(0,0) along j = 0 to (n,0), up i = n to (n,n), back along j = n to
// (0,n) and down i = 0 visits ring[(cornerOffset + t) mod 4n] for t = 0, 1, .., 4n - 1.
// With the default cornerOffset = n/2 and even n the grid's edges run along side and up, and
// the cap is mirror-symmetric like the ring. Face (i, j) spans grid(i..i+1, j..j+1).
struct Cap {
  int n = 0;
  std::vector<std::uint32_t> grid;  // (n + 1)^2, row-major: grid[j * (n + 1) + i]
  std::uint32_t at(int i, int j) const { return grid[static_cast<std::size_t>(j * (n + 1) + i)]; }
};

// Closes `ring` (size 4n, n >= 1) with a dome. Orientation: the cap's quads run each ring edge
// opposite to the face already on it (so the part stays consistently oriented); on a bare ring
// they face `outward`. The dome bulges along the cap's outward normal with profile
// height * sqrt(1 - rho^2) (rho: 0 at the centre, 1 on the ring). Appends (n - 1)^2 vertices
// and n^2 quads; no quad is degenerate or flipped for a convex-ish ring and height <= ~radius.
Cap addCap(QuadMesh& mesh, const VertexLoop& ring, const CapOptions& options = {});

// The quads of grid faces i in [i0, i0 + a), j in [j0, j0 + b); removed faces and cells outside
// the grid are skipped. Cost O(faces).
std::vector<std::uint32_t> capFaces(const QuadMesh& mesh, const Cap& cap, int i0, int j0, int a,
                                    int b);

// ---------------------------------------------------------------------------------------------
// Holes and sockets

// Removes the given quads (a patch that is a topological disc: its boundary is one simple
// loop) and returns the hole's boundary loop, 2(a + b) vertices for an a x b patch, ordered as
// the remaining faces run it (like boundaryLoops() in engine/mesh_checks.h). Vertices inside
// the patch become unreferenced (see dropUnusedVertices). Returns an empty loop, removing
// nothing, if the faces are not a disc. Cost O(faces).
VertexLoop cutHole(QuadMesh& mesh, const std::vector<std::uint32_t>& faces);

// cutHole on a tube side patch (see tubeFaces) / a cap patch (see capFaces).
VertexLoop cutTubeHole(QuadMesh& mesh, const Tube& tube, int firstRing, int ringSpans,
                       int firstColumn, int columnSpans);
VertexLoop cutCapHole(QuadMesh& mesh, const Cap& cap, int i0, int j0, int a, int b);

// Reorders `loop` in place into the ring convention of `frame`: its direction made to run from
// up towards side (winding measured in the frame's (side, up) plane), and its start chosen as
// the cyclic shift that brings loop[k] closest to ringPoint(frame, section, K, k) in total.
void orderLikeRing(const QuadMesh& mesh, VertexLoop& loop, const RingFrame& frame,
                   const CrossSection& section);

struct SocketOptions {
  RingFrame frame;          // tangent points out of the part through the hole, into the neighbour
  CrossSection section;     // halfWidth == halfHeight for a round socket
  int relaxHops = 2;        // vertices up to this many edges from the loop follow the move
  int relaxIterations = 30; // diffusion iterations of the loop's displacement
  int smoothIterations = 3; // light tangential smoothing afterwards (loop fixed)
  // Vertices that must not move besides the loop (e.g. a ring not yet bridged). Vertices on
  // any other open boundary (other borders, other holes) are always kept fixed.
  std::vector<std::uint32_t> locked;
};
struct SocketStats {
  float maxLoopMove = 0;    // largest move of a loop vertex onto the ring
  float maxRelaxMove = 0;   // largest move of a relaxed neighbour
  int relaxedVertices = 0;
};

// Pulls a hole's loop onto the socket ring: orderLikeRing, then loop[k] -> ringPoint(k), then the
// vertices within relaxHops edges follow with a smoothly decaying share of the loop's displacement
// (harmonic diffusion, loop fixed, the rest of the mesh, other open boundaries and `locked`
// fixed) and a light smoothing removes kinks. After this `loop` is in the ring convention and a ring added with the same frame and
// section coincides with it vertex for vertex.
SocketStats shapeSocket(QuadMesh& mesh, VertexLoop& loop, const SocketOptions& options);

// ---------------------------------------------------------------------------------------------
// Smoothing

struct RelaxOptions {
  int iterations = 5;
  float weight = 0.5f;       // step towards the neighbour average per iteration, in (0, 1]
  bool tangentialOnly = false;  // keep the surface: move only within the vertex's normal plane
};
struct RelaxStats {
  float maxMove = 0;  // largest total displacement of a vertex
};

// Laplacian smoothing of the `movable` vertices; all others stay fixed. O(iterations * faces).
RelaxStats relaxVertices(QuadMesh& mesh, const std::vector<std::uint32_t>& movable,
                         const RelaxOptions& options = {});

// Vertices within `hops` edges of `seeds` (excluding the seeds), sorted.
std::vector<std::uint32_t> vertexNeighbourhood(const QuadMesh& mesh,
                                               const std::vector<std::uint32_t>& seeds, int hops);

// ---------------------------------------------------------------------------------------------
// Small extrusions (ears, horns, claws and toes as lumps, a beak hook, hooves)

struct ExtrudeOptions {
  glm::vec3 direction{0.0f};  // zero: the patch's area-weighted mean normal
  float distance = 0.01f;     // along direction
  float scale = 1.0f;         // the top's size relative to the base, about the patch centroid
  glm::vec3 shift{0.0f};      // extra move of the top (bend a claw, hook a beak)
};
struct ExtrudeResult {
  std::vector<std::uint32_t> sideQuads;     // the new wall, one quad per patch boundary edge
  std::vector<std::uint32_t> newVertices;   // appended copies of the patch boundary (the top rim)
};

// Lifts a patch of quads (a topological disc) out of the surface: the patch's boundary vertices
// are copied (appended) and moved with the top, interior patch vertices move in place, the patch
// quads keep their indices and now use the copies, and a wall of quads joins old and new rims.
// Old boundary vertices keep their positions, so a border running next to the patch is
// untouched. Call again with the same faces for another segment (a tapering horn). Returns an
// empty result, changing nothing, if the faces are not a disc.
ExtrudeResult extrudePatch(QuadMesh& mesh, const std::vector<std::uint32_t>& faces,
                           const ExtrudeOptions& options);

// Index of the quad that uses exactly these four vertices (any rotation or direction).
std::optional<std::uint32_t> findQuad(const QuadMesh& mesh, std::array<std::uint32_t, 4> vertices);

// ---------------------------------------------------------------------------------------------
// Mirroring and compaction

// partner[i]: the vertex at the mirror image (x -> -x) of vertex i, or i itself on the sagittal
// plane. Pairs are matched within `tolerance` metres; `unmatched` counts vertices without a
// partner (their partner is set to themselves). O(V log V).
struct MirrorPairing {
  std::vector<std::uint32_t> partner;
  int unmatched = 0;
  float maxError = 0;  // largest |mirror(p_i) - p_partner| among matched pairs
  float tolerance = 0;
};
MirrorPairing pairMirrorVertices(const QuadMesh& mesh, float tolerance = 1e-4f);

// Makes the mesh exactly mirror-symmetric: each pair gets the average of p_i and mirror(p_j),
// vertices matched with themselves (on the sagittal plane) get x = 0; unmatched vertices stay.
// Topology untouched.
void symmetrize(QuadMesh& mesh, const MirrorPairing& pairing);

// Gives each quad's mirror image (the quad on the partners of its vertices) the mirrored vertex
// order, so that both are split into triangles along mirrored diagonals (a quad (a, b, c, d)
// splits along a-c; its image becomes (a', d', c', b')) and shade alike. Quads that are their own
// image (across the sagittal plane) and quads without one are left. The higher-indexed quad of a
// pair keeps its order. O(F log F).
void alignMirrorDiagonals(QuadMesh& mesh, const MirrorPairing& pairing);

// The loop on the other side: result[k] = partner[loop[k]]. Pairs index for index with the
// mirrored neighbour (bm::mirrored keeps vertex indices).
VertexLoop mirrorLoop(const MirrorPairing& pairing, const VertexLoop& loop);

// The frame's mirror image (x -> -x of centre, tangent and up). Its rings are the mirror images
// of the frame's rings, but listed the other way round: ringPoint(mirrorFrame(f), k) equals
// mirror(ringPoint(f, K - k)). A right socket shaped with the mirrored frame therefore lines up
// with the mirror of the left socket after mirroredRingOrder(); or simply take
// mirrorLoop(pairing, leftLoop) once the part is symmetric.
RingFrame mirrorFrame(const RingFrame& frame);

// result[k] = loop[(K - k) mod K]: the same start, the opposite direction.
VertexLoop mirroredRingOrder(const VertexLoop& loop);

// Removes unreferenced vertices, keeping the order of the rest. remap[old] = new index, or
// kDropped. Call once when the part is finished; apply the remap to every loop you hold.
inline constexpr std::uint32_t kDropped = 0xffffffffu;
std::vector<std::uint32_t> dropUnusedVertices(QuadMesh& mesh);
void remapLoop(const std::vector<std::uint32_t>& remap, VertexLoop& loop);

}  // namespace bm::quad
