#include "engine/creature/evaluate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "engine/creature/placement.h"
#include "engine/rules/connection_joints.h"

namespace bm {
namespace {

// Passes of re-running opened joints after one connection: a chain hanging on a moved part
// (neck, then head) needs one pass per link; more means two dependents keep moving each other,
// which the final joint check then reports.
constexpr int kMaxRejoinPasses = 4;

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

bool involves(const PartConnection& c, Slot s) { return c.out == s || c.in == s; }

// Whether connection `c` may read part `s`: its own parts, any part an earlier connection
// involves (the skin stage keeps bones under every connected skin), and the pair's anatomical
// neighbours (where their bones reach at rest). engine/skin/enclose_bones.cpp reads no other.
bool mayRead(const PartConnection& c, Slot s) {
  return involves(c, s) || connectionAllowed(c.out, s) || connectionAllowed(c.in, s);
}

bool sameBones(const std::vector<BoneState>& a, const std::vector<BoneState>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].asset != b[i].asset || a[i].mesh.positions != b[i].mesh.positions) return false;
  return true;
}

bool sameLocators(const std::vector<Locator>& a, const std::vector<Locator>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].name != b[i].name || a[i].position != b[i].position) return false;
  return true;
}

// Whether two placements of a slot are the same, bit for bit (the honest test: a snapped part's
// place depends on its partner and on the connection list, so no document field says it).
bool samePlaced(const PartState* a, const PartState* b) {
  if (!a || !b) return a == b;
  return a->asset == b->asset && a->placement == b->placement && a->pivot == b->pivot &&
         a->skin.positions == b->skin.positions && sameBones(a->bones, b->bones) &&
         sameLocators(a->locators, b->locators);
}

// Whether a linked connection before `k` already has `c.out` as its out part: its joints there
// must hold, so the rules of `c` may not move the part as a whole; and each part's own animal's
// part in the other's slot, where its neighbour sat at rest (ConnectContext).
ConnectContext contextFor(const Library& lib, const CreatureState& st, const std::vector<PartConnection>& cs, size_t k) {
  ConnectContext ctx;
  for (size_t j = 0; j < k; ++j)
    if (!cs[j].unlinked && cs[j].out == cs[k].out) ctx.outHoldsJoints = true;
  if (const PartState* out = st.part(cs[k].out)) ctx.outOwnIn = lib.part(out->animal, cs[k].in);
  if (const PartState* in = st.part(cs[k].in)) ctx.inOwnOut = lib.part(in->animal, cs[k].out);
  return ctx;
}

// The unlink hold: the move that brings the out part back to where it sat relative to the in part
// when the connection was unlinked; nullopt when both still sit there exactly.
std::optional<glm::mat4> holdMove(const CreatureState& st, const PartConnection& c) {
  if (!c.unlinked || !c.hold) return std::nullopt;
  const PartState* out = st.part(c.out);
  const PartState* in = st.part(c.in);
  if (!out || !in) return std::nullopt;
  if (out->placement == c.hold->outPlacement && in->placement == c.hold->inPlacement) return std::nullopt;
  return in->placement * glm::inverse(c.hold->inPlacement) * c.hold->outPlacement * glm::inverse(out->placement);
}

// One connection's bone and skin stages (held where it was unlinked, if it was).
void connectOne(CreatureState& st, const PartConnection& c, const ConnectContext& ctx, const EvaluateOptions& o,
                SkinStage skin, ConnectionStats& stats) {
  stats.connection = c;
  const std::optional<glm::mat4> hold = holdMove(st, c);
  const glm::mat4 placement = st.part(c.out) ? st.part(c.out)->placement : glm::mat4(1.0f);
  if (hold) st.edit(c.out)->transform(*hold);
  // The parts before this connection: shared, not copied (the stages clone on write).
  std::shared_ptr<const PartState> before = st.snapshot(c.out);
  std::shared_ptr<const PartState> inBefore = st.snapshot(c.in);
  connectBones(st, c, o.connect, stats, ctx);
  if (!c.unlinked) stats.made.joints = connectionJoints(st, c);
  if (skin && before && inBefore) skin(st, c, *before, *inBefore, stats);
  if (hold) {
    PartState* out = st.edit(c.out);
    out->transform(glm::inverse(*hold));
    out->placement = placement;  // exactly as placed, not as the round trip leaves it
  }
}

bool opened(const CreatureState& st, const ConnectionStats& s) {
  for (const JointProbe& p : s.made.joints)
    if (auto d = jointDistance(st, p); d && std::fabs(*d - p.madeDistance) > kJointHoldTolerance) return true;
  return false;
}

// Connection k has run: earlier linked connections whose joints it opened run again, in document
// order (a neck hanging on a chest that just moved follows it, then the head on that neck). The
// out part of k keeps its own earlier joints by its rules (ConnectContext), so it is not re-run.
void rejoin(const Library& lib, CreatureState& st, const std::vector<PartConnection>& cs, size_t k,
            const EvaluateOptions& o, SkinStage skin) {
  for (int pass = 0; pass < kMaxRejoinPasses; ++pass) {
    bool any = false;
    for (size_t j = 0; j < k; ++j) {
      if (cs[j].unlinked || cs[j].out == cs[k].out || !opened(st, st.connections[j])) continue;
      ConnectionStats again;
      connectOne(st, cs[j], contextFor(lib, st, cs, j), o, skin, again);
      ConnectionStats& kept = st.connections[j];
      kept.made.joints = std::move(again.made.joints);
      kept.made.vertebraeAdded += again.made.vertebraeAdded;
      kept.made.vertebraeRemoved += again.made.vertebraeRemoved;
      kept.made.extrusionPath = std::move(again.made.extrusionPath);
      kept.made.seamPairs = std::move(again.made.seamPairs);
      kept.skin = std::move(again.skin);
      kept.milliseconds += again.milliseconds;
      ++kept.rejoins;
      any = true;
    }
    if (!any) return;
  }
}

// The earlier connection that is connection k's mirror image: a side part onto the same central
// part from the other side (LtThigh -> Abdomen for RtThigh -> Abdomen), both linked.
std::optional<size_t> earlierMirror(const std::vector<PartConnection>& cs, size_t k) {
  const PartConnection& c = cs[k];
  if (c.unlinked || mirrorSlot(c.in) != c.in || mirrorSlot(c.out) == c.out) return std::nullopt;
  for (size_t j = 0; j < k; ++j)
    if (!cs[j].unlinked && cs[j].in == c.in && cs[j].out == mirrorSlot(c.out)) return j;
  return std::nullopt;
}

// Whether a part's skin, bones and locators can take another run's changes as offsets: the same
// counts, borders and placement.
bool sameShapeOf(const PartState& a, const PartState& b) {
  if (a.skin.positions.size() != b.skin.positions.size() || a.bones.size() != b.bones.size() ||
      a.locators.size() != b.locators.size() || !(a.placement == b.placement))
    return false;
  for (size_t i = 0; i < a.borders.size() && i < b.borders.size(); ++i)
    if (a.borders[i].loop != b.borders[i].loop) return false;
  for (size_t i = 0; i < a.bones.size(); ++i)
    if (a.bones[i].id != b.bones[i].id || a.bones[i].mesh.positions.size() != b.bones[i].mesh.positions.size())
      return false;
  return a.borders.size() == b.borders.size();
}

void addOffsets(std::vector<glm::vec3>& mine, const std::vector<glm::vec3>& theirs, const std::vector<glm::vec3>& base) {
  for (size_t i = 0; i < mine.size(); ++i) mine[i] += theirs[i] - base[i];
}

// `mine` takes what `theirs` changed from `base`: parts only `theirs` changed are taken whole;
// the shared part (changed by both) gets `theirs`'s offsets added to its vertices. False, and
// nothing changed, when another part was changed by both or the shared part's shape differs.
bool takeChanges(CreatureState& mine, const CreatureState& theirs, const CreatureState& base, Slot shared) {
  for (Slot s : allPartSlots()) {
    const auto i = static_cast<int>(s);
    if (theirs.parts[i] == base.parts[i] || mine.parts[i] == base.parts[i]) continue;
    if (s != shared || !base.parts[i] || !sameShapeOf(*mine.parts[i], *base.parts[i]) ||
        !sameShapeOf(*theirs.parts[i], *base.parts[i]))
      return false;
  }
  for (Slot s : allPartSlots()) {
    const auto i = static_cast<int>(s);
    if (theirs.parts[i] == base.parts[i]) continue;
    if (mine.parts[i] == base.parts[i]) {
      mine.parts[i] = theirs.parts[i];
      continue;
    }
    const PartState &t = *theirs.parts[i], &b = *base.parts[i];
    PartState* m = mine.edit(s);
    addOffsets(m->skin.positions, t.skin.positions, b.skin.positions);
    for (size_t n = 0; n < m->bones.size(); ++n) {
      addOffsets(m->bones[n].mesh.positions, t.bones[n].mesh.positions, b.bones[n].mesh.positions);
      m->bones[n].mesh.version = std::max(m->bones[n].mesh.version, t.bones[n].mesh.version) + 1;
    }
    for (size_t n = 0; n < m->locators.size(); ++n) m->locators[n].position += t.locators[n].position - b.locators[n].position;
    m->pivot += t.pivot - b.pivot;
    m->skin.version = std::max(m->skin.version, t.skin.version) + 1;
    m->version = std::max(m->version, t.version) + 1;
  }
  return true;
}

// Connection k whose mirror image j ran earlier runs beside it: against the state before j
// (`beforeMirror`), its changes then taken into the current state. So the two sides of a
// mirror-symmetric creature shape their shared central part alike, whichever ran first (a thigh
// connection smooths and encloses the crotch the other thigh's also reaches). Returns false, with
// `st` untouched, when the two runs changed the same part other than the central one.
bool runBesideMirror(const Library& lib, CreatureState& st, const CreatureState& beforeMirror,
                     const std::vector<PartConnection>& cs, size_t k, const EvaluateOptions& o, SkinStage skin,
                     ConnectionStats& stats) {
  CreatureState beside = beforeMirror;
  connectOne(beside, cs[k], contextFor(lib, beside, cs, k), o, skin, stats);
  return takeChanges(st, beside, beforeMirror, cs[k].in);
}

void runConnection(const Library& lib, CreatureState& st, const CreatureState* beforeMirror,
                   const std::vector<PartConnection>& cs, size_t k, const EvaluateOptions& o, SkinStage skin) {
  const auto t0 = std::chrono::steady_clock::now();
  ConnectionStats stats;
  if (!beforeMirror || !runBesideMirror(lib, st, *beforeMirror, cs, k, o, skin, stats)) {
    stats = ConnectionStats{};
    connectOne(st, cs[k], contextFor(lib, st, cs, k), o, skin, stats);
  }
  stats.milliseconds = msSince(t0);
  st.connections.push_back(std::move(stats));
  rejoin(lib, st, cs, k, o, skin);
}

}  // namespace

bool operator==(const EvaluateOptions& a, const EvaluateOptions& b) {
  const AllometryOptions &x = a.connect.allometry, &y = b.connect.allometry;
  const VertebraCurveOptions &v = a.connect.vertebrae, &w = b.connect.vertebrae;
  return x.exponent == y.exponent && x.slicing.heightTolerance == y.slicing.heightTolerance &&
         v.minKept == w.minKept && v.maxInserted == w.maxInserted && v.samplesPerSegment == w.samplesPerSegment &&
         v.changeThreshold == w.changeThreshold;
}

std::vector<JointCheck> checkJoints(const CreatureState& state) {
  std::vector<JointCheck> out;
  for (size_t k = 0; k < state.connections.size(); ++k)
    for (const JointProbe& p : state.connections[k].made.joints) {
      JointCheck j{static_cast<int>(k), p.name, p.madeDistance, std::numeric_limits<float>::quiet_NaN(), false};
      if (auto d = jointDistance(state, p)) {
        j.now = *d;
        j.holds = std::fabs(*d - p.madeDistance) <= kJointHoldTolerance;
      }
      out.push_back(std::move(j));
    }
  return out;
}

void Evaluator::clear() {
  lib_ = nullptr;
  connections_.clear();
  placed_.reset();
  after_.clear();
}

size_t Evaluator::reusablePrefix(const Library& lib, const Document& doc, const EvaluateOptions& o,
                                 const CreatureState& placed) const {
  if (lib_ != &lib || !placed_ || !(options_ == o)) return 0;
  size_t first = std::min({connections_.size(), doc.connections.size(), after_.size()});
  for (size_t k = 0; k < first; ++k)
    if (!(connections_[k] == doc.connections[k])) first = k;
  for (Slot s : allPartSlots()) {
    if (samePlaced(placed_->part(s), placed.part(s))) continue;
    for (size_t k = 0; k < first; ++k)
      if (mayRead(doc.connections[k], s)) first = k;
  }
  return first;
}

CreatureState Evaluator::stateBefore(const CreatureState& placed, const std::vector<PartConnection>& cs, size_t k) const {
  CreatureState st = k == 0 ? placed : *after_[k - 1];
  // Parts that no connection before `k` touched are as placed: this placement's copies.
  for (Slot s : allPartSlots()) {
    bool touched = false;
    for (size_t j = 0; j < k; ++j) touched |= involves(cs[j], s);
    if (!touched) st.parts[static_cast<int>(s)] = placed.parts[static_cast<int>(s)];
  }
  return st;
}

Evaluation Evaluator::evaluate(const Library& lib, const Document& doc, const EvaluateOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Evaluation ev;
  ev.problems = checkDocument(lib, doc);
  if (!ev.problems.empty()) {
    ev.milliseconds = msSince(t0);
    return ev;
  }
  auto placed = std::make_shared<CreatureState>();
  placeParts(lib, doc, *placed);
  const size_t start = reusablePrefix(lib, doc, o, *placed);
  auto st = std::make_shared<CreatureState>(stateBefore(*placed, doc.connections, start));
  after_.resize(start);
  for (size_t k = start; k < doc.connections.size(); ++k) {
    const std::optional<size_t> mirror = earlierMirror(doc.connections, k);
    const std::optional<CreatureState> beforeMirror =
        mirror ? std::optional<CreatureState>(stateBefore(*placed, doc.connections, *mirror)) : std::nullopt;
    runConnection(lib, *st, beforeMirror ? &*beforeMirror : nullptr, doc.connections, k, o, skin_);
    after_.push_back(std::make_shared<CreatureState>(*st));  // shares parts; st clones on write
    ++ev.connectionsRun;
  }
  lib_ = &lib;
  options_ = o;
  connections_ = doc.connections;
  placed_ = placed;
  ev.state = st;
  ev.joints = checkJoints(*st);
  ev.milliseconds = msSince(t0);
  return ev;
}

Evaluation evaluate(const Library& lib, const Document& doc, const EvaluateOptions& o, SkinStage skin) {
  Evaluator e(skin);
  return e.evaluate(lib, doc, o);
}

}  // namespace bm
