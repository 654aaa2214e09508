#include "engine/import/joint_map.h"

#include <cctype>
#include <cstring>

#include <algorithm>
#include <map>

namespace bm::import {
namespace {

struct NameRule {
  const char* name;
  Region region;
};

// Mixamo's names without their "mixamorig:" prefix, for the left side ("Left" + name).
constexpr NameRule kMixamoSided[] = {
    {"Shoulder", Region::Chest}, {"Arm", Region::UpperArm}, {"ForeArm", Region::Forearm},
    {"Hand", Region::Manus},     {"UpLeg", Region::Thigh},  {"Leg", Region::LowerLeg},
    {"Foot", Region::Pes},       {"ToeBase", Region::Pes},  {"Toe_End", Region::Pes},
};
constexpr NameRule kMixamoCentre[] = {
    {"Hips", Region::Abdomen}, {"Spine", Region::Abdomen}, {"Spine1", Region::Chest}, {"Spine2", Region::Chest},
    {"Neck", Region::Neck},    {"Neck1", Region::Neck},    {"Head", Region::Head},    {"HeadTop_End", Region::Head},
};
// Rigify metarig limb names, before ".L" / ".R" (and any ".001" after it).
constexpr NameRule kRigifySided[] = {
    {"shoulder", Region::Chest}, {"breast", Region::Chest},     {"upper_arm", Region::UpperArm},
    {"forearm", Region::Forearm}, {"hand", Region::Manus},      {"pelvis", Region::Abdomen},
    {"thigh", Region::Thigh},     {"shin", Region::LowerLeg},   {"foot", Region::Pes},
    {"toe", Region::Pes},         {"heel", Region::Pes},        {"heel.02", Region::Pes},
};

Slot sided(Region r, Side s) {
  if (r == Region::Chest || r == Region::Abdomen || r == Region::Head || r == Region::Neck) return slotOf(r, Side::Center);
  return slotOf(r, s);
}

std::optional<Slot> ownName(const std::string& name) {
  if (auto s = slotFromName(name)) return s;  // a hand or foot joint: "LtManus"
  const auto us = name.find('_');
  if (us == std::string::npos) return std::nullopt;
  return slotFromName(name.substr(0, us));
}

std::optional<Slot> mixamoName(std::string name) {
  if (const auto colon = name.find(':'); colon != std::string::npos) name = name.substr(colon + 1);
  for (const NameRule& r : kMixamoCentre)
    if (name == r.name) return slotOf(r.region, Side::Center);
  for (Side side : {Side::Left, Side::Right}) {
    const std::string prefix = side == Side::Left ? "Left" : "Right";
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    for (const NameRule& r : kMixamoSided)
      if (rest == r.name) return sided(r.region, side);
    if (rest.rfind("Hand", 0) == 0) return sided(Region::Manus, side);  // LeftHandIndex1 ...
    if (rest.rfind("Foot", 0) == 0 || rest.rfind("Toe", 0) == 0) return sided(Region::Pes, side);
  }
  return std::nullopt;
}

std::optional<Slot> rigifyName(const std::string& name) {
  for (Side side : {Side::Left, Side::Right}) {
    const std::string mark = side == Side::Left ? ".L" : ".R";
    const auto at = name.find(mark);
    if (at == std::string::npos || (at + 2 != name.size() && name[at + 2] != '.')) continue;
    const std::string base = name.substr(0, at);
    for (const NameRule& r : kRigifySided)
      if (base == r.name) return sided(r.region, side);
  }
  if (name == "jaw" || name == "head") return Slot::Head;
  if (name == "tail" || name.rfind("tail.", 0) == 0) return Slot::Tail;
  return std::nullopt;
}

// "spine" -> 0, "spine.004" -> 4; -1 for any other name.
int rigifySpineIndex(const std::string& name) {
  if (name == "spine") return 0;
  if (name.size() == 9 && name.rfind("spine.", 0) == 0 &&
      std::all_of(name.begin() + 6, name.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::stoi(name.substr(6));
  return -1;
}

// The spine chain spine, spine.001, ... : up to the joint the thighs hang from, the abdomen; to
// the one the shoulders (or upper arms) hang from, the chest, its rear half going to the abdomen
// when the thighs hang from the first; after it the neck; the last, the head.
void mapRigifySpine(const SkinnedModel& m, std::vector<std::optional<Slot>>& slotOf) {
  std::map<int, int> chain;  // spine index -> joint
  for (std::size_t j = 0; j < m.joints.size(); ++j)
    if (int k = rigifySpineIndex(m.joints[j].name); k >= 0) chain[k] = static_cast<int>(j);
  if (chain.size() < 3) return;
  std::vector<int> order;
  for (const auto& [k, j] : chain) order.push_back(j);
  auto positionOfParentOf = [&](Region r) {
    for (std::size_t j = 0; j < m.joints.size(); ++j) {
      const auto s = rigifyName(m.joints[j].name);
      if (!s || slotRegion(*s) != r || m.joints[j].parent < 0) continue;
      const auto it = std::find(order.begin(), order.end(), m.joints[j].parent);
      if (it != order.end()) return static_cast<int>(it - order.begin());
    }
    return -1;
  };
  int shoulders = positionOfParentOf(Region::Chest);
  if (shoulders < 0) shoulders = positionOfParentOf(Region::UpperArm);
  int hips = std::max(0, positionOfParentOf(Region::Thigh));
  const int last = static_cast<int>(order.size()) - 1;
  if (shoulders < 0) shoulders = last - 1;
  const int chestFrom = std::max(hips + 1, (hips + shoulders + 1) / 2);
  for (int i = 0; i <= last; ++i) {
    Slot s = Slot::Abdomen;
    if (i == last) s = Slot::Head;
    else if (i > shoulders) s = Slot::Neck;
    else if (i >= chestFrom) s = Slot::Chest;
    // A joint already mapped (the mapping file, a rig's own slot) keeps its slot and its place
    // in the chain, so mapping one spine joint moves no other.
    if (!slotOf[order[i]]) slotOf[order[i]] = s;
  }
}

// A joint below the head, a hand or a foot goes with it (fingers, toes, jaw, face bones).
void inheritFromAncestors(const SkinnedModel& m, std::vector<std::optional<Slot>>& slotOf) {
  for (std::size_t j = 0; j < m.joints.size(); ++j) {
    if (slotOf[j]) continue;
    for (int p = m.joints[j].parent, guard = 0; p >= 0 && guard < static_cast<int>(m.joints.size());
         p = m.joints[p].parent, ++guard) {
      if (!slotOf[p]) continue;
      const Region r = slotRegion(*slotOf[p]);
      if (r == Region::Head || r == Region::Manus || r == Region::Pes || r == Region::Tail) slotOf[j] = slotOf[p];
      break;
    }
  }
}

std::string nameList(const std::vector<std::string>& names) {
  // A long list is cut after this many names so the message stays one readable line.
  constexpr std::size_t kNamesShown = 12;
  std::string s;
  for (std::size_t i = 0; i < names.size() && i < kNamesShown; ++i) s += (i ? ", '" : "'") + names[i] + "'";
  if (names.size() > kNamesShown) s += " and " + std::to_string(names.size() - kNamesShown) + " more";
  return s;
}

void checkCoverage(const SkinnedModel& m, JointMapping& out) {
  std::vector<std::string> unmapped;
  for (std::size_t j = 0; j < m.joints.size(); ++j)
    if (!out.slotOf[j]) unmapped.push_back(m.joints[j].name);
  if (!unmapped.empty())
    out.problems.push_back("joints not mapped to a slot: " + nameList(unmapped) +
                           " (use our, Rigify or Mixamo joint names, or give --map MAP.json)");
  for (Slot s : allSlots()) {
    if (s == Slot::Tail) continue;
    if (std::find(out.slotOf.begin(), out.slotOf.end(), std::optional<Slot>(s)) == out.slotOf.end())
      out.problems.push_back("missing joints for a chain: no joint for " + std::string(slotName(s)) +
                             " (every slot but the Tail needs one)");
  }
}

}  // namespace

std::optional<Slot> slotFromJointName(const std::string& name) {
  if (auto s = ownName(name)) return s;
  if (auto s = mixamoName(name)) return s;
  return rigifyName(name);
}

JointMapping mapJoints(const SkinnedModel& m, const JointMapEntries& userMap) {
  JointMapping out;
  out.slotOf.assign(m.joints.size(), std::nullopt);
  std::map<std::string, std::vector<int>> byName;
  for (std::size_t j = 0; j < m.joints.size(); ++j) byName[m.joints[j].name].push_back(static_cast<int>(j));
  for (const auto& [name, count] : byName)
    if (count.size() > 1) out.problems.push_back("ambiguous joint name '" + name + "': " + std::to_string(count.size()) + " joints have it");
  for (const auto& [joint, slot] : userMap) {
    const auto s = slotFromName(slot);
    const auto it = byName.find(joint);
    if (!s) out.problems.push_back("map entry '" + joint + "': '" + slot + "' is not a slot name");
    else if (it == byName.end()) out.problems.push_back("map entry '" + joint + "': the model has no such joint");
    else for (int j : it->second) out.slotOf[j] = s;
  }
  for (std::size_t j = 0; j < m.joints.size(); ++j) {
    if (out.slotOf[j]) continue;
    if (auto s = slotFromName(m.joints[j].slotHint)) out.slotOf[j] = s;
    else if (auto n = slotFromJointName(m.joints[j].name)) out.slotOf[j] = n;
  }
  mapRigifySpine(m, out.slotOf);
  inheritFromAncestors(m, out.slotOf);
  checkCoverage(m, out);
  return out;
}

std::optional<std::string> mirrorJointName(const std::string& name) {
  const std::size_t colon = name.rfind(':');
  const std::size_t at = colon == std::string::npos ? 0 : colon + 1;
  const std::string prefix = name.substr(0, at), rest = name.substr(at);
  // Whole-word side marks: before the name, or a suffix (then perhaps ".001").
  static const std::pair<const char*, const char*> kBefore[] = {{"Left", "Right"}, {"Lt", "Rt"}, {"L_", "R_"}};
  for (const auto& [l, r] : kBefore)
    for (const auto& [from, to] : {std::pair{l, r}, std::pair{r, l}})
      if (rest.rfind(from, 0) == 0 && rest.size() > std::strlen(from) &&
          (std::string(from).back() == '_' || std::isupper(static_cast<unsigned char>(rest[std::strlen(from)]))))
        return prefix + to + rest.substr(std::strlen(from));
  for (const auto& [from, to] : {std::pair{"_L_", "_R_"}, std::pair{"_R_", "_L_"}})  // Bip01_L_Calf
    if (const std::size_t k = rest.find(from); k != std::string::npos && k > 0)
      return prefix + rest.substr(0, k) + to + rest.substr(k + 3);
  static const std::pair<const char*, const char*> kAfter[] = {{".L", ".R"}, {"_L", "_R"}};
  for (const auto& [l, r] : kAfter)
    for (const auto& [from, to] : {std::pair{l, r}, std::pair{r, l}}) {
      const std::size_t k = rest.rfind(from);
      if (k == std::string::npos || k == 0) continue;
      const std::string after = rest.substr(k + 2);
      if (after.empty() || after[0] == '.') return prefix + rest.substr(0, k) + to + after;
    }
  return std::nullopt;
}

}  // namespace bm::import
