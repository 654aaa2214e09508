#include "engine/skin/skin_stage.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>

#include <glm/geometric.hpp>

#include "engine/creature/placement.h"
#include "engine/skin/cut_rings.h"
#include "engine/skin/enclose_bones.h"
#include "engine/skin/extrude.h"
#include "engine/skin/seam.h"
#include "engine/skin/skin_follow.h"
#include "engine/skin/skin_graph.h"
#include "engine/skin/transition_band.h"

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
  for (const Border& b : p.borders)
    if (b.neighbour != keepOpen) v.insert(v.end(), b.loop.begin(), b.loop.end());
  return v;
}

// Margin the skin keeps beyond a bone vertex or another part's skin, as a share of the seam's
// radius (4 %: clear of the bone after the next connection's smoothing, invisible at rest).
constexpr float kEncloseMarginOfRadius = 0.04f;
// Deepest overlap with another part's skin that is separated, as a share of the seam's radius
// (a built thigh dips about half its radius into the trunk; deeper overlaps are placed on purpose).
constexpr float kSeparationDepthOfRadius = 1.0f;

// A seam whose snap moved a vertex this share of the seam's radius or more is smoothed as the
// thesis does (positions averaged, volume restored); a smaller snap only has its jump blended
// away, in proportion (smooth.h, "Blending the snap"). Two parts that already meet, as an
// animal's own parts where its builder put them (a snap of 0), are left exactly as they are; a
// quarter of the radius is where a mismatch starts to read as a step in the silhouette. A
// connection that inserted or removed vertebrae reshaped the skin behind the seam and is always
// smoothed as the thesis does.
constexpr float kThesisSmoothingSnapOfRadius = 0.25f;

// The band laid on `p`'s border towards `neighbour`, or null.
std::shared_ptr<const TransitionBand> bandOn(const PartState& p, Slot neighbour) {
  for (const BandOnBorder& k : p.bands)
    if (k.neighbour == neighbour) return k.band;
  return nullptr;
}

void forgetBand(PartState& p, Slot neighbour) {
  p.bands.erase(std::remove_if(p.bands.begin(), p.bands.end(), [&](const BandOnBorder& k) { return k.neighbour == neighbour; }),
                p.bands.end());
}

// Ring cuts renumbered the mover's skin: its bands follow, and a band that lost a vertex is
// forgotten (its quads stay, as the part's own).
void renumberBands(PartState& p, const std::vector<std::uint32_t>& renumber) {
  std::vector<BandOnBorder> kept;
  for (const BandOnBorder& k : p.bands)
    if (std::optional<TransitionBand> b = renumberedBand(*k.band, renumber))
      kept.push_back({k.neighbour, std::make_shared<const TransitionBand>(std::move(*b))});
  p.bands = std::move(kept);
}

// Removed vertebrae: the rings of the mover's skin that now lie inside the fixed part are cut
// (engine/skin/cut_rings.h), and the seam pairs earlier connections made on the mover's skin are
// renumbered with it.
void cutRingsInside(CreatureState& st, PartState& mover, Slot fixedSlot, const BorderFrame& target,
                    SkinStageStats& ss) {
  std::vector<std::vector<std::uint32_t>*> loops;
  std::size_t which = 0;
  for (Border& b : mover.borders) {
    if (b.neighbour == fixedSlot) which = loops.size();
    loops.push_back(&b.loop);
  }
  const skin::LoopFrame f = skin::loopFrame(mover.skin, *loops[which], skin::meshCentroid(mover.skin));
  const float inside = -glm::dot(target.centre - f.centre, f.normal);  // metres pushed in
  std::vector<std::uint32_t> renumber;
  const RingCutStats rc = cutRings(mover.skin, loops, which, inside, &renumber);
  if (!rc.error.empty()) ss.problems.push_back("cutting rings: " + rc.error);
  ss.ringsCut = rc.ringsCut;
  if (renumber.empty()) return;
  renumberBands(mover, renumber);
  for (ConnectionStats& c : st.connections)
    for (auto& pr : c.made.seamPairs) {
      if (c.connection.out == mover.slot && pr[0] < renumber.size()) pr[0] = renumber[pr[0]];
      if (c.connection.in == mover.slot && pr[1] < renumber.size()) pr[1] = renumber[pr[1]];
    }
}

// A part is still its asset as placed when every skin and bone vertex is within this of the
// placed asset's (metres): float rounding of the placement is 1e-7 of a coordinate; any rule or
// smoothing that ran moves vertices by far more.
constexpr float kAsPlacedTolerance = 1e-5f;

bool samePlaced(const std::vector<glm::vec3>& now, const std::vector<glm::vec3>& asset, const glm::mat4& placement) {
  if (now.size() != asset.size()) return false;
  for (std::size_t i = 0; i < now.size(); ++i)
    if (glm::length(now[i] - glm::vec3(placement * glm::vec4(asset[i], 1.0f))) > kAsPlacedTolerance) return false;
  return true;
}

// The asset's own binding (skin_follow.h, assetBinding) when the mover's skin and its reference
// bones (`ref`, in asset order) are still its asset as placed; null otherwise (bind anew).
std::shared_ptr<const SkinBinding> placedBinding(const PartState& mover, const PartState& before,
                                                 const std::vector<const TriMesh*>& ref) {
  const PartAsset* a = before.asset;
  if (!a || mover.asset != a || ref.size() != a->bones.size() || before.bones.size() != a->bones.size()) return nullptr;
  for (std::size_t i = 0; i < ref.size(); ++i)
    if (ref[i] != &before.bones[i].mesh || before.bones[i].asset != &a->bones[i] || before.bones[i].inserted) return nullptr;
  if (!samePlaced(mover.skin.positions, a->skin.positions, before.placement)) return nullptr;
  for (std::size_t i = 0; i < ref.size(); ++i)
    if (!samePlaced(ref[i]->positions, a->bones[i].mesh.positions, before.placement)) return nullptr;
  return assetBinding(*a);
}

// Borders of different counts: joins the mover's border towards `fixedSlot` to a ring of
// `count` vertices through a transition band (engine/skin/transition_band.h), carved out of its
// last span; the border takes the new ring, so the seam pairs one to one as between borders of
// one count. The band is kept in the part: when the connection runs again (a rejoin) the border
// already has the socket's count, and the band laid the first time is laid again (the snap
// carried through it, re-laid after smoothing), so a run again ends as the first run would.
// `band` receives the band to lay (null: none). False, with a problem naming both parts and
// counts, when no band joins them (nothing changed).
bool joinThroughBand(PartState& mover, Slot fixedSlot, std::size_t count, std::shared_ptr<const TransitionBand>& band,
                     SkinStageStats& ss) {
  const auto t0 = std::chrono::steady_clock::now();
  Border* b = nullptr;
  for (Border& x : mover.borders)
    if (x.neighbour == fixedSlot) b = &x;
  if (!b) return true;
  if (b->loop.size() == count) {
    band = bandOn(mover, fixedSlot);
    if (band && band->borderT.size() != count) band = nullptr;
  } else {
    const std::size_t had = b->loop.size();
    auto made = std::make_shared<TransitionBand>(addTransitionBand(mover.skin, b->loop, static_cast<int>(count)));
    ss.extrudeMs += msSince(t0);
    if (!made->ok()) {
      ss.problems.push_back("transition band: " + std::string(slotName(mover.slot)) + "'s border towards " +
                            std::string(slotName(fixedSlot)) + " has " + std::to_string(had) + " vertices and " +
                            std::string(slotName(fixedSlot)) + "'s socket " + std::to_string(count) + ": " + made->error);
      return false;
    }
    forgetBand(mover, fixedSlot);
    mover.bands.push_back({fixedSlot, made});
    band = made;
  }
  if (band) {
    ss.bandRows = band->rows;
    ss.bandQuads = band->quadsAdded;
  }
  return true;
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
  const Border* mb = mover->findBorder(fixedSlot);  // stays valid: ring cuts renumber in place
  const Border* fb = fixed->findBorder(moverSlot);
  if (!mb || !fb) {
    ss.problems.push_back("no skin border between " + std::string(slotName(moverSlot)) + " and " +
                          std::string(slotName(fixedSlot)));
    return;
  }

  // 0. Removed vertebrae: the skin that was pushed into the fixed part goes first, before it is
  // bent by the bones moving.
  auto t0 = std::chrono::steady_clock::now();
  BorderFrame target = borderFrame(fixed->skin, fb->loop);
  // The neighbours' bones under some skin now stay under it (step 5).
  const float encloseRadius = std::max(target.radius, 1e-3f);
  std::vector<glm::vec3> guarded;
  if (o.encloseBones) guarded = bystanderBonesUnderSkin(st, *mover, *fixed);
  if (stats.made.vertebraeRemoved > 0 && target.valid) cutRingsInside(st, *mover, fixedSlot, target, ss);
  ss.extrudeMs = msSince(t0);

  // 1. Skin follow against the bones as they were before this connection.
  t0 = std::chrono::steady_clock::now();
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
    if (const Border* b = mover->findBorder(s)) fo.staticVertices.insert(fo.staticVertices.end(), b->loop.begin(), b->loop.end());
  if (!ref.empty()) {
    const std::shared_ptr<const SkinBinding> bound = placedBinding(*mover, moverBefore, ref);
    SkinFollowStats fs = followBones(mover->skin, ref, cur, fo, bound.get());
    if (!fs.error.empty()) ss.problems.push_back("skin follow: " + fs.error);
    ss.verticesMoved = fs.verticesMoved;
    ss.maxFollowDisplacement = fs.maxDisplacement;
  }
  ss.followMs = msSince(t0);

  // 2. Extrusion for inserted vertebrae, shortening for removed ones.
  t0 = std::chrono::steady_clock::now();
  if (stats.made.vertebraeAdded > 0 && stats.made.extrusionPath.size() >= 2 && target.valid) {
    ExtrudeOptions eo;
    eo.inCentre = target.centre;
    eo.inNormal = target.normal;
    ExtrudeStats es = extrudeBorder(mover->skin, mb->loop, stats.made.extrusionPath, eo);
    if (!es.error.empty()) ss.problems.push_back("extrusion: " + es.error);
    ss.ringsAdded = es.ringsAdded;
  } else if (stats.made.vertebraeRemoved > 0 && target.valid) {
    ShortenOptions so;
    so.inCentre = target.centre;
    so.inNormal = target.normal;
    ShortenStats sh = shortenBorder(mover->skin, mb->loop, so);
    if (!sh.error.empty()) ss.problems.push_back("shortening: " + sh.error);
    ss.shortenedBy = sh.distance;
  }
  ss.extrudeMs += msSince(t0);
  // A band an earlier run laid here no longer ends at the border once it was extruded, cut or
  // pulled back: its rows stay as the part's own.
  if (ss.ringsAdded > 0 || ss.ringsCut > 0 || ss.shortenedBy > 0) forgetBand(*mover, fixedSlot);

  // 2b. Borders of different counts meet through a transition band.
  std::shared_ptr<const TransitionBand> band;
  if (!joinThroughBand(*mover, fixedSlot, fb->loop.size(), band, ss)) return;

  // 3. Seam alignment.
  t0 = std::chrono::steady_clock::now();
  const std::vector<glm::vec3> beforeSnap = mover->skin.positions;  // step 4 blends the snap from here
  SeamPairing pairing;
  SeamStats seam = alignSeam(mover->skin, mb->loop, fixed->skin, fb->loop, &pairing);
  ss.seamMs = msSince(t0);
  if (!seam.error.empty() || !pairing.ok()) {
    ss.problems.push_back("seam: " + (seam.error.empty() ? pairing.error : seam.error));
    return;
  }
  ss.seamGapBefore = seam.largestGap;
  if (band) carrySnap(mover->skin, *band, mb->loop, beforeSnap);  // a band carries the snap as a plain span would

  // 4. Smoothing across the seam, every other border locked.
  t0 = std::chrono::steady_clock::now();
  SmoothOptions so = o.smooth;
  const bool reshaped = stats.made.vertebraeAdded > 0 || stats.made.vertebraeRemoved > 0;
  so.keepReference =
      reshaped ? 0.0f
               : 1.0f - std::min(1.0f, seam.largestGap / (kThesisSmoothingSnapOfRadius * std::max(target.radius, 1e-6f)));
  SmoothStats sm = smoothSeam(mover->skin, fixed->skin, pairing, bordersExcept(*mover, fixedSlot),
                              bordersExcept(*fixed, moverSlot), so, &beforeSnap);
  if (band) relayBand(mover->skin, *band, mb->loop);  // a band lies on the smoothed surface (transition_band.h)
  ss.smoothMs = msSince(t0);
  if (!sm.error.empty()) ss.problems.push_back("smoothing: " + sm.error);
  ss.volumeMeasured = sm.volumeMeasured;
  ss.volumeBefore = sm.volumeBefore;
  ss.volumeAfter = sm.volumeAfter;
  ss.smoothMaxMove = sm.maxMove;
  for (const SeamPair& p : pairing.pairs) {
    if (swap) stats.made.seamPairs.push_back({p.in, p.out});
    else stats.made.seamPairs.push_back({p.out, p.in});
  }
  // 5. Bones stay under the skin (engine/skin/enclose_bones.h).
  int settledOutside = -1;  // the enclosure's last round's count, when it settled
  if (o.encloseBones) {
    auto t5 = std::chrono::steady_clock::now();
    const float radius = encloseRadius;
    EncloseOptions eo;
    eo.margin = kEncloseMarginOfRadius * radius;
    eo.maxSeparationDepth = kSeparationDepthOfRadius * radius;
    EnclosedPair pair{mover, fixed, &pairing, bordersExcept(*mover, fixedSlot), bordersExcept(*fixed, moverSlot),
                      reshaped ? nullptr : &moverBefore.skin.positions, &guarded};  // cut or extruded rings renumber
    const EncloseStats es = keepBonesUnderSkin(st, pair, eo);
    ss.encloseRounds = es.separationRounds + es.enclosureRounds;
    settledOutside = es.boneVerticesOutside;
    ss.smoothMs += msSince(t5);
  }
  ++mover->version;
  ++fixed->version;
  if (o.measureBonesOutside)
    ss.boneVerticesOutside = settledOutside >= 0 ? settledOutside : boneVerticesOutsideSkins(st, {moverSlot, fixedSlot});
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
