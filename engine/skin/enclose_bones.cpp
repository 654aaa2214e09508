// Keeping the bones under the skin (contract in enclose_bones.h).
#include "engine/skin/enclose_bones.h"

#include <algorithm>
#include <map>
#include <array>
#include <cmath>
#include <limits>

#include <memory>

#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "engine/mesh_checks.h"
#include "engine/query/mesh_query.h"
#include "engine/skin/inside_cache.h"

namespace bm {
namespace {

bool inBox(const Aabb& b, const glm::vec3& v) {
  return v.x >= b.min.x && v.y >= b.min.y && v.z >= b.min.z && v.x <= b.max.x && v.y <= b.max.y && v.z <= b.max.z;
}

// A part's skin closed by a fan over each of its borders, for inside tests.
struct ClosedSkin {
  const PartState* part = nullptr;
  std::shared_ptr<const MeshQuery> query;
  Aabb box;      // of the skin
  std::shared_ptr<const TriMesh> mesh;  // what `query` was built from
  Aabb rayBox;   // round `mesh`, grown for rays (inside_cache.h)
  // By the rays' parity, as MeshQuery::inside, skipped only where no ray meets the mesh's box.
  // (Not for every point outside the box: a point outside a truly closed skin's box is outside
  // it, but a skin whose caps leave it open somewhere can count such a point inside, and
  // skipping those changed the cat connected where it sits: 16 bone vertices outside.)
  bool contains(const glm::vec3& p) const { return insideRaysMeet(p, rayBox) && query->inside(p); }
  // The same, the rays' answer kept in `cache` (updated to `mesh`) for point i.
  bool contains(std::size_t i, const glm::vec3& p, InsideCache& cache) const {
    return insideRaysMeet(p, rayBox) && cache.inside(i, p, *query);
  }
};

BorderLoops borderLoops(const PartState& p) {
  BorderLoops loops;
  for (const Border& b : p.borders) loops.push_back(b.loop);
  return loops;
}

// The skin closed anew (for skins that change from round to round).
ClosedSkin closeSkinAnew(const PartState& p) {
  auto mesh = std::make_shared<const TriMesh>(capBorders(p.skin, borderLoops(p)));
  return {&p, MeshQuery::build(*mesh), bounds(p.skin.positions), mesh, grownForRays(bounds(mesh->positions))};
}

// Closed skins kept, per thread, by what they were made from: most connections read parts that
// no connection changed since one last closed them (the chest's skin, for every limb), and a
// closed skin depends only on the skin and its borders, so one is not closed and indexed again.
// This many is more than the parts of a creature (17, and an extra pair); the oldest goes first.
constexpr std::size_t kClosedSkinsKept = 24;

struct KeptSkin {
  QuadMesh skin;  // positions and quads (the version is not compared)
  BorderLoops loops;
  std::shared_ptr<const MeshQuery> query;
  std::shared_ptr<const TriMesh> mesh;
};

bool madeFrom(const KeptSkin& k, const PartState& p) {
  if (k.skin.positions != p.skin.positions || k.skin.quads != p.skin.quads || k.loops.size() != p.borders.size()) return false;
  for (std::size_t i = 0; i < k.loops.size(); ++i)
    if (k.loops[i] != p.borders[i].loop) return false;
  return true;
}

struct KeptSkins {
  std::vector<KeptSkin> kept;
  std::size_t next = 0;  // the oldest entry once `kept` is full
};

KeptSkins& keptSkins() {
  thread_local KeptSkins k;
  return k;
}

void insert(KeptSkins& ks, const PartState& p, const ClosedSkin& c) {
  KeptSkin k{p.skin, borderLoops(p), c.query, c.mesh};
  if (ks.kept.size() < kClosedSkinsKept) {
    ks.kept.push_back(std::move(k));
  } else {
    ks.kept[ks.next] = std::move(k);
    ks.next = (ks.next + 1) % kClosedSkinsKept;
  }
}

// Keeps `c`, closed from `p` as it is now (unless one made from it is kept already).
void keep(const PartState& p, const ClosedSkin& c) {
  KeptSkins& ks = keptSkins();
  for (const KeptSkin& k : ks.kept)
    if (madeFrom(k, p)) return;
  insert(ks, p, c);
}

ClosedSkin closeSkin(const PartState& p) {
  KeptSkins& ks = keptSkins();
  for (const KeptSkin& k : ks.kept)
    if (madeFrom(k, p)) return {&p, k.query, bounds(p.skin.positions), k.mesh, grownForRays(bounds(k.mesh->positions))};
  ClosedSkin c = closeSkinAnew(p);
  if (c.query) insert(ks, p, c);
  return c;
}

Aabb partBox(const PartState& p) {
  Aabb box = bounds(p.skin.positions);
  for (const BoneState& b : p.bones) box.extend(bounds(b.mesh.positions));
  return box;
}

bool boxesMeet(const Aabb& a, const Aabb& b, float pad) {
  for (int i = 0; i < 3; ++i)
    if (a.min[i] > b.max[i] + pad || b.min[i] > a.max[i] + pad) return false;
  return true;
}

// Whether part `s` may shape a connection of `pair`: it is in a connection already evaluated, or
// it is one of the pair or their anatomical neighbours (where their bones reach at rest). Nothing
// else is read, so that a connection's result depends only on what the evaluation cache knows it
// depends on (connectionReads, docs/architecture.md "Evaluation contract").
bool mayShape(const CreatureState& st, Slot s, const std::vector<Slot>& pair) {
  for (const ConnectionStats& c : st.connections)
    if (c.connection.out == s || c.connection.in == s) return true;
  for (Slot p : pair)
    if (p == s || connectionAllowed(p, s)) return true;
  return false;
}

// Closed skins of the parts that may shape `pair` (mayShape), other than `skipA` and `skipB`,
// whose box meets `region`.
std::vector<ClosedSkin> skinsNear(const CreatureState& st, const Aabb& region, float pad, const PartState* skipA,
                                  const PartState* skipB, const std::vector<Slot>& pair) {
  std::vector<ClosedSkin> out;
  for (Slot s : allPartSlots()) {
    const PartState* p = st.part(s);
    if (!p || p == skipA || p == skipB || p->skin.quads.empty()) continue;
    if (!mayShape(st, s, pair)) continue;
    if (!boxesMeet(region, bounds(p->skin.positions), pad)) continue;
    ClosedSkin c = closeSkin(*p);
    if (c.query) out.push_back(std::move(c));
  }
  return out;
}

// Inside tests per task of a parallel loop: each is two or three rays (microseconds), so a task
// of this many is far longer than TBB's cost of handing it out, and a round's 1,000-4,000
// bone vertices still split over both cores.
constexpr std::size_t kInsideTestsPerTask = 64;

// `f(i)` for i in [0, n), in parallel; `f` writes only what belongs to index i.
template <class F>
void forEachIndex(std::size_t n, const F& f) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kInsideTestsPerTask), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) f(i);
  });
}

// `test(i)` for i in [0, n), in parallel; one answer per index, so the same as a serial loop.
template <class Test>
std::vector<std::uint8_t> eachIndex(std::size_t n, const Test& test) {
  std::vector<std::uint8_t> out(n);
  forEachIndex(n, [&](std::size_t i) { out[i] = test(i); });
  return out;
}

// The skins of `skins` whose box meets `region`.
using SkinList = std::vector<const ClosedSkin*>;
SkinList meeting(const std::vector<ClosedSkin>& skins, const Aabb& region, float pad) {
  SkinList out;
  for (const ClosedSkin& c : skins)
    if (boxesMeet(region, c.box, pad)) out.push_back(&c);
  return out;
}

bool insideAny(const SkinList& skins, const glm::vec3& p) {
  for (const ClosedSkin* c : skins)
    if (c->contains(p)) return true;
  return false;
}

void keepLarger(glm::vec3& acc, const glm::vec3& d) {
  if (glm::dot(d, d) > glm::dot(acc, acc)) acc = d;
}

// The quads round each vertex.
using VertexQuads = std::vector<std::vector<std::uint32_t>>;
VertexQuads vertexQuads(const QuadMesh& m) {
  VertexQuads around(m.positions.size());
  for (std::uint32_t q = 0; q < m.quads.size(); ++q)
    for (std::uint32_t v : m.quads[q])
      if (v < around.size()) around[v].push_back(q);
  return around;
}

// A closest point's barycentric weight of a triangle corner at most this is 0: the point lies on
// the edge across from it. Mirrored geometry rounds to 1e-7 of a coordinate; a point a
// thousandth of the quad's size in from the edge is inside.
constexpr float kOnEdgeWeight = 1e-4f;

// The quads of `skin` that a closest point on its triangle `c.triangle` (of `tri`) belongs to: the
// quad of the triangle for a point inside it, with the quad across the quad edge it lies on, or
// every quad round the corner it lies at. A bone vertex on the midplane is nearest to the midline
// edge between two mirror quads, and moving only the one Embree names moves one side.
std::vector<std::uint32_t> quadsAt(const QuadMesh& skin, const TriMesh& tri, const VertexQuads& around,
                                   const ClosestPoint& c) {
  const std::uint32_t own = c.triangle / 2;
  const std::array<std::uint32_t, 3>& t = tri.triangles[c.triangle];
  std::vector<std::uint32_t> at;  // triangle corners the point lies on or beside
  for (int k = 0; k < 3; ++k)
    if (c.barycentric[k] > kOnEdgeWeight) at.push_back(t[k]);
  if (at.size() == 1) return around[at[0]];
  if (at.size() == 3) return {own};
  std::vector<std::uint32_t> out;
  for (std::uint32_t q : around[at[0]]) {
    const auto& corners = skin.quads[q];
    if (std::find(corners.begin(), corners.end(), at[1]) != corners.end()) out.push_back(q);
  }
  // On the quad's own diagonal only the quad itself has both ends.
  return out.empty() ? std::vector<std::uint32_t>{own} : out;
}

// A bone vertex this close to the creature's midplane (metres) is on it: float rounding of
// mirrored placements is 1e-7 of a coordinate, a vertex off the plane on purpose is millimetres.
constexpr float kOnMidplane = 1e-5f;

// Two skin vertices are mirror images when one lies this close to the other's reflection
// (metres): mirrored parts round to micrometres, and a skin torn out of symmetry by a millimetre
// is what the symmetric pushes below put back.
constexpr float kMirrorMatch = 1e-3f;

// Each vertex's mirror image in `m` across `plane` (itself on the plane), UINT32_MAX where none
// lies within kMirrorMatch.
std::vector<std::uint32_t> mirrorPartners(const QuadMesh& m, const Midplane& plane) {
  std::map<std::array<long, 3>, std::vector<std::uint32_t>> grid;
  auto cell = [](const glm::vec3& p) {
    return std::array<long, 3>{std::lround(p.x / kMirrorMatch), std::lround(p.y / kMirrorMatch), std::lround(p.z / kMirrorMatch)};
  };
  for (std::uint32_t v = 0; v < m.positions.size(); ++v) grid[cell(m.positions[v])].push_back(v);
  std::vector<std::uint32_t> partner(m.positions.size(), UINT32_MAX);
  for (std::uint32_t v = 0; v < m.positions.size(); ++v) {
    const glm::vec3 r = plane.reflect(m.positions[v]);
    const std::array<long, 3> c = cell(r);
    float best = kMirrorMatch;
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (std::uint32_t w : it->second)
            if (const float d = glm::length(m.positions[w] - r); d <= best) best = d, partner[v] = w;
        }
  }
  return partner;
}

// Pushes on a skin that mirrors across `plane` made mirror-symmetric: each vertex takes the
// larger of its own push and its image's reflected, and a vertex that is its own image moves
// within the plane. Used where a second trunk stands on the first: the lumbars leave the waist
// at the back rim of its hole, and bone vertices on their two sides were found outside in
// different rounds and pushed out by different quads (the centaur's back rim came out 21 mm
// asymmetric). Not on necks: there it made the enclosure of an eagle's neck lengthened 1.8
// times, which barely settles in eight rounds as it is, leave 124 vertebra vertices outside.
void mirrorPushes(const QuadMesh& m, const Midplane& plane, std::vector<glm::vec3>& push) {
  const std::vector<std::uint32_t> partner = mirrorPartners(m, plane);
  const std::vector<glm::vec3> own = push;
  auto reflected = [&](const glm::vec3& d) { return d - 2.0f * glm::dot(d, plane.normal) * plane.normal; };
  for (std::size_t v = 0; v < push.size(); ++v) {
    if (partner[v] == UINT32_MAX) continue;
    if (partner[v] == v) {
      push[v] -= plane.normal * glm::dot(push[v], plane.normal);
      continue;
    }
    keepLarger(push[v], reflected(own[partner[v]]));
  }
}

std::vector<bool> borderMask(const PartState& p) {
  std::vector<bool> on(p.skin.positions.size(), false);
  for (const Border& b : p.borders)
    for (std::uint32_t v : b.loop)
      if (v < on.size()) on[v] = true;
  return on;
}

// Step 1: one round of moving the mover's skin out of the other skins. Returns vertices moved.
int separateOnce(PartState& mover, const SkinList& others, const std::vector<bool>& onBorder,
                 const std::vector<glm::vec3>* reference, const EncloseOptions& o) {
  std::vector<glm::vec3> push(mover.skin.positions.size(), glm::vec3(0));
  forEachIndex(push.size(), [&](std::size_t v) {  // each vertex writes only its own push
    if (onBorder[v]) return;
    const glm::vec3 x = mover.skin.positions[v];
    for (const ClosedSkin* other : others) {
      if (!other->contains(x)) continue;
      if (reference && other->contains((*reference)[v])) continue;  // it was there before: the animal's own overlap
      const ClosestPoint c = other->query->closest(x, o.maxSeparationDepth);
      if (!c.found || !(c.distance > 0)) continue;
      keepLarger(push[v], (c.point - x) / c.distance * (c.distance + o.margin));
    }
  });
  int moved = 0;
  for (std::size_t v = 0; v < push.size(); ++v)
    if (glm::dot(push[v], push[v]) > 0) {
      mover.skin.positions[v] += push[v];
      ++moved;
    }
  if (moved) ++mover.skin.version;
  return moved;
}

std::vector<glm::vec3> boneVertices(const std::vector<const PartState*>& parts) {
  std::vector<glm::vec3> out;
  for (const PartState* p : parts)
    for (const BoneState& b : p->bones) out.insert(out.end(), b.mesh.positions.begin(), b.mesh.positions.end());
  return out;
}

// The points of `at` inside none of `skins`, in order.
std::vector<glm::vec3> insideNone(const std::vector<glm::vec3>& at, const SkinList& skins) {
  const std::vector<std::uint8_t> in = eachIndex(at.size(), [&](std::size_t i) { return insideAny(skins, at[i]); });
  std::vector<glm::vec3> out;
  for (std::size_t i = 0; i < at.size(); ++i)
    if (!in[i]) out.push_back(at[i]);
  return out;
}

std::vector<glm::vec3> bonesOutside(const std::vector<const PartState*>& parts, const SkinList& skins) {
  return insideNone(boneVertices(parts), skins);
}

// Step 3's pull for one bone vertex `p` of the pair inside both of the pair's closed skins (the
// welded surface would cover it twice, and an inside test by ray parity call it outside): the
// quad of one skin nearest to p moves in past p by `margin`, so that p is inside the other skin
// only. A skin is drawn in only where the move uncovers none of its own part's bone vertices that
// the other skin does not cover (a horse's withers over its own spines stay); of the two, the
// one whose nearest point lies inside the other skin (the move stays hidden), else the nearer;
// never farther than `maxSeparationDepth` (a bone deep in both skins is the parts' own overlap).
struct Pull {
  int skin = -1;  // 0 mover, 1 fixed, -1 none
  ClosestPoint at;  // on that skin's own triangles
  glm::vec3 push{0};
};

// Whether drawing `part`'s skin in at `c` by `reach` could uncover one of its bone vertices that
// `otherClosed` does not cover.
bool pullUncovers(const PartState& part, const glm::vec3& p, const glm::vec3& c, float reach,
                  const ClosedSkin& otherClosed) {
  for (const BoneState& b : part.bones)
    for (const glm::vec3& v : b.mesh.positions)
      if (v != p && glm::length(v - c) < reach && !otherClosed.contains(v)) return true;
  return false;
}

// Whether a bone vertex of `formerly` lies within `by` of the box round quad `c.triangle / 2` of
// `skin` (what a pull of that quad by `by` may reach).
bool nearFormerlyOutside(const QuadMesh& skin, const ClosestPoint& c, float by, const std::vector<glm::vec3>& formerly) {
  Aabb box;
  for (std::uint32_t v : skin.quads[c.triangle / 2]) box.extend(skin.positions[v]);
  for (const glm::vec3& f : formerly)
    if (boxesMeet(box, Aabb{f, f}, by)) return true;
  return false;
}

Pull pullOutOfOne(const glm::vec3& p, const EnclosedPair& pair, const MeshQuery& mover, const MeshQuery& fixed,
                  const ClosedSkin& closedM, const ClosedSkin& closedF, float margin, float reach,
                  const std::vector<glm::vec3>& formerly) {
  const ClosestPoint cm = mover.closest(p, reach), cf = fixed.closest(p, reach);
  const bool okM = cm.found && cm.distance > 0 && !pullUncovers(*pair.mover, p, cm.point, cm.distance + margin, closedF);
  const bool okF = cf.found && cf.distance > 0 && !pullUncovers(*pair.fixed, p, cf.point, cf.distance + margin, closedM);
  if (!okM && !okF) return {};
  const bool hiddenM = okM && closedF.contains(cm.point), hiddenF = okF && closedM.contains(cf.point);
  const bool useM = okM && (!okF || (hiddenM != hiddenF ? hiddenM : cm.distance <= cf.distance));
  const ClosestPoint& c = useM ? cm : cf;
  if (nearFormerlyOutside(useM ? pair.mover->skin : pair.fixed->skin, c, c.distance + margin, formerly)) return {};
  return {useM ? 0 : 1, c, (p - c.point) / c.distance * (c.distance + margin)};
}

// Points tested against the pair's skins in every round of step 2, with whether each lies inside
// one of the other skins: those do not move during the rounds, so that is tested once.
struct TestedPoints {
  std::vector<glm::vec3> at;
  std::vector<std::uint8_t> inOther;
};

TestedPoints testedPoints(std::vector<glm::vec3> at, const SkinList& others) {
  TestedPoints t{std::move(at), {}};
  t.inOther = eachIndex(t.at.size(), [&](std::size_t i) { return insideAny(others, t.at[i]); });
  return t;
}

// What step 2 works with besides the pair: the other skins, seam partners, locked vertices, the
// pair's bone vertices, and the other parts' bone vertices that were under some skin when the
// connection began.
struct EncloseRound {
  SkinList others;
  std::vector<std::uint32_t> partnerOfMover, partnerOfFixed;
  std::vector<bool> lockM, lockF;
  Midplane plane;
  TestedPoints bones;    // the pair's, the mover's first
  TestedPoints guarded;  // EnclosedPair::guarded
  float margin = 0;
  float reach = 0;  // a guarded vertex farther than this from the pair's skins is not theirs
};

// One round's inside tests against the pair's closed skins: the pair's bone vertices inside no
// skin (`outside`, then the guarded ones: `own` of them the pair's) and those inside both
// (`twice`), each in the order of r.bones.
struct RoundTests {
  std::vector<glm::vec3> outside, twice;
  std::size_t own = 0;
};

enum : std::uint8_t { kCovered, kOutside, kTwice };

// The answers of the rays of step 2's points against the pair's closed skins, kept from round to
// round: a round moves a few quads, and only the points whose rays pass near them are tested
// again (engine/skin/inside_cache.h; the same answers as testing every point anew).
// Also which of the pair's bone vertices a round found outside every skin. The rounds push the
// skin out over those, and neither they nor the skin near them are pulled back in: on the bat's
// neck (moved 3 cm) a push over chest bones at the seam made them covered twice, their pull (the
// seam drags both skins) uncovered them again, and the rounds never settled; now every shipped
// animal's do, in at most 2 rounds that move.
struct RoundCaches {
  InsideCache bonesM, bonesF, guardedM, guardedF;
  std::vector<std::uint8_t> wasOutside;  // per r.bones point: found outside in some round
  std::vector<glm::vec3> formerly;       // those points, from earlier rounds
  std::vector<glm::vec3> formerlyNew;    // those this round found
  int settledOutside = -1;  // the pair's bone vertices inside no skin, once a round moved nothing
};

RoundTests roundTests(const EncloseRound& r, const ClosedSkin& cm, const ClosedSkin& cf, RoundCaches& k) {
  k.bonesM.update(*cm.mesh, r.bones.at);
  k.bonesF.update(*cf.mesh, r.bones.at);
  k.guardedM.update(*cm.mesh, r.guarded.at);
  k.guardedF.update(*cf.mesh, r.guarded.at);
  const std::vector<std::uint8_t> bone = eachIndex(r.bones.at.size(), [&](std::size_t i) -> std::uint8_t {
    const glm::vec3& v = r.bones.at[i];
    const bool inM = cm.contains(i, v, k.bonesM);
    if (!inM && r.bones.inOther[i]) return kCovered;  // and not by both of the pair
    const bool inF = cf.contains(i, v, k.bonesF);
    return inM && inF ? kTwice : (!inM && !inF ? kOutside : kCovered);
  });
  const std::vector<std::uint8_t> guarded = eachIndex(r.guarded.at.size(), [&](std::size_t i) {
    const glm::vec3& v = r.guarded.at[i];
    return !r.guarded.inOther[i] && !cm.contains(i, v, k.guardedM) && !cf.contains(i, v, k.guardedF);
  });
  RoundTests t;
  k.wasOutside.resize(bone.size(), 0);
  for (std::size_t i = 0; i < bone.size(); ++i) {
    if (bone[i] == kOutside) {
      t.outside.push_back(r.bones.at[i]);
      if (!k.wasOutside[i]) k.formerlyNew.push_back(r.bones.at[i]);
      k.wasOutside[i] = 1;
    } else if (bone[i] == kTwice && !k.wasOutside[i]) {
      t.twice.push_back(r.bones.at[i]);
    }
  }
  t.own = t.outside.size();
  for (std::size_t i = 0; i < guarded.size(); ++i)
    if (guarded[i]) t.outside.push_back(r.guarded.at[i]);
  return t;
}

// Step 2's pulls (pullOutOfOne) for the pair's bone vertices `twice` covered by both closed
// skins `cm` and `cf`, kept in `pushM` and `pushF` (the larger push wins). On a midline
// connection (a neck, a second trunk) the pull is decided once per mirror pair, for the image on
// the plane's positive side, and the skin it chose is drawn in at both images alike; on the
// plane, at the quads on both sides of a midline edge, within the plane. Decided per vertex, the
// inside tests' fixed rays (not mirror-symmetric) chose different skins on the two sides and
// tore the centaur's chest 56 mm out of symmetry.
// The pair's skins as they are (not closed), for closest points: triangles 2k and 2k + 1 are
// quad k.
struct OpenSkins {
  TriMesh tm, tf;
  std::unique_ptr<MeshQuery> skinM, skinF;
  // The closest point on either skin (geometry 0 the mover's, 1 the fixed one's; the mover's on
  // a tie), as one query over both would give.
  ClosestPoint closest(const glm::vec3& p, float maxDistance = std::numeric_limits<float>::infinity()) const {
    const ClosestPoint m = skinM->closest(p, maxDistance);
    ClosestPoint f = skinF->closest(p, maxDistance);
    if (!f.found || (m.found && m.distance <= f.distance)) return m;
    f.geometry = 1;
    return f;
  }
};

OpenSkins openSkins(const PartState& mover, const PartState& fixed) {
  OpenSkins o{triangulate(mover.skin), triangulate(fixed.skin), nullptr, nullptr};
  o.skinM = MeshQuery::build(o.tm);
  o.skinF = MeshQuery::build(o.tf);
  return o;
}

void pullTwiceCovered(const EnclosedPair& pair, const std::vector<glm::vec3>& twice, const ClosedSkin& cm,
                      const ClosedSkin& cf, const OpenSkins& open, const EncloseRound& r, const RoundCaches& memory,
                      std::vector<glm::vec3>& pushM, std::vector<glm::vec3>& pushF) {
  if (twice.empty()) return;
  const TriMesh& tm = open.tm;
  const TriMesh& tf = open.tf;
  const MeshQuery* skinM = open.skinM.get();
  const MeshQuery* skinF = open.skinF.get();
  const bool midline = slotSide(pair.mover->slot) == Side::Center && slotSide(pair.fixed->slot) == Side::Center;
  const VertexQuads aroundM = midline ? vertexQuads(pair.mover->skin) : VertexQuads{},
                    aroundF = midline ? vertexQuads(pair.fixed->skin) : VertexQuads{};
  auto pull = [&](int skin, const ClosestPoint& c, glm::vec3 push, bool onPlane) {
    const bool m = skin == 0;
    const QuadMesh& q = m ? pair.mover->skin : pair.fixed->skin;
    if (onPlane) push -= r.plane.normal * glm::dot(push, r.plane.normal);
    const std::vector<std::uint32_t> quads =
        midline ? quadsAt(q, m ? tm : tf, m ? aroundM : aroundF, c) : std::vector<std::uint32_t>{c.triangle / 2};
    for (std::uint32_t quad : quads)
      for (std::uint32_t v : q.quads[quad]) keepLarger(m ? pushM[v] : pushF[v], push);
  };
  for (const glm::vec3& p0 : twice) {
    const bool image = midline && r.plane.distance(p0) < -kOnMidplane;
    const glm::vec3 p = image ? r.plane.reflect(p0) : p0;  // the image decided for the pair
    const Pull chosen = pullOutOfOne(p, pair, *skinM, *skinF, cm, cf, r.margin, r.reach, memory.formerly);
    if (chosen.skin < 0) continue;
    const bool onPlane = midline && std::fabs(r.plane.distance(p)) <= kOnMidplane;
    pull(chosen.skin, chosen.at, chosen.push, onPlane);
    if (!midline || onPlane) continue;
    const glm::vec3 q = r.plane.reflect(p);
    const ClosestPoint c = (chosen.skin == 0 ? *skinM : *skinF).closest(q, r.reach);
    if (c.found && c.distance > 0) pull(chosen.skin, c, (q - c.point) / c.distance * (c.distance + r.margin), false);
  }
}

// A push moves a closest point only by the weights of its triangle's corners that may move
// (not `locked`, on the fixed skin not partnered to a locked mover vertex): scaled by their sum,
// the push carries the point past the bone vertex in one round. Where they weigh less than this,
// the point lies on or beside a locked border (an upper arm's elbow end before its forearm is
// connected): no push of this connection's can cover the bone vertex there, and pushing the free
// corners again each round only drags them out (4 mm a round at the bat's elbow).
constexpr float kMinMovableWeight = 0.5f;

float movableWeight(const ClosestPoint& c, const TriMesh& tri, bool onMover, const EncloseRound& r) {
  float w = 0;
  for (int k = 0; k < 3; ++k) {
    const std::uint32_t v = tri.triangles[c.triangle][k];
    const bool locked = onMover ? r.lockM[v]
                                : r.lockF[v] || (r.partnerOfFixed[v] != UINT32_MAX && r.lockM[r.partnerOfFixed[v]]);
    if (!locked) w += c.barycentric[k];
  }
  return w;
}

// Step 2's pushes for the bone vertices `tests.outside` (the pair's own, then guarded ones within
// reach), kept in `pushM` and `pushF` (the larger push wins).
void pushOutOver(const EnclosedPair& pair, const RoundTests& tests, const OpenSkins& skins, const EncloseRound& r,
                 std::vector<glm::vec3>& pushM, std::vector<glm::vec3>& pushF) {
  for (size_t i = 0; i < tests.outside.size(); ++i) {
    const glm::vec3& p = tests.outside[i];
    ClosestPoint c = i < tests.own ? skins.closest(p) : skins.closest(p, r.reach);
    if (!c.found || !(c.distance > 0)) continue;
    const float w = movableWeight(c, c.geometry == 0 ? skins.tm : skins.tf, c.geometry == 0, r);
    if (w < kMinMovableWeight) continue;  // the skin cannot move there: left to that border's connection
    const glm::vec3 push = (p - c.point) / c.distance * ((c.distance + r.margin) / w);
    // The whole quad of the nearest triangle (triangles 2k and 2k + 1 are quad k) moves, so a
    // bone end under a quad's middle clears it in one round.
    const QuadMesh& q = c.geometry == 0 ? pair.mover->skin : pair.fixed->skin;
    for (std::uint32_t v : q.quads[c.triangle / 2]) keepLarger(c.geometry == 0 ? pushM[v] : pushF[v], push);
  }
}

// Step 2's pushes and pulls of one round against the pair's closed skins `cm` and `cf`.
bool pushOnce(EnclosedPair& pair, const EncloseRound& r, RoundCaches& caches, const ClosedSkin& cm, const ClosedSkin& cf) {
  PartState& mover = *pair.mover;
  PartState& fixed = *pair.fixed;
  const RoundTests tests = roundTests(r, cm, cf, caches);
  caches.settledOutside = static_cast<int>(tests.own);  // the count if this round moves nothing
  if (tests.outside.empty() && tests.twice.empty()) return false;
  const OpenSkins skins = openSkins(mover, fixed);
  if (!skins.skinM || !skins.skinF) return false;
  std::vector<glm::vec3> pushM(mover.skin.positions.size(), glm::vec3(0)), pushF(fixed.skin.positions.size(), glm::vec3(0));
  pullTwiceCovered(pair, tests.twice, cm, cf, skins, r, caches, pushM, pushF);
  // This round's outside vertices bar pulls from the next round on (in this one they did not:
  // the first round's pulls are the ones that settle a wing root over a chest, dragon.beast.json).
  caches.formerly.insert(caches.formerly.end(), caches.formerlyNew.begin(), caches.formerlyNew.end());
  caches.formerlyNew.clear();
  pushOutOver(pair, tests, skins, r, pushM, pushF);
  if (mover.slot == Slot::Chest2 && fixed.slot == Slot::Chest) {  // a second trunk on the first
    mirrorPushes(mover.skin, r.plane, pushM);
    mirrorPushes(fixed.skin, r.plane, pushF);
  }
  // A push on a seam vertex of the fixed part goes to its partner on the mover (they move as one).
  for (std::size_t v = 0; v < pushF.size(); ++v)
    if (r.partnerOfFixed[v] != UINT32_MAX && glm::dot(pushF[v], pushF[v]) > 0) keepLarger(pushM[r.partnerOfFixed[v]], pushF[v]);
  bool moved = false;
  for (std::size_t v = 0; v < pushM.size(); ++v) {
    if (r.lockM[v] || glm::dot(pushM[v], pushM[v]) == 0) continue;
    mover.skin.positions[v] += pushM[v];
    if (r.partnerOfMover[v] != UINT32_MAX) fixed.skin.positions[r.partnerOfMover[v]] = mover.skin.positions[v];
    moved = true;
  }
  for (std::size_t v = 0; v < pushF.size(); ++v) {
    if (r.lockF[v] || glm::dot(pushF[v], pushF[v]) == 0) continue;
    if (r.partnerOfFixed[v] != UINT32_MAX) continue;  // seam vertices move with the mover's
    fixed.skin.positions[v] += pushF[v];
    moved = true;
  }
  if (moved) {
    ++mover.skin.version;
    ++fixed.skin.version;
    caches.settledOutside = -1;
  }
  return moved;
}

// Step 2: one round of pushing the two parts' skin out past the bone vertices (theirs, and the
// guarded ones within reach) outside every skin. Returns whether anything moved; when nothing
// did, the round's closed skins are kept (closeSkin) for the report's count that follows.
bool encloseOnce(EnclosedPair& pair, const EncloseRound& r, RoundCaches& caches) {
  PartState& mover = *pair.mover;
  PartState& fixed = *pair.fixed;
  ClosedSkin cm = closeSkinAnew(mover), cf = closeSkinAnew(fixed);
  caches.settledOutside = -1;
  if (!cm.query || !cf.query) return false;
  const bool moved = pushOnce(pair, r, caches, cm, cf);
  if (!moved) {
    keep(mover, cm);
    keep(fixed, cf);
  }
  return moved;
}

}  // namespace

EncloseStats keepBonesUnderSkin(const CreatureState& st, EnclosedPair& pair, const EncloseOptions& o) {
  EncloseStats stats;
  if (!pair.mover || !pair.fixed || !pair.pairing) return stats;
  PartState& mover = *pair.mover;
  PartState& fixed = *pair.fixed;
  Aabb region = partBox(mover);
  region.extend(partBox(fixed));
  const float pad = o.maxSeparationDepth + o.margin;

  // The other parts do not move here: their closed skins are made once for both steps.
  const std::vector<ClosedSkin> near = skinsNear(st, region, pad, &mover, &fixed, {mover.slot, fixed.slot});

  // 1. The mover's skin out of every other skin it dips into (the fixed part's included).
  {
    SkinList others = meeting(near, partBox(mover), pad);
    const ClosedSkin cf = closeSkin(fixed);
    if (cf.query) others.push_back(&cf);
    const std::vector<bool> onBorder = borderMask(mover);
    const std::vector<glm::vec3>* reference =
        pair.moverReference && pair.moverReference->size() == mover.skin.positions.size() ? pair.moverReference : nullptr;
    for (int round = 0; round < o.separationRounds; ++round) {
      const int moved = separateOnce(mover, others, onBorder, reference, o);
      if (!moved) break;
      stats.skinVerticesSeparated += moved;
      ++stats.separationRounds;
    }
  }

  // 2. Bone vertices inside no skin push the two parts' skin out past themselves.
  EncloseRound r;
  r.partnerOfMover.assign(mover.skin.positions.size(), UINT32_MAX);
  r.partnerOfFixed.assign(fixed.skin.positions.size(), UINT32_MAX);
  for (const SeamPair& p : pair.pairing->pairs) {
    r.partnerOfMover[p.out] = p.in;
    r.partnerOfFixed[p.in] = p.out;
  }
  r.lockM.assign(mover.skin.positions.size(), false);
  r.lockF.assign(fixed.skin.positions.size(), false);
  for (std::uint32_t v : pair.moverLocked) r.lockM[v] = true;
  for (std::uint32_t v : pair.fixedLocked) r.lockF[v] = true;
  r.others = meeting(near, region, o.margin);
  r.bones = testedPoints(boneVertices({&mover, &fixed}), r.others);
  if (pair.guarded) r.guarded = testedPoints(*pair.guarded, r.others);
  r.margin = o.margin;
  r.reach = o.maxSeparationDepth;
  r.plane = midplaneOf(st);
  RoundCaches caches;
  for (int round = 0; round < o.enclosureRounds; ++round) {
    if (!encloseOnce(pair, r, caches)) break;
    ++stats.enclosureRounds;
  }
  stats.boneVerticesOutside = caches.settledOutside;  // -1 after a round that moved: not known
  return stats;
}

std::vector<glm::vec3> bystanderBonesUnderSkin(const CreatureState& st, const PartState& mover,
                                               const PartState& fixed) {
  // A vertex inside a closed skin lies in that skin's box (its caps span its own border
  // vertices): only those are tested, and the skins are closed only when there are any.
  const Aabb boxM = bounds(mover.skin.positions), boxF = bounds(fixed.skin.positions);
  std::vector<glm::vec3> candidates;
  for (Slot s : allPartSlots()) {
    const PartState* p = st.part(s);
    if (!p || s == mover.slot || s == fixed.slot || !mayShape(st, s, {mover.slot, fixed.slot})) continue;
    const Aabb box = partBox(*p);
    if (!boxesMeet(boxM, box, 0.0f) && !boxesMeet(boxF, box, 0.0f)) continue;
    for (const BoneState& b : p->bones)
      for (const glm::vec3& v : b.mesh.positions)
        if (inBox(boxM, v) || inBox(boxF, v)) candidates.push_back(v);
  }
  if (candidates.empty()) return {};
  const ClosedSkin cm = closeSkin(mover), cf = closeSkin(fixed);
  if (!cm.query || !cf.query) return {};
  const SkinList pair{&cm, &cf};
  const std::vector<std::uint8_t> in = eachIndex(candidates.size(), [&](std::size_t i) { return insideAny(pair, candidates[i]); });
  std::vector<glm::vec3> out;
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (in[i]) out.push_back(candidates[i]);
  return out;
}

int boneVerticesOutsideSkins(const CreatureState& st, const std::vector<Slot>& parts) {
  std::vector<const PartState*> ps;
  Aabb region;
  for (Slot s : parts)
    if (const PartState* p = st.part(s)) {
      ps.push_back(p);
      region.extend(partBox(*p));
    }
  if (ps.empty()) return 0;
  const std::vector<ClosedSkin> skins = skinsNear(st, region, 0.0f, nullptr, nullptr, parts);
  SkinList qs;
  for (const ClosedSkin& c : skins) qs.push_back(&c);
  return static_cast<int>(bonesOutside(ps, qs).size());
}

std::vector<std::pair<Slot, int>> boneVerticesOutsideEachPart(const CreatureState& st) {
  std::vector<ClosedSkin> skins;
  for (Slot s : allPartSlots())
    if (const PartState* p = st.part(s); p && !p->skin.quads.empty())
      if (ClosedSkin c = closeSkin(*p); c.query) skins.push_back(std::move(c));
  std::vector<std::pair<Slot, int>> out;
  for (Slot s : allPartSlots()) {
    const PartState* p = st.part(s);
    if (!p) continue;
    const SkinList qs = meeting(skins, partBox(*p), 0.0f);
    out.push_back({s, static_cast<int>(bonesOutside({p}, qs).size())});
  }
  return out;
}

int boneVerticesOutsideSkin(const PartState& part) {
  ClosedSkin c = closeSkin(part);
  if (!c.query) return 0;
  return static_cast<int>(bonesOutside({&part}, {&c}).size());
}

}  // namespace bm
