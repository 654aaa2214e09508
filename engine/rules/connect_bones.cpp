#include "engine/text.h"
#include "engine/rules/connect_bones.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <glm/geometric.hpp>

#include "engine/bone_names.h"
#include "engine/rules/extra_shoulder.h"
#include "engine/rules/follow_rules.h"
#include "engine/rules/limb_stretch.h"
#include "engine/rules/manus_pes.h"
#include "engine/rules/pelvis_stretch.h"
#include "engine/rules/second_trunk.h"

namespace bm {
namespace {

std::optional<glm::vec3> locator(const PartState& p, const std::string& name) {
  if (const Locator* l = p.findLocator(name)) return l->position;
  return std::nullopt;
}

// Where out bone `outName`'s end must go on in bone `inName`: its connect locator, or else the
// in bone's joint nearest the out bone's end joint (bones of one part, e.g. digit chains).
struct LimbTarget {
  glm::vec3 connect{0};
  std::optional<glm::vec3> align1, align2;
};
LimbTarget limbTarget(const PartState& inPart, const std::string& inName, const BoneState& outBone,
                      ChainDirection chain) {
  LimbTarget t;
  const std::string base = inName + "/" + outBone.name + "/";
  if (auto c = locator(inPart, base + "connect")) {
    t.connect = *c;
    t.align1 = locator(inPart, base + "align1");
    t.align2 = locator(inPart, base + "align2");
    return t;
  }
  const BoneState* in = inPart.findBone(inName);
  auto names = outBone.asset ? limbJointNames(*outBone.asset, chain) : std::nullopt;
  glm::vec3 end = names ? outBone.joint(names->end) : bounds(outBone.mesh.positions).centre();
  float best = 1e30f;
  t.connect = end;
  if (in && in->asset)
    for (const Joint& j : in->asset->joints) {
      if (j.name.find("Align") != std::string::npos) continue;
      glm::vec3 p = in->joint(j.name);
      float d = glm::length(p - end);
      if (d < best) best = d, t.connect = p;
    }
  return t;
}

}  // namespace

void runLimbEntry(PartState& out, const PartState& in, const BonePlanEntry& e, const ConnectOptions& o,
                  ConnectionStats& st, std::vector<std::string>& moved) {
  for (const std::string& name : e.out) {
    BoneState* b = out.findBone(name);
    if (!b) continue;
    const BoneTarget* t = b->asset ? b->asset->findTarget(e.target.bone) : nullptr;
    ChainDirection chain = t ? t->chain : e.target.chain;
    LimbTarget lt = limbTarget(in, e.in.front(), *b, chain);
    LimbStretchInput li;
    li.chain = chain;
    li.connect = lt.connect;
    li.align1 = lt.align1;
    li.align2 = lt.align2;
    li.rigidMoveFirst = e.type == ConnectionType::ScapulaToHumerus;
    li.allometry = o.allometry;
    LimbStretchResult r = stretchLimbBone(*b, li);
    if (!r.ok) {
      st.notes.push_back(r.error);
      continue;
    }
    st.bones.push_back(r.change);
    st.largestJointGap = std::max(st.largestJointGap, r.gap);
    moved.push_back(name);
  }
}

namespace {

// The in side's curve points from the junction outwards.
std::vector<glm::vec3> inCurvePoints(const PartState& in, std::vector<std::string> names, Slot outSlot,
                                     const glm::vec3& outEnd, float* firstLength) {
  std::vector<glm::vec3> pts;
  *firstLength = 0;
  if (names.size() == 1 && in.findBone(names[0]) && in.findBone(names[0])->hasJoint("base") &&
      in.findBone(names[0])->hasJoint("tip")) {
    const BoneState& skull = *in.findBone(names[0]);
    pts = {skull.joint("base"), skull.joint("tip")};
    return pts;
  }
  // Meeting end first: the in part's vertebra nearest the out part in spine order.
  if (cranialRank(outSlot) < cranialRank(in.slot)) {
    // out is cranial of in: in's first (lowest index) vertebra meets it.
  } else {
    std::reverse(names.begin(), names.end());
  }
  for (const std::string& n : names)
    if (const BoneState* b = in.findBone(n)) pts.push_back(vertebraPoint(*b));
  if (const BoneState* b = in.findBone(names.front())) *firstLength = vertebraLength(*b);
  if (pts.size() == 1) {
    const BoneState& b = *in.findBone(names.front());
    if (b.hasJoint("front") && b.hasJoint("back")) {
      glm::vec3 f = b.joint("front"), k = b.joint("back");
      pts.push_back(glm::length(f - outEnd) > glm::length(k - outEnd) ? f : k);
    }
  }
  return pts;
}

// The own neighbour's bones of the series named in `names` (another animal's part may have more or
// fewer of them): its bones of the same bases, in the order the bases first appear, by index.
std::vector<std::string> sameSeries(const std::vector<std::string>& names, const PartAsset& own) {
  std::vector<BoneBase> bases;
  for (const std::string& n : names)
    if (auto b = parseBoneName(n); b && std::find(bases.begin(), bases.end(), b->base) == bases.end())
      bases.push_back(b->base);
  std::vector<std::pair<std::pair<size_t, int>, std::string>> found;
  for (const Bone& b : own.bones) {
    auto n = parseBoneName(b.name);
    if (!n) continue;
    auto at = std::find(bases.begin(), bases.end(), n->base);
    if (at != bases.end()) found.push_back({{size_t(at - bases.begin()), n->index}, b.name});
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> out;
  for (auto& f : found) out.push_back(f.second);
  return out;
}

// The bones `names` of the moving part's own neighbour `own` (an asset of the moving part's
// animal, in the fixed part's slot) as they would sit with the moving part: by its placement.
PartState ownNeighbourAtRest(const PartAsset& own, const std::vector<std::string>& names, const PartState& moving) {
  PartState p;
  p.slot = own.slot;
  p.asset = &own;
  for (const std::string& n : names)
    if (const Bone* b = own.findBone(n)) {
      BoneState s;
      s.name = b->name;
      s.asset = b;
      s.mesh.positions.reserve(b->mesh.positions.size());
      for (const glm::vec3& v : b->mesh.positions) s.mesh.positions.push_back(glm::vec3(moving.placement * glm::vec4(v, 1.0f)));
      p.bones.push_back(std::move(s));
    }
  return p;
}

void runVertebrae(PartState& moving, const PartState& fixed, const BonePlanEntry& e, bool movingIsOut,
                  const ConnectOptions& o, const PartAsset* ownNeighbour, ConnectionStats& st,
                  std::vector<std::string>& moved) {
  // Type 4 runs the neck's own series; type 3 the out part's.
  std::vector<std::string> outNames = movingIsOut ? e.out : e.in;
  std::vector<std::string> inNames = movingIsOut ? e.in : e.out;
  VertebraCurveInput vi;
  vi.outChain = orderedChain(outNames, moving.slot, fixed.slot);
  if (vi.outChain.empty()) return;
  const BoneState* last = moving.findBone(vi.outChain.back());
  glm::vec3 outEnd = last ? vertebraPoint(*last) : glm::vec3(0);
  vi.inPoints = inCurvePoints(fixed, inNames, moving.slot, outEnd, &vi.inFirstLength);
  if (vi.inPoints.empty()) {
    st.notes.push_back("no in vertebrae to run the spine curve to");
    return;
  }
  vi.restPlacement = moving.placement;
  if (ownNeighbour) {
    float unused = 0;
    const std::vector<std::string> ownNames = sameSeries(inNames, *ownNeighbour);
    if (!ownNames.empty())
      vi.restInPoints = inCurvePoints(ownNeighbourAtRest(*ownNeighbour, ownNames, moving), ownNames, moving.slot, outEnd, &unused);
  }
  vi.templateBone = e.target.templateBone;
  if (!movingIsOut) {
    // The neck's own template: its first target on the skull, if any.
    if (const BoneState* b = moving.findBone(vi.outChain.back()))
      if (b->asset)
        for (const BoneTarget& t : b->asset->targets)
          if (!t.templateBone.empty()) vi.templateBone = t.templateBone;
  }
  // Vertebrae that carry ribs stay (removing them would orphan the ribs).
  for (const std::string& n : vi.outChain) {
    auto bn = parseBoneName(n);
    if (!bn) continue;
    for (const BoneState& b : moving.bones) {
      auto rn = parseBoneName(b.name);
      if (rn && rn->base == BoneBase::Rib && rn->index == bn->index && bn->base == BoneBase::Thoracic)
        vi.protectedBones.push_back(n);
    }
  }
  VertebraCurveResult r = connectVertebrae(moving, vi, o.vertebrae);
  if (!r.ok) {
    st.notes.push_back(r.error);
    return;
  }
  st.made.vertebraeAdded += r.added;
  if (!r.insertedPath.empty()) st.made.extrusionPath = r.insertedPath;
  st.made.vertebraeRemoved += r.removed;
  st.largestJointGap = std::max(st.largestJointGap, r.gap);
  for (const std::string& n : r.moved) moved.push_back(n);
  st.bones.push_back({std::string(slotName(moving.slot)) + " vertebrae", "B (vertebra curve)", r.spacing, 1.0f});
}

// Notes every limb bone (rule A, the one that thickens allometrically) from `first` on that was
// stretched or shrunk far outside the allometric fit.
void noteStretchesOutsideFit(ConnectionStats& st, size_t first) {
  for (size_t i = first; i < st.bones.size(); ++i) {
    const BoneChange& b = st.bones[i];
    if (b.rule.rfind("A ", 0) != 0 || !outsideAllometricFit(b.lengthRatio)) continue;
    st.notes.push_back("warning: " + b.bone + ": length x" + formatFixed(b.lengthRatio, 2) +
                       " is outside the allometric fit (x" + formatFixed(1.0f / kAllometricFitLengthRatio, 2) + " to x" +
                       formatFixed(kAllometricFitLengthRatio, 0) + "); its thickness x" + formatFixed(b.diameterRatio, 2) +
                       " is extrapolated");
  }
}

std::string typeLabel(ConnectionType t) {
  return std::to_string(static_cast<int>(t)) + " " + std::string(connectionTypeName(t));
}

}  // namespace

int cranialRank(Slot s) {
  switch (s) {
    case Slot::Head: return 0;
    case Slot::Neck: return 1;
    case Slot::Chest: return 2;
    case Slot::Abdomen: return 3;
    case Slot::Tail: return 4;
    // The second trunk stands where the first chest's neck would be: its chest is cranial of
    // the first chest, its neck and head cranial of it.
    case Slot::Head2: return -2;
    case Slot::Neck2: return -1;
    case Slot::Chest2: return 0;
    default: return slotTrunk(s) == 2 ? 0 : 2;
  }
}

std::vector<std::string> orderedChain(std::vector<std::string> names, Slot part, Slot toward) {
  if (cranialRank(toward) < cranialRank(part)) std::reverse(names.begin(), names.end());
  return names;
}

glm::vec3 partLateralAxis(const PartState& part) {
  const Locator* pivot = part.findLocator("frame/pivot");
  const Locator* lat = part.findLocator("frame/lateral");
  if (pivot && lat) {
    glm::vec3 d = lat->position - pivot->position;
    if (glm::length(d) > 1e-7f) return glm::normalize(d);
  }
  glm::vec3 x = glm::vec3(part.placement * glm::vec4(1, 0, 0, 0));
  float l = glm::length(x);
  return l > 0 ? x / l : glm::vec3(1, 0, 0);
}

void connectBones(CreatureState& state, const PartConnection& c, const ConnectOptions& o,
                  ConnectionStats& st, const ConnectContext& ctx) {
  if (!state.part(c.out) || !state.part(c.in)) return;
  // Snapshots of both parts before this connection (copy on write keeps them intact).
  std::shared_ptr<const PartState> outBefore = state.snapshot(c.out);
  std::shared_ptr<const PartState> inBefore = state.snapshot(c.in);
  PartState* out = state.edit(c.out);
  const PartState* in = state.part(c.in);
  const size_t firstChange = st.bones.size();
  BonePlan plan = isExtraShoulder(c) ? BonePlan{} : isSecondTrunk(c) ? secondTrunkPlan(*out, *in) : planBones(*out, *in);
  for (const std::string& n : plan.notes) st.notes.push_back(n);
  const std::vector<BoneState>& before = outBefore->bones;
  std::vector<std::string> moved;
  bool sagittalMode = false;
  glm::vec3 lateral = partLateralAxis(*out);

  auto addRule = [&](ConnectionType t) {
    std::string label = typeLabel(t);
    if (std::find(st.rules.begin(), st.rules.end(), label) == st.rules.end()) st.rules.push_back(label);
  };

  if (isExtraShoulder(c)) {
    connectExtraShoulder(*out, *in, o, st, moved);
  } else if (usesManusPesSpecialCase(c.out) && !plan.entries.empty()) {
    addRule(ConnectionType::LimbBone);
    ManusPesResult r = connectManusPes(*out, *in, plan, o.allometry);
    for (const std::string& n : r.notes) st.notes.push_back(n);
    for (const BoneChange& b : r.changes) st.bones.push_back(b);
    st.largestJointGap = std::max(st.largestJointGap, r.gap);
    moved = r.moved;
  } else {
    for (const BonePlanEntry& e : plan.entries) {
      switch (e.type) {
        case ConnectionType::LimbBone:
        case ConnectionType::ScapulaToHumerus:
          addRule(e.type);
          runLimbEntry(*out, *in, e, o, st, moved);
          if (e.type == ConnectionType::ScapulaToHumerus) sagittalMode = true;
          break;
        case ConnectionType::VertebraToVertebraOrHead:
          addRule(e.type);
          // A second chest's own neighbour at rest was its abdomen, not a chest: no rest junction.
          runVertebrae(*out, *in, e, true, o, isSecondTrunk(c) ? nullptr : ctx.outOwnIn, st, moved);
          break;
        case ConnectionType::HeadToNeckVertebra: {
          addRule(e.type);
          std::vector<std::string> inMoved;
          PartState* neck = state.edit(c.in);
          in = neck;
          runVertebrae(*neck, *out, e, false, o, ctx.inOwnOut, st, inMoved);
          followMovedBones(*neck, inBefore->bones, inMoved, FollowMode::Nearest, partLateralAxis(*neck), st);
          moveLocatorsWithBones(*neck, inBefore->bones);
          ++neck->version;
          st.notes.push_back("head -> neck: the skull stays; the neck's vertebrae run to it");
          break;
        }
        case ConnectionType::PelvisToThigh: {
          addRule(e.type);
          if (moveAndWidenPelvis(*out, *in, e, lateral, ctx.outHoldsJoints, st))
            moved.insert(moved.end(), e.out.begin(), e.out.end());
          sagittalMode = true;
          break;
        }
        default:
          // Types 5, 6, 7, 9 are followers inside the out part, handled below.
          break;
      }
    }
  }
  if (sagittalMode) {
    addRule(ConnectionType::VertebraToScapulaOrPelvis);
    if (baseSlot(c.out) == Slot::Chest) addRule(ConnectionType::RibsToScapula);
  } else if (!moved.empty() && (baseSlot(c.out) == Slot::Chest || c.out == Slot::Abdomen)) {
    addRule(baseSlot(c.out) == Slot::Chest ? ConnectionType::RibsToChestVertebra
                                 : ConnectionType::PelvisOrSternumToAbdomenVertebra);
  }
  FollowMode mode = FollowMode::Nearest;
  if (sagittalMode) mode = ctx.outHoldsJoints ? FollowMode::SideOnly : FollowMode::SagittalShift;
  if (sagittalMode && ctx.outHoldsJoints)
    st.notes.push_back(std::string(slotName(c.out)) +
                       " already holds another joint: only this side deforms (no shift of the whole part)");
  followMovedBones(*out, before, moved, mode, lateral, st);
  moveLocatorsWithBones(*out, before);
  ++out->version;
  noteStretchesOutsideFit(st, firstChange);
}

}  // namespace bm
