#include "engine/builder/connections.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "engine/bone_names.h"
#include "engine/builder/skeleton.h"

namespace bm::builder {
namespace {

struct Meeting {
  std::string joint;      // the out bone's joint that meets the in bone
  std::string align1, align2;
};

// The meeting and alignment joints of a bone for a connection at `end` (proximal or distal
// for limb bones; front or back for vertebrae; the scapula's glenoid; the skull's base).
Meeting meetingJoints(const Bone& b, const std::string& end) {
  if (b.findJoint("proximalAlign1"))
    return {end, end + "Align1", end + "Align2"};
  if (b.findJoint("glenoid")) return {"glenoid", "glenoidAlign1", "glenoidAlign2"};
  if (b.findJoint("front")) return {end, "mid", end == "front" ? "back" : "front"};
  if (b.findJoint("base")) return {"base", "tip", "tip"};
  if (b.findJoint("LtAcetabulum")) return {end, "centre", "sacral"};
  return {end, end, end};
}

glm::vec3 jointAt(const Bone& b, const std::string& name) {
  const Joint* j = b.findJoint(name);
  return j ? b.jointPosition(*j) : glm::vec3(0);
}

std::vector<std::string> seriesMembers(const PartAsset& p, const std::string& prefix) {
  return expandSeries(prefix, p.boneNames());
}

class Linker {
 public:
  Linker(std::array<PartAsset, kSlotCount>& parts, const std::array<bool, kSlotCount>& present)
      : parts_(parts), present_(present) {}

  PartAsset& part(Slot s) { return parts_[static_cast<int>(s)]; }
  bool has(Slot s) const { return present_[static_cast<int>(s)]; }
  Bone* bone(Slot s, const std::string& name) {
    for (Bone& b : part(s).bones)
      if (b.name == name) return &b;
    return nullptr;
  }

  void target(Bone& b, const std::string& to, ConnectionType type, ChainDirection chain,
              const std::string& templ = {}, const std::string& joint = {}) {
    for (const BoneTarget& t : b.targets)
      if (t.bone == to) return;
    BoneTarget t;
    t.bone = to;
    t.type = type;
    t.chain = chain;
    t.templateBone = templ;
    t.joint = joint;
    b.targets.push_back(t);
  }

  // One cross-part entry. outEntry / inEntry are bone names or series ("Cervical*");
  // meetOut / meetIn name the bones that actually meet (for the locator), outEnd the out
  // bone's meeting joint.
  void link(Slot out, Slot in, const std::string& outEntry, const std::string& inEntry,
            const std::string& meetOut, const std::string& meetIn, const std::string& outEnd,
            ConnectionType type, ChainDirection chain, const std::string& templ = {},
            const std::string& joint = {}) {
    if (!has(out)) return;
    PartAsset& po = part(out);
    // Targets on every out member.
    std::vector<std::string> outs;
    if (outEntry.back() == '*') outs = seriesMembers(po, outEntry.substr(0, outEntry.size() - 1));
    else outs = {outEntry};
    bool any = false;
    for (const std::string& o : outs)
      if (Bone* b = bone(out, o)) {
        target(*b, inEntry, type, chain, templ, joint);
        any = true;
      }
    if (!any) return;
    ConnectionList* list = nullptr;
    for (ConnectionList& c : po.connections)
      if (c.in == in) list = &c;
    if (!list) {
      po.connections.push_back({in, {}});
      list = &po.connections.back();
    }
    list->entries.push_back({outEntry, inEntry});
    // Locators on the in bone, where the out bone's joints sit at rest.
    if (!has(in)) return;
    const Bone* mo = bone(out, meetOut);
    if (!mo || !bone(in, meetIn)) return;
    const Meeting m = meetingJoints(*mo, outEnd);
    const std::string base = meetIn + "/" + meetOut + "/";
    auto add = [&](const std::string& role, const std::string& j) {
      const std::string name = base + role;
      for (const Locator& l : part(in).locators)
        if (l.name == name) return;
      part(in).locators.push_back({name, jointAt(*mo, j)});
    };
    add("connect", m.joint);
    add("align1", m.align1);
    add("align2", m.align2);
  }

 private:
  std::array<PartAsset, kSlotCount>& parts_;
  const std::array<bool, kSlotCount>& present_;
};

std::string lastOf(const PartAsset& p, const std::string& prefix) {
  const auto m = expandSeries(prefix, p.boneNames());
  return m.empty() ? std::string() : m.back();
}
std::string firstOf(const PartAsset& p, const std::string& prefix) {
  const auto m = expandSeries(prefix, p.boneNames());
  return m.empty() ? std::string() : m.front();
}

// The autopod bones that meet the lower limb: carpals / tarsals, or the fused metapodial.
std::vector<std::string> autopodRoots(const PartAsset& p, bool fore) {
  std::vector<std::string> out;
  for (const Bone& b : p.bones) {
    const auto n = parseBoneName(b.name);
    if (!n) continue;
    if (n->base == BoneBase::Carpal || n->base == BoneBase::Tarsal || n->base == BoneBase::Carpometacarpus ||
        n->base == BoneBase::Tarsometatarsus)
      out.push_back(b.name);
  }
  (void)fore;
  return out;
}

}  // namespace

void addConnections(const Specimen& s, std::array<PartAsset, kSlotCount>& parts,
                    const std::array<bool, kSlotCount>& present) {
  Linker k(parts, present);
  using CT = ConnectionType;
  const auto P2D = ChainDirection::ProximalToDistal;
  const auto D2P = ChainDirection::DistalToProximal;
  const bool bird = s.plan == BodyPlan::Bird;
  PartAsset& neck = k.part(Slot::Neck);
  PartAsset& chest = k.part(Slot::Chest);
  PartAsset& abd = k.part(Slot::Abdomen);
  PartAsset& tail = k.part(Slot::Tail);
  const std::string c1 = firstOf(neck, "Cervical"), cN = lastOf(neck, "Cervical");
  const std::string t1 = firstOf(chest, "Thoracic"), tN = lastOf(chest, "Thoracic");
  const std::string sacrum = bird ? "Synsacrum" : "Sacrum";
  // Without lumbar vertebrae (birds, theropods) the sacrum is the abdomen's front vertebra.
  const bool noLumbar = bird || s.spine.lumbar == 0;
  const std::string l1 = noLumbar ? sacrum : firstOf(abd, "Lumbar");
  const std::string abdFront = noLumbar ? sacrum : "Lumbar*";
  const std::string ca1 = s.hasTailPart ? firstOf(tail, "Caudal") : "Caudal01";

  // Spine and head.
  k.link(Slot::Head, Slot::Neck, "Skull", "Cervical*", "Skull", c1, "base", CT::HeadToNeckVertebra, D2P);
  k.link(Slot::Neck, Slot::Head, "Cervical*", "Skull", c1, "Skull", "front", CT::VertebraToVertebraOrHead, P2D, c1);
  k.link(Slot::Neck, Slot::Chest, "Cervical*", "Thoracic*", cN, t1, "back", CT::VertebraToVertebraOrHead, D2P, cN);
  k.link(Slot::Chest, Slot::Neck, "Thoracic*", "Cervical*", t1, cN, "front", CT::VertebraToVertebraOrHead, P2D, t1);
  k.link(Slot::Chest, Slot::Abdomen, "Thoracic*", abdFront, tN, l1, "back", CT::VertebraToVertebraOrHead, D2P, tN);
  k.link(Slot::Chest, Slot::Abdomen, "Sternum", abdFront, "Sternum", l1, "back",
         CT::PelvisOrSternumToAbdomenVertebra, D2P);
  if (noLumbar) k.link(Slot::Abdomen, Slot::Chest, sacrum, "Thoracic*", sacrum, tN, "front", CT::VertebraToVertebraOrHead, P2D, sacrum);
  else k.link(Slot::Abdomen, Slot::Chest, "Lumbar*", "Thoracic*", l1, tN, "front", CT::VertebraToVertebraOrHead, P2D, l1);
  k.link(Slot::Abdomen, Slot::Tail, sacrum, "Caudal*", sacrum, ca1, "back", CT::VertebraToVertebraOrHead, D2P, sacrum);
  k.link(Slot::Tail, Slot::Abdomen, "Caudal*", sacrum, ca1, sacrum, "front", CT::VertebraToVertebraOrHead, P2D, ca1);

  for (Side side : {Side::Left, Side::Right}) {
    const std::string sd(sideName(side));
    auto S = [&](Region r) { return slotOf(r, side); };
    // Shoulder.
    k.link(Slot::Chest, S(Region::UpperArm), sd + "Scapula", sd + "Humerus", sd + "Scapula", sd + "Humerus",
           "glenoid", CT::ScapulaToHumerus, P2D);
    k.link(S(Region::UpperArm), Slot::Chest, sd + "Humerus", sd + "Scapula", sd + "Humerus", sd + "Scapula",
           "proximal", CT::LimbBone, D2P);
    // Elbow.
    k.link(S(Region::UpperArm), S(Region::Forearm), sd + "Humerus", sd + "Radius", sd + "Humerus", sd + "Radius",
           "distal", CT::LimbBone, P2D);
    for (const char* b : {"Radius", "Ulna"})
      k.link(S(Region::Forearm), S(Region::UpperArm), sd + b, sd + "Humerus", sd + b, sd + "Humerus", "proximal",
             CT::LimbBone, D2P);
    // Wrist: the radius meets the medial carpals, the ulna the lateral ones.
    const auto manusRoots = autopodRoots(k.part(S(Region::Manus)), true);
    for (std::size_t i = 0; i < manusRoots.size(); ++i) {
      const bool lateral = manusRoots.size() > 1 && i >= (manusRoots.size() + 1) / 2 && k.bone(S(Region::Forearm), sd + "Ulna");
      const std::string lower = sd + (lateral ? "Ulna" : "Radius");
      k.link(S(Region::Manus), S(Region::Forearm), manusRoots[i], lower, manusRoots[i], lower, "proximal",
             CT::LimbBone, D2P);
    }
    if (!manusRoots.empty()) {
      const std::string mid = manusRoots[(manusRoots.size() - 1) / 2];
      k.link(S(Region::Forearm), S(Region::Manus), sd + "Radius", mid, sd + "Radius", mid, "distal", CT::LimbBone, P2D);
      if (k.bone(S(Region::Forearm), sd + "Ulna")) {
        const std::string lat = manusRoots.back();
        k.link(S(Region::Forearm), S(Region::Manus), sd + "Ulna", lat, sd + "Ulna", lat, "distal", CT::LimbBone, P2D);
      }
    }
    // Hip.
    k.link(Slot::Abdomen, S(Region::Thigh), "Pelvis", sd + "Femur", "Pelvis", sd + "Femur", sd + "Acetabulum",
           CT::PelvisToThigh, P2D, {}, sd + "Acetabulum");
    k.link(S(Region::Thigh), Slot::Abdomen, sd + "Femur", "Pelvis", sd + "Femur", "Pelvis", "proximal", CT::LimbBone, D2P);
    // Knee.
    const std::string tib = sd + (bird ? "Tibiotarsus" : "Tibia");
    k.link(S(Region::Thigh), S(Region::LowerLeg), sd + "Femur", tib, sd + "Femur", tib, "distal", CT::LimbBone, P2D);
    k.link(S(Region::LowerLeg), S(Region::Thigh), tib, sd + "Femur", tib, sd + "Femur", "proximal", CT::LimbBone, D2P);
    if (k.bone(S(Region::LowerLeg), sd + "Fibula"))
      k.link(S(Region::LowerLeg), S(Region::Thigh), sd + "Fibula", sd + "Femur", sd + "Fibula", sd + "Femur", "proximal",
             CT::LimbBone, D2P);
    // Ankle.
    const auto pesRoots = autopodRoots(k.part(S(Region::Pes)), false);
    for (std::size_t i = 0; i < pesRoots.size(); ++i) {
      const bool lateral = pesRoots.size() > 1 && i >= (pesRoots.size() + 1) / 2 && !bird;
      const std::string lower = lateral && k.bone(S(Region::LowerLeg), sd + "Fibula") ? sd + "Fibula" : tib;
      k.link(S(Region::Pes), S(Region::LowerLeg), pesRoots[i], lower, pesRoots[i], lower, "proximal", CT::LimbBone, D2P);
    }
    if (!pesRoots.empty()) {
      const std::string mid = pesRoots[(pesRoots.size() - 1) / 2];
      k.link(S(Region::LowerLeg), S(Region::Pes), tib, mid, tib, mid, "distal", CT::LimbBone, P2D);
      if (k.bone(S(Region::LowerLeg), sd + "Fibula") && !bird) {
        const std::string lat = pesRoots.back();
        k.link(S(Region::LowerLeg), S(Region::Pes), sd + "Fibula", lat, sd + "Fibula", lat, "distal", CT::LimbBone, P2D);
      }
    }
    // Within the manus and pes: each bone follows the one proximal to it (thesis 4.4.2).
    for (Region r : {Region::Manus, Region::Pes}) {
      PartAsset& ap = k.part(S(r));
      for (Bone& b : ap.bones) {
        const auto n = parseBoneName(b.name);
        if (!n) continue;
        std::string prev;
        const bool manus = r == Region::Manus;
        if (n->base == BoneBase::Metacarpal || n->base == BoneBase::Metatarsal) {
          prev = formatBoneName({n->side, n->base == BoneBase::Metacarpal ? BoneBase::Carpal : BoneBase::Tarsal, n->index, -1});
        } else if (n->base == BoneBase::Phalanx) {
          if (n->sub > 1) prev = formatBoneName({n->side, BoneBase::Phalanx, n->index, n->sub - 1});
          else prev = formatBoneName({n->side, manus ? BoneBase::Metacarpal : BoneBase::Metatarsal, n->index, -1});
          if (!ap.findBone(prev) && n->sub == 1) {
            prev = sd + (r == Region::Manus ? "Carpometacarpus" : "Tarsometatarsus");
            if (!ap.findBone(prev)) {
              prev = formatBoneName({n->side, manus ? BoneBase::Carpal : BoneBase::Tarsal, n->index, -1});
            }
          }
        }
        if (!prev.empty() && ap.findBone(prev)) k.target(b, prev, CT::LimbBone, D2P);
      }
    }
  }
  // Within the chest: ribs ride with their vertebra and stretch out to the scapula; vertebrae
  // shift with the scapulae; within the abdomen the pelvis follows the sacrum.
  for (Bone& b : chest.bones) {
    const auto n = parseBoneName(b.name);
    if (!n) continue;
    if (n->base == BoneBase::Rib) {
      const std::string vertebra = formatBoneName({Side::Center, BoneBase::Thoracic, n->index, -1});
      k.target(b, vertebra, CT::RibsToChestVertebra, ChainDirection::ProximalToDistal, {}, "head");
      k.target(b, std::string(sideName(n->side)) + "Scapula", CT::RibsToScapula, ChainDirection::ProximalToDistal, {}, "tip");
    } else if (n->base == BoneBase::Thoracic) {
      k.target(b, "LtScapula", CT::VertebraToScapulaOrPelvis, ChainDirection::ProximalToDistal);
      k.target(b, "RtScapula", CT::VertebraToScapulaOrPelvis, ChainDirection::ProximalToDistal);
    }
  }
  for (Bone& b : abd.bones) {
    const auto n = parseBoneName(b.name);
    if (!n) continue;
    if (n->base == BoneBase::Pelvis) k.target(b, sacrum, CT::PelvisOrSternumToAbdomenVertebra, ChainDirection::ProximalToDistal, {}, "sacral");
    else if (n->base == BoneBase::Lumbar) k.target(b, "Pelvis", CT::VertebraToScapulaOrPelvis, ChainDirection::ProximalToDistal);
    else if (n->base == BoneBase::Caudal) k.target(b, sacrum, CT::VertebraToVertebraOrHead, ChainDirection::ProximalToDistal, b.name);
  }
}

}  // namespace bm::builder
