#include "engine/skin/skin_stage.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <memory>

#include <glm/geometric.hpp>

#include "engine/creature/placement.h"
#include "engine/mesh_checks.h"
#include "engine/query/mesh_query.h"
#include "engine/skin/extrude.h"
#include "engine/skin/merge.h"
#include "engine/skin/seam.h"
#include "engine/skin/skin_follow.h"

namespace bm {
namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Slots the part already shares a finished connection with (their borders stay still).
std::vector<Slot> connectedEarlier(const CreatureState& st, Slot part, Slot except) {
  std::vector<Slot> out;
  for (const ConnectionStats& c : st.connections) {
    Slot other;
    if (c.connection.out == part) other = c.connection.in;
    else if (c.connection.in == part) other = c.connection.out;
    else continue;
    if (other != except && std::find(out.begin(), out.end(), other) == out.end()) out.push_back(other);
  }
  return out;
}

std::vector<std::uint32_t> bordersExcept(const PartState& p, Slot keepOpen) {
  std::vector<std::uint32_t> v;
  for (const Border& b : p.asset->borders)
    if (b.neighbour != keepOpen) v.insert(v.end(), b.loop.begin(), b.loop.end());
  return v;
}

}  // namespace

int boneVerticesOutsideSkin(const PartState& part) {
  BorderLoops loops;
  for (const Border& b : part.asset->borders) loops.push_back(b.loop);
  TriMesh closed = capBorders(part.skin, loops);
  auto q = MeshQuery::build(closed);
  if (!q) return 0;
  int outside = 0;
  for (const BoneState& b : part.bones)
    for (const glm::vec3& p : b.mesh.positions)
      if (!q->inside(p)) ++outside;
  return outside;
}

namespace {
// The moved part's bone vertices outside the skin of its connected group: every part joined to
// it by the connections so far (this one included), welded at their seams, the open borders
// closed by fans. A vertebra that reaches into the neighbouring part is inside, as it should be.
// The closed skin of the mover's connected group (see boneVerticesOutsideGroup).
std::unique_ptr<MeshQuery> groupSurface(const CreatureState& st, const ConnectionStats& current, Slot moverSlot);

// Bone vertices of `parts` outside the group's skin. First against the two parts of this seam
// welded together (cheap, and enough almost always); only the vertices outside that are tested
// against the whole connected group (a vertebra may reach into a third part).
std::vector<glm::vec3> bonesOutside(const CreatureState& st, const ConnectionStats& current, Slot moverSlot,
                                    const PartState& mover, const PartState& fixed,
                                    const std::vector<const PartState*>& parts) {
  std::vector<MergeInput> two{{"mover", &mover.skin}, {"fixed", &fixed.skin}};
  std::vector<Weld> welds;
  const bool moverIsOut = current.connection.out == moverSlot;
  for (const auto& p : current.skin.seamPairs)
    welds.push_back(moverIsOut ? Weld{0, p[0], 1, p[1]} : Weld{0, p[1], 1, p[0]});
  MergedSurface local = mergeParts(two, welds);
  std::vector<glm::vec3> candidates;
  auto q = local.ok() ? MeshQuery::build(closedTriangles(local.mesh)) : nullptr;
  for (const PartState* p : parts)
    for (const BoneState& b : p->bones)
      for (const glm::vec3& v : b.mesh.positions)
        if (!q || !q->inside(v)) candidates.push_back(v);
  if (candidates.empty()) return candidates;
  auto group = groupSurface(st, current, moverSlot);
  if (!group) return candidates;
  std::vector<glm::vec3> outside;
  for (const glm::vec3& v : candidates)
    if (!group->inside(v)) outside.push_back(v);
  return outside;
}

int boneVerticesOutsideGroup(const CreatureState& st, const ConnectionStats& current, Slot moverSlot,
                             const PartState& fixed) {
  const PartState& mover = *st.part(moverSlot);
  return static_cast<int>(bonesOutside(st, current, moverSlot, mover, fixed, {&mover}).size());
}

std::unique_ptr<MeshQuery> groupSurface(const CreatureState& st, const ConnectionStats& current, Slot moverSlot) {
  std::vector<const ConnectionStats*> edges;
  for (const ConnectionStats& c : st.connections) edges.push_back(&c);
  edges.push_back(&current);
  std::vector<Slot> group{moverSlot};
  for (bool grew = true; grew;) {
    grew = false;
    for (const ConnectionStats* c : edges)
      for (auto [a, b] : {std::pair{c->connection.out, c->connection.in}, std::pair{c->connection.in, c->connection.out}})
        if (std::find(group.begin(), group.end(), a) != group.end() &&
            std::find(group.begin(), group.end(), b) == group.end() && st.part(b)) {
          group.push_back(b);
          grew = true;
        }
  }
  std::vector<MergeInput> parts;
  for (Slot s : group) parts.push_back({std::string(slotName(s)), &st.part(s)->skin});
  auto index = [&](Slot s) { return std::uint32_t(std::find(group.begin(), group.end(), s) - group.begin()); };
  std::vector<Weld> welds;
  for (const ConnectionStats* c : edges)
    for (const auto& p : c->skin.seamPairs) welds.push_back({index(c->connection.out), p[0], index(c->connection.in), p[1]});
  MergedSurface m = mergeParts(parts, welds);
  if (!m.ok()) return nullptr;
  return MeshQuery::build(closedTriangles(m.mesh));
}

// Smoothing pulls the skin in a little around the seam, and on these low-resolution skins a bone
// end just under the surface then pokes through. Each bone vertex of the two parts that ended
// outside the group's skin pushes the skin triangle nearest to it out past itself by `margin`
// (the largest push wins per skin vertex; seam partners move together; locked vertices stay).
// A few rounds, each re-testing. Returns the rounds that moved anything.
int encloseBones(CreatureState& st, const ConnectionStats& current, Slot moverSlot, PartState& mover,
                 PartState& fixed, const SeamPairing& pairing, const std::vector<std::uint32_t>& moverLocked,
                 const std::vector<std::uint32_t>& fixedLocked, float margin) {
  std::vector<std::uint32_t> partnerOfMover(mover.skin.positions.size(), UINT32_MAX);
  std::vector<std::uint32_t> partnerOfFixed(fixed.skin.positions.size(), UINT32_MAX);
  for (const SeamPair& p : pairing.pairs) {
    partnerOfMover[p.out] = p.in;
    partnerOfFixed[p.in] = p.out;
  }
  std::vector<bool> lockM(mover.skin.positions.size(), false), lockF(fixed.skin.positions.size(), false);
  for (std::uint32_t v : moverLocked) lockM[v] = true;
  for (std::uint32_t v : fixedLocked) lockF[v] = true;
  int rounds = 0;
  for (int round = 0; round < 8; ++round) {
    std::vector<glm::vec3> outside = bonesOutside(st, current, moverSlot, mover, fixed, {&mover, &fixed});
    if (outside.empty()) break;
    TriMesh tm = triangulate(mover.skin), tf = triangulate(fixed.skin);
    auto skins = MeshQuery::build({{&tm.positions, &tm.triangles}, {&tf.positions, &tf.triangles}});
    if (!skins) break;
    std::vector<glm::vec3> pushM(mover.skin.positions.size(), glm::vec3(0)), pushF(fixed.skin.positions.size(), glm::vec3(0));
    auto bigger = [](glm::vec3& acc, const glm::vec3& d) {
      if (glm::dot(d, d) > glm::dot(acc, acc)) acc = d;
    };
    for (const glm::vec3& p : outside) {
      ClosestPoint c = skins->closest(p);
      if (!c.found || !(c.distance > 0)) continue;
      glm::vec3 push = (p - c.point) / c.distance * (c.distance + margin);
      // The whole quad of the nearest triangle (triangles 2k and 2k + 1 are quad k) moves, so a
      // bone end under a quad's middle clears it in one round.
      const QuadMesh& q = c.geometry == 0 ? mover.skin : fixed.skin;
      for (std::uint32_t v : q.quads[c.triangle / 2]) bigger(c.geometry == 0 ? pushM[v] : pushF[v], push);
    }
    // A push on a seam vertex of the fixed part goes to its partner on the mover (they move as one).
    for (size_t v = 0; v < pushF.size(); ++v)
      if (partnerOfFixed[v] != UINT32_MAX && glm::dot(pushF[v], pushF[v]) > 0) bigger(pushM[partnerOfFixed[v]], pushF[v]);
    bool moved = false;
    for (size_t v = 0; v < pushM.size(); ++v) {
      if (lockM[v] || glm::dot(pushM[v], pushM[v]) == 0) continue;
      mover.skin.positions[v] += pushM[v];
      if (partnerOfMover[v] != UINT32_MAX) fixed.skin.positions[partnerOfMover[v]] = mover.skin.positions[v];
      moved = true;
    }
    for (size_t v = 0; v < pushF.size(); ++v) {
      if (lockF[v] || glm::dot(pushF[v], pushF[v]) == 0) continue;
      if (partnerOfFixed[v] != UINT32_MAX) continue;  // seam vertices move with the mover's
      fixed.skin.positions[v] += pushF[v];
      moved = true;
    }
    if (!moved) break;
    ++mover.skin.version;
    ++fixed.skin.version;
    ++rounds;
  }
  return rounds;
}
}  // namespace

void runSkinStage(CreatureState& st, const PartConnection& c, const PartState& outBefore,
                  const PartState& inBefore, ConnectionStats& stats, const SkinStageOptions& o) {
  SkinStageStats& ss = stats.skin;
  ss.ran = true;
  // Head -> neck: the neck moved to the skull, so the neck's skin is the one that follows.
  const bool swap = c.out == Slot::Head && c.in == Slot::Neck;
  const Slot moverSlot = swap ? c.in : c.out;
  const Slot fixedSlot = swap ? c.out : c.in;
  const PartState& moverBefore = swap ? inBefore : outBefore;
  PartState* mover = st.edit(moverSlot);
  PartState* fixed = st.edit(fixedSlot);
  if (!mover || !fixed) return;
  ss.skinPart = std::string(slotName(moverSlot));
  const Border* mb = mover->asset->findBorder(fixedSlot);
  const Border* fb = fixed->asset->findBorder(moverSlot);
  if (!mb || !fb) {
    ss.problems.push_back("no skin border between " + std::string(slotName(moverSlot)) + " and " +
                          std::string(slotName(fixedSlot)));
    return;
  }

  // 1. Skin follow against the bones as they were before this connection.
  auto t0 = std::chrono::steady_clock::now();
  std::vector<const TriMesh*> ref, cur;
  // Bones matched by id: a vertebra inserted by an earlier connection has a reference state and
  // takes part; one inserted by this connection has none (the extrusion covers it).
  for (const BoneState& b : mover->bones) {
    for (const BoneState& r : moverBefore.bones)
      if (r.id == b.id && r.mesh.positions.size() == b.mesh.positions.size()) {
        ref.push_back(&r.mesh);
        cur.push_back(&b.mesh);
        break;
      }
  }
  SkinFollowOptions fo;
  for (Slot s : connectedEarlier(st, moverSlot, fixedSlot))
    if (const Border* b = mover->asset->findBorder(s)) fo.staticVertices.insert(fo.staticVertices.end(), b->loop.begin(), b->loop.end());
  if (!ref.empty()) {
    SkinFollowStats fs = followBones(mover->skin, ref, cur, fo);
    if (!fs.error.empty()) ss.problems.push_back("skin follow: " + fs.error);
    ss.verticesMoved = fs.verticesMoved;
    ss.maxFollowDisplacement = fs.maxDisplacement;
  }
  ss.followMs = msSince(t0);

  // 2. Extrusion for inserted vertebrae, shortening for removed ones.
  t0 = std::chrono::steady_clock::now();
  BorderFrame target = borderFrame(fixed->skin, fb->loop);
  if (stats.vertebraeAdded > 0 && stats.extrusionPath.size() >= 2 && target.valid) {
    ExtrudeOptions eo;
    eo.inCentre = target.centre;
    eo.inNormal = target.normal;
    ExtrudeStats es = extrudeBorder(mover->skin, mb->loop, stats.extrusionPath, eo);
    if (!es.error.empty()) ss.problems.push_back("extrusion: " + es.error);
    ss.ringsAdded = es.ringsAdded;
  } else if (stats.vertebraeRemoved > 0 && target.valid) {
    ShortenOptions so;
    so.inCentre = target.centre;
    so.inNormal = target.normal;
    ShortenStats sh = shortenBorder(mover->skin, mb->loop, so);
    if (!sh.error.empty()) ss.problems.push_back("shortening: " + sh.error);
    ss.shortenedBy = sh.distance;
  }
  ss.extrudeMs = msSince(t0);

  // 3. Seam alignment.
  t0 = std::chrono::steady_clock::now();
  SeamPairing pairing;
  SeamStats seam = alignSeam(mover->skin, mb->loop, fixed->skin, fb->loop, &pairing);
  ss.seamMs = msSince(t0);
  if (!seam.error.empty() || !pairing.ok()) {
    ss.problems.push_back("seam: " + (seam.error.empty() ? pairing.error : seam.error));
    return;
  }
  ss.seamGapBefore = seam.largestGap;

  // 4. Smoothing across the seam, every other border locked.
  t0 = std::chrono::steady_clock::now();
  SmoothStats sm = smoothSeam(mover->skin, fixed->skin, pairing, bordersExcept(*mover, fixedSlot),
                              bordersExcept(*fixed, moverSlot), o.smooth);
  ss.smoothMs = msSince(t0);
  if (!sm.error.empty()) ss.problems.push_back("smoothing: " + sm.error);
  ss.volumeMeasured = sm.volumeMeasured;
  ss.volumeBefore = sm.volumeBefore;
  ss.volumeAfter = sm.volumeAfter;
  ss.smoothMaxMove = sm.maxMove;
  for (const SeamPair& p : pairing.pairs) {
    if (swap) ss.seamPairs.push_back({p.in, p.out});
    else ss.seamPairs.push_back({p.out, p.in});
  }
  // 5. Bones stay under the skin.
  if (o.encloseBones) {
    auto t5 = std::chrono::steady_clock::now();
    const float margin = 0.04f * std::max(target.radius, 1e-3f);
    ss.encloseRounds = encloseBones(st, stats, moverSlot, *mover, *fixed, pairing, bordersExcept(*mover, fixedSlot),
                                    bordersExcept(*fixed, moverSlot), margin);
    ss.smoothMs += msSince(t5);
  }
  ++mover->version;
  ++fixed->version;
  if (o.measureBonesOutside) ss.boneVerticesOutside = boneVerticesOutsideGroup(st, stats, moverSlot, *fixed);
}

void skinStage(CreatureState& state, const PartConnection& c, const PartState& outBefore,
               const PartState& inBefore, ConnectionStats& stats) {
  runSkinStage(state, c, outBefore, inBefore, stats, SkinStageOptions{});
}

void skinStageInteractive(CreatureState& state, const PartConnection& c, const PartState& outBefore,
                          const PartState& inBefore, ConnectionStats& stats) {
  SkinStageOptions o;
  o.measureBonesOutside = false;
  o.encloseBones = false;  // a report-quality step; the drag shows the smoothed skin as it is
  o.smooth.measureVolume = false;
  o.smooth.restorePasses = 1;
  runSkinStage(state, c, outBefore, inBefore, stats, o);
}

}  // namespace bm
