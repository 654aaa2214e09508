#include "engine/skin/skin_stage.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <memory>

#include <glm/geometric.hpp>

#include "engine/creature/placement.h"
#include "engine/skin/enclose_bones.h"
#include "engine/skin/extrude.h"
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

// Margin the skin keeps beyond a bone vertex or another part's skin, as a share of the seam's
// radius (4 %: clear of the bone after the next connection's smoothing, invisible at rest).
constexpr float kEncloseMarginOfRadius = 0.04f;
// Deepest overlap with another part's skin that is separated, as a share of the seam's radius
// (a built thigh dips about half its radius into the trunk; deeper overlaps are placed on purpose).
constexpr float kSeparationDepthOfRadius = 1.0f;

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
  // 5. Bones stay under the skin (engine/skin/enclose_bones.h).
  if (o.encloseBones) {
    auto t5 = std::chrono::steady_clock::now();
    const float radius = std::max(target.radius, 1e-3f);
    EncloseOptions eo;
    eo.margin = kEncloseMarginOfRadius * radius;
    eo.maxSeparationDepth = kSeparationDepthOfRadius * radius;
    EnclosedPair pair{mover, fixed, &pairing, bordersExcept(*mover, fixedSlot), bordersExcept(*fixed, moverSlot)};
    const EncloseStats es = keepBonesUnderSkin(st, pair, eo);
    ss.encloseRounds = es.separationRounds + es.enclosureRounds;
    ss.smoothMs += msSince(t5);
  }
  ++mover->version;
  ++fixed->version;
  if (o.measureBonesOutside) ss.boneVerticesOutside = boneVerticesOutsideSkins(st, {moverSlot});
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
