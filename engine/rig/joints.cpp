// The joint hierarchy (contract in joints.h).
#include "engine/text.h"
#include "engine/rig/joints.h"

#include <array>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include <glm/geometric.hpp>

#include "engine/bone_names.h"
#include "engine/rig/bone_frame.h"
#include "engine/rig/rig_detail.h"

namespace bm {
namespace {

using rig_detail::RigChains;

// A joint shorter than this (metres) has no direction of its own: its frame takes the bone's
// principal axis. A tenth of a millimetre, below any bone of a creature.
constexpr float kMinJointLength = 1e-4f;
// A bone whose +Y runs within this cosine of the vertical takes forward (+Z) as its frame's
// reference instead of up (about 25 degrees from vertical), so the frame never degenerates.
constexpr float kNearVerticalCos = 0.9f;

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

float segmentDistance(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 ab = b - a;
  const float len2 = glm::dot(ab, ab);
  const float t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * ab));
}

glm::mat4 restFrame(const glm::vec3& head, const glm::vec3& tail, const glm::vec3& fallbackAxis) {
  glm::vec3 y = tail - head;
  y = glm::length(y) >= kMinJointLength ? glm::normalize(y) : fallbackAxis;
  const glm::vec3 ref = std::fabs(y.y) > kNearVerticalCos ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  const glm::vec3 z = glm::normalize(ref - glm::dot(ref, y) * y);
  const glm::vec3 x = glm::cross(y, z);
  glm::mat4 m(1.0f);
  m[0] = glm::vec4(x, 0);
  m[1] = glm::vec4(y, 0);
  m[2] = glm::vec4(z, 0);
  m[3] = glm::vec4(head, 1);
  return m;
}

struct Ends {
  glm::vec3 head{0}, tail{0};
};

// A vertebra runs back -> front on the forward spine and front -> back on the tail.
Ends boneEnds(const BoneState& b, bool reversed) {
  if (b.hasJoint("back") && b.hasJoint("front")) {
    const glm::vec3 back = b.joint("back"), front = b.joint("front");
    return reversed ? Ends{front, back} : Ends{back, front};
  }
  const BoneFrame f = boneFrame(b);
  return {f.base, f.base + f.axis * f.length};
}

// Rank along a digit chain: carpal or tarsal, metapodial, then the phalanges in order.
int digitRank(const BoneName& n) {
  switch (n.base) {
    case BoneBase::Carpal:
    case BoneBase::Tarsal: return 0;
    case BoneBase::Metacarpal:
    case BoneBase::Metatarsal: return 1;
    default: return 1 + std::max(n.sub, 0);
  }
}

bool isVertebra(BoneBase b) { return boneClass(b) == BoneClass::Vertebra; }

struct Builder {
  const CreatureState& state;
  Rig rig;
  RigChains chains;
  std::map<std::pair<int, std::string>, int> jointOf;  // (slot, bone) -> joint

  const BoneState* bone(Slot s, const std::string& name) const {
    const PartState* p = state.part(s);
    return p ? p->findBone(name) : nullptr;
  }
  int joint(Slot s, const std::string& name) const {
    auto it = jointOf.find({int(s), name});
    return it == jointOf.end() ? -1 : it->second;
  }

  int add(Slot s, const BoneState* b, const Ends& e, int parent) {
    RigJoint j;
    j.slot = s;
    j.bone = b ? b->name : std::string();
    j.name = rig_detail::defaultJointName(s, j.bone);
    j.parent = parent < 0 && !rig.joints.empty() ? 0 : parent;
    j.head = e.head;
    j.tail = e.tail;
    j.length = glm::length(e.tail - e.head);
    const glm::vec3 fallback = b ? boneFrame(*b).axis : glm::vec3(0, 0, 1);
    j.rest = restFrame(e.head, e.tail, fallback);
    rig.joints.push_back(j);
    const int index = int(rig.joints.size()) - 1;
    if (b) jointOf[{int(s), b->name}] = index;
    return index;
  }

  // The spine joint (pelvis, forward chain, tail) nearest to p; -1 when there is none.
  int nearestSpine(const glm::vec3& p, std::optional<Slot> only = std::nullopt) const {
    int best = -1;
    float bestD = std::numeric_limits<float>::infinity();
    auto consider = [&](int j) {
      const RigJoint& r = rig.joints[std::size_t(j)];
      if (only && r.slot != *only) return;
      const float d = segmentDistance(p, r.head, r.tail);
      if (d < bestD) bestD = d, best = j;
    };
    for (int j : chains.spine) consider(j);
    for (int j : chains.tail) consider(j);
    return best;
  }

  // A part's vertebrae of the given bases, in series order (ascending index, sacral bones first).
  std::vector<const BoneState*> vertebrae(Slot s, bool tail) const {
    // Series in spine order (a second chest carries its lumbars after its thoracics), then by number.
    std::vector<std::pair<std::array<int, 3>, const BoneState*>> found;
    const PartState* p = state.part(s);
    if (!p) return {};
    for (const BoneState& b : p->bones) {
      auto n = parseBoneName(b.name);
      if (!n || !isVertebra(n->base)) continue;
      const bool isTail = n->base == BoneBase::Caudal || n->base == BoneBase::Pygostyle;
      if (isTail != tail) continue;
      const bool sacral = n->base == BoneBase::Sacrum || n->base == BoneBase::Synsacrum;
      const int order = n->base == BoneBase::Pygostyle ? std::numeric_limits<int>::max() : n->index;
      found.push_back({{sacral ? 0 : 1, int(n->base), order}, &b});
    }
    std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<const BoneState*> out;
    for (const auto& f : found) out.push_back(f.second);
    return out;
  }

  void buildSpine();
  void buildTail();
  void buildHead();
  void buildShoulders();
  int limbParent(Slot s, const glm::vec3& head);
  void buildLimbSegment(Slot s);
  void buildAutopod(Slot s);
  void attachOtherBones();
};

void Builder::buildSpine() {
  int parent = -1;
  if (const BoneState* pelvis = bone(Slot::Abdomen, "Pelvis")) {
    Ends e = boneEnds(*pelvis, false);
    if (pelvis->hasJoint("centre")) e.head = pelvis->joint("centre");
    // It points to the sacrum's front, or without a sacrum to the rearmost lumbar's front.
    auto spine = vertebrae(Slot::Abdomen, false);  // sacral bones first, then by number
    if (!spine.empty()) {
      auto n = parseBoneName(spine.front()->name);
      const bool sacral = n && (n->base == BoneBase::Sacrum || n->base == BoneBase::Synsacrum);
      e.tail = boneEnds(sacral ? *spine.front() : *spine.back(), false).tail;
    }
    parent = add(Slot::Abdomen, pelvis, e, -1);
    chains.spine.push_back(parent);
  }
  // Rear to front: the abdomen's sacrum then lumbars, the thoracics, the cervicals, each series
  // from its highest number (vertebrae are numbered from the head); a second trunk's (a centaur's)
  // thoracics and cervicals continue from the first chest's front, where its neck would be.
  for (Slot s : {Slot::Abdomen, Slot::Chest, Slot::Neck, Slot::Chest2, Slot::Neck2}) {
    std::vector<const BoneState*> v = vertebrae(s, false);  // sacral bones first, then by number
    auto firstSeries = std::find_if(v.begin(), v.end(), [](const BoneState* b) {
      auto n = parseBoneName(b->name);
      return n && n->base != BoneBase::Sacrum && n->base != BoneBase::Synsacrum;
    });
    std::reverse(firstSeries, v.end());
    for (const BoneState* b : v) {
      parent = add(s, b, boneEnds(*b, false), parent);
      chains.spine.push_back(parent);
    }
  }
}

void Builder::buildTail() {
  int parent = -1;
  for (const char* sacral : {"Sacrum", "Synsacrum"})
    if (parent < 0) parent = joint(Slot::Abdomen, sacral);
  if (parent < 0 && !chains.spine.empty()) parent = chains.spine.front();
  for (Slot s : {Slot::Abdomen, Slot::Tail})
    for (const BoneState* b : vertebrae(s, true)) {
      const Ends e = boneEnds(*b, true);
      if (parent < 0) parent = nearestSpine(e.head);
      parent = add(s, b, e, parent);
      chains.tail.push_back(parent);
    }
}

void Builder::buildHead() {
  // A centaur's head is its second trunk's (its first chest has no neck).
  const Slot head = state.part(Slot::Head) ? Slot::Head : Slot::Head2;
  const BoneState* skull = bone(head, "Skull");
  const BoneState* jaw = bone(head, "Mandible");
  int parent = chains.spine.empty() ? -1 : chains.spine.back();
  if (skull) {
    parent = add(head, skull, boneEnds(*skull, false), parent);
    chains.spine.push_back(parent);
  }
  if (jaw) chains.jaw = add(head, jaw, boneEnds(*jaw, false), parent);
}

void Builder::buildShoulders() {
  for (int side = 0; side < 2; ++side) {
    const BoneState* scapula = bone(Slot::Chest, side == 0 ? "LtScapula" : "RtScapula");
    if (!scapula) continue;
    const Ends e = boneEnds(*scapula, false);
    int parent = nearestSpine(e.head, Slot::Chest);
    if (parent < 0) parent = nearestSpine(e.head);
    chains.shoulder[std::size_t(side)] = add(Slot::Chest, scapula, e, parent);
  }
}

// The joint a limb part hangs from: the segment above it, else the one above that, up to the
// scapula (arms), the pelvis (legs) or the nearest spine joint.
int Builder::limbParent(Slot s, const glm::vec3& head) {
  for (std::optional<Slot> up = proximalSlot(s); up; up = proximalSlot(*up)) {
    const Region r = slotRegion(*up);
    if (r == Region::Chest && slotRegion(s) == Region::UpperArm && !isExtraSlot(s)) {
      const int scapula = chains.shoulder[slotSide(s) == Side::Left ? 0 : 1];
      if (scapula >= 0) return scapula;
    }
    if (r == Region::Chest || r == Region::Abdomen) {
      if (r == Region::Abdomen && !chains.spine.empty() && rig.joints[std::size_t(chains.spine[0])].bone == "Pelvis")
        return chains.spine[0];
      const int j = nearestSpine(head, *up);
      return j >= 0 ? j : nearestSpine(head);
    }
    if (chains.main[std::size_t(*up)] >= 0) return chains.main[std::size_t(*up)];
  }
  return nearestSpine(head);
}

// An upper arm, forearm, thigh or lower leg: its first long bone of the preferred kinds.
void Builder::buildLimbSegment(Slot s) {
  const PartState* p = state.part(s);
  if (!p) return;
  static const std::map<Region, std::vector<BoneBase>> kMain = {
      {Region::UpperArm, {BoneBase::Humerus}},
      {Region::Forearm, {BoneBase::Radius, BoneBase::Ulna}},
      {Region::Thigh, {BoneBase::Femur}},
      {Region::LowerLeg, {BoneBase::Tibia, BoneBase::Tibiotarsus, BoneBase::Fibula}},
  };
  const BoneState* main = nullptr;
  for (BoneBase want : kMain.at(slotRegion(s)))
    for (const BoneState& b : p->bones) {
      auto n = parseBoneName(b.name);
      if (!main && n && n->base == want) main = &b;
    }
  for (const BoneState& b : p->bones) {
    auto n = parseBoneName(b.name);
    if (!main && n && boneClass(n->base) == BoneClass::LongBone) main = &b;
  }
  if (!main) return;
  const Ends e = boneEnds(*main, false);
  chains.main[std::size_t(s)] = add(s, main, e, limbParent(s, e.head));
}

// A manus or pes: its hand or foot joint, then every digit chain from it.
void Builder::buildAutopod(Slot s) {
  const PartState* p = state.part(s);
  if (!p) return;
  const BoneState* single = nullptr;
  std::map<int, std::vector<std::pair<int, const BoneState*>>> digits;
  for (const BoneState& b : p->bones) {
    auto n = parseBoneName(b.name);
    if (!n) continue;
    if (n->base == BoneBase::Carpometacarpus || n->base == BoneBase::Tarsometatarsus) {
      if (!single) single = &b;
    } else if (boneClass(n->base) == BoneClass::LongBone && n->index >= 0) {
      digits[n->index].push_back({digitRank(*n), &b});
    }
  }
  for (auto& [d, chain] : digits)
    std::stable_sort(chain.begin(), chain.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  Ends hand;
  if (single) {
    hand = boneEnds(*single, false);
  } else if (!digits.empty()) {
    // The part's own joint: from the mean of the digits' first ends to the mean of their metapodials' ends.
    glm::vec3 from(0), to(0);
    for (const auto& [d, chain] : digits) {
      from += boneEnds(*chain.front().second, false).head;
      const BoneState* meta = chain.size() > 1 && chain[0].first == 0 ? chain[1].second : chain[0].second;
      to += boneEnds(*meta, false).tail;
    }
    hand = {from / float(digits.size()), to / float(digits.size())};
  } else {
    return;
  }
  const int handJoint = add(s, single, hand, limbParent(s, hand.head));
  chains.main[std::size_t(s)] = handJoint;
  std::vector<int> longest;
  float longestLength = -1;
  for (const auto& [d, chain] : digits) {
    int parent = handJoint;
    std::vector<int> joints;
    float length = 0;
    for (const auto& [rank, b] : chain) {
      parent = add(s, b, boneEnds(*b, false), parent);
      if (rank < 2) continue;  // the toe is the phalanges, not the tarsal and metatarsal before them
      joints.push_back(parent);
      length += rig.joints[std::size_t(parent)].length;
    }
    if (joints.size() > longest.size() || (joints.size() == longest.size() && length > longestLength))
      longest = joints, longestLength = length;
  }
  if (slotRegion(s) == Region::Pes) chains.toe[slotSide(s) == Side::Left ? 0 : 1] = longest;
}

// Every bone that is not a joint moves with one: a rib with its thoracic, others with the nearest
// joint of their part (else of the creature).
void Builder::attachOtherBones() {
  for (Slot s : allPartSlots()) {
    const PartState* p = state.part(s);
    if (!p) continue;
    for (const BoneState& b : p->bones) {
      int j = joint(s, b.name);
      auto n = parseBoneName(b.name);
      if (j < 0 && n && n->base == BoneBase::Rib) {
        j = joint(s, "Thoracic" + zeroPadded(n->index, 2));
      }
      if (j < 0) {
        const glm::vec3 c = boneFrame(b).base;
        float best = std::numeric_limits<float>::infinity();
        for (int pass = 0; pass < 2 && j < 0; ++pass)
          for (std::size_t k = 0; k < rig.joints.size(); ++k) {
            const RigJoint& r = rig.joints[k];
            if (pass == 0 && r.slot != s) continue;
            const float d = segmentDistance(c, r.head, r.tail);
            if (d < best) best = d, j = int(k);
          }
      }
      rig.bones.push_back({s, b.name, std::max(j, 0)});
    }
  }
}

// A helper's name: its joint's with `_Half`, before a Rigify side suffix (`forearm_half.L`).
std::string helperName(const std::string& of, RigNaming naming) {
  const bool sided = of.size() > 2 && of[of.size() - 2] == '.' && (of.back() == 'L' || of.back() == 'R');
  if (naming == RigNaming::Rigify && sided) return of.substr(0, of.size() - 2) + "_half" + of.substr(of.size() - 2);
  return of + "_Half";
}

// A helper joint for every elbow, knee, wrist and ankle (joints.h, "Helper joints"), after every
// other joint, in slot order.
void addHelperJoints(Rig& rig, const RigChains& chains, RigNaming naming) {
  for (Slot s : allPartSlots()) {
    const Region r = slotRegion(s);
    if (r != Region::Forearm && r != Region::LowerLeg && r != Region::Manus && r != Region::Pes) continue;
    const int of = chains.main[std::size_t(s)];
    if (of < 0 || rig.joints[std::size_t(of)].parent < 0) continue;
    RigJoint h = rig.joints[std::size_t(of)];
    h.name = helperName(h.name, naming);
    h.halfOf = of;
    rig.joints.push_back(h);
  }
}

std::string checkFinite(const CreatureState& state) {
  bool any = false;
  for (Slot s : allPartSlots()) {
    const PartState* p = state.part(s);
    if (!p) continue;
    for (const BoneState& b : p->bones) {
      any = any || !b.mesh.positions.empty();
      for (const glm::vec3& v : b.mesh.positions)
        if (!finite(v)) return std::string(slotName(s)) + "/" + b.name + ": a vertex is not a finite number";
    }
  }
  return any ? std::string() : "the creature has no bones";
}

}  // namespace

int Rig::find(std::string_view name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return int(i);
  return -1;
}

Rig buildRig(const CreatureState& state, RigNaming naming) {
  Builder b{state, {}, {}, {}};
  if (std::string e = checkFinite(state); !e.empty()) {
    b.rig.error = e;
    return b.rig;
  }
  b.buildSpine();
  b.buildTail();
  b.buildHead();
  b.buildShoulders();
  for (int instance = 1; instance <= kMaxSlotInstance; ++instance)
    for (Region r : {Region::UpperArm, Region::Forearm, Region::Manus, Region::Thigh, Region::LowerLeg, Region::Pes})
      for (Side side : {Side::Left, Side::Right}) {
        const std::optional<Slot> s = instanceSlot(slotOf(r, side), instance);
        if (!s) continue;
        if (r == Region::Manus || r == Region::Pes)
          b.buildAutopod(*s);
        else
          b.buildLimbSegment(*s);
      }
  if (b.rig.joints.empty()) {
    b.rig.error = "the creature has no bone that moves on its own (no vertebra, girdle or limb bone)";
    return b.rig;
  }
  b.attachOtherBones();
  if (naming == RigNaming::Rigify) rig_detail::applyRigifyNames(b.rig, b.chains);
  addHelperJoints(b.rig, b.chains, naming);
  rig_detail::makeNamesUnique(b.rig);
  return b.rig;
}

}  // namespace bm
