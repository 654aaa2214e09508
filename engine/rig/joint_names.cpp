// Joint names (joints.h, docs/formats.md "Joint names").
#include <algorithm>
#include <cctype>
#include <set>
#include <string>

#include "engine/rig/rig_detail.h"

namespace bm {

bool validJointName(std::string_view name, RigNaming naming) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
  for (char c : name) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || (naming == RigNaming::Rigify && c == '.');
    if (!ok || static_cast<unsigned char>(c) >= 0x80) return false;
  }
  return true;
}

std::string rigSlotName(Slot s) {
  std::string name(slotName(s));
  name.erase(std::remove(name.begin(), name.end(), '#'), name.end());
  return name;
}

namespace rig_detail {
namespace {

// "spine", "spine.001", ...: Rigify's numbering of a chain.
std::string numbered(const std::string& base, std::size_t k) {
  if (k == 0) return base;
  std::string n = std::to_string(k);
  return base + "." + std::string(n.size() < 3 ? 3 - n.size() : 0, '0') + n;
}

std::string sideSuffix(Slot s) { return slotSide(s) == Side::Left ? ".L" : ".R"; }

const char* rigifyLimbName(Region r) {
  switch (r) {
    case Region::UpperArm: return "upper_arm";
    case Region::Forearm: return "forearm";
    case Region::Manus: return "hand";
    case Region::Thigh: return "thigh";
    case Region::LowerLeg: return "shin";
    case Region::Pes: return "foot";
    default: return nullptr;
  }
}

}  // namespace

std::string defaultJointName(Slot slot, std::string_view bone) {
  const std::string slotStr = rigSlotName(slot);
  if (bone.empty()) return slotStr;
  const std::string_view side = sideName(slotSide(slot));
  if (!side.empty() && bone.substr(0, side.size()) == side) bone.remove_prefix(side.size());
  std::string name = slotStr + "_";
  for (char c : bone) name += validJointName(std::string(1, c)) || std::isdigit(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

void applyRigifyNames(Rig& rig, const RigChains& c) {
  auto set = [&](int j, std::string name) {
    if (j >= 0) rig.joints[std::size_t(j)].name = std::move(name);
  };
  for (std::size_t k = 0; k < c.spine.size(); ++k) set(c.spine[k], numbered("spine", k));
  for (std::size_t k = 0; k < c.tail.size(); ++k) set(c.tail[k], numbered("tail", k));
  set(c.jaw, "jaw");
  set(c.shoulder[0], "shoulder.L");
  set(c.shoulder[1], "shoulder.R");
  for (Slot s : allSlots())
    if (const char* base = rigifyLimbName(slotRegion(s))) set(c.main[std::size_t(s)], base + sideSuffix(s));
  for (int side = 0; side < 2; ++side)
    for (std::size_t k = 0; k < c.toe[std::size_t(side)].size(); ++k)
      set(c.toe[std::size_t(side)][k], numbered(side == 0 ? "toe.L" : "toe.R", k));
}

void makeNamesUnique(Rig& rig) {
  std::set<std::string> used;
  for (RigJoint& j : rig.joints) {
    std::string name = j.name;
    for (int k = 2; used.count(name); ++k) name = j.name + "_" + std::to_string(k);
    j.name = name;
    used.insert(name);
  }
}

}  // namespace rig_detail
}  // namespace bm
