#include "engine/bone_names.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

namespace bm {
namespace {

struct BaseRow {
  BoneBase base;
  std::string_view name;
  BoneClass cls;
  bool sided;
  bool indexed;
};

constexpr std::array<BaseRow, 31> kBases{{
    {BoneBase::Skull, "Skull", BoneClass::Skull, false, false},
    {BoneBase::Mandible, "Mandible", BoneClass::Mandible, false, false},
    {BoneBase::Cervical, "Cervical", BoneClass::Vertebra, false, true},
    {BoneBase::Thoracic, "Thoracic", BoneClass::Vertebra, false, true},
    {BoneBase::Lumbar, "Lumbar", BoneClass::Vertebra, false, true},
    {BoneBase::Sacrum, "Sacrum", BoneClass::Vertebra, false, false},
    {BoneBase::Synsacrum, "Synsacrum", BoneClass::Vertebra, false, false},
    {BoneBase::Caudal, "Caudal", BoneClass::Vertebra, false, true},
    {BoneBase::Pygostyle, "Pygostyle", BoneClass::Vertebra, false, false},
    {BoneBase::Rib, "Rib", BoneClass::Rib, true, true},
    {BoneBase::Sternum, "Sternum", BoneClass::Sternum, false, false},
    {BoneBase::Scapula, "Scapula", BoneClass::Scapula, true, false},
    {BoneBase::Clavicle, "Clavicle", BoneClass::Girdle, true, false},
    {BoneBase::Coracoid, "Coracoid", BoneClass::Girdle, true, false},
    {BoneBase::Furcula, "Furcula", BoneClass::Girdle, false, false},
    {BoneBase::Pelvis, "Pelvis", BoneClass::Pelvis, false, false},
    {BoneBase::Humerus, "Humerus", BoneClass::LongBone, true, false},
    {BoneBase::Radius, "Radius", BoneClass::LongBone, true, false},
    {BoneBase::Ulna, "Ulna", BoneClass::LongBone, true, false},
    {BoneBase::Carpal, "Carpal", BoneClass::LongBone, true, true},
    {BoneBase::Metacarpal, "Metacarpal", BoneClass::LongBone, true, true},
    {BoneBase::Carpometacarpus, "Carpometacarpus", BoneClass::LongBone, true, false},
    {BoneBase::Phalanx, "Phalanx", BoneClass::LongBone, true, true},
    {BoneBase::Femur, "Femur", BoneClass::LongBone, true, false},
    {BoneBase::Patella, "Patella", BoneClass::Patella, true, false},
    {BoneBase::Tibia, "Tibia", BoneClass::LongBone, true, false},
    {BoneBase::Fibula, "Fibula", BoneClass::LongBone, true, false},
    {BoneBase::Tibiotarsus, "Tibiotarsus", BoneClass::LongBone, true, false},
    {BoneBase::Tarsal, "Tarsal", BoneClass::LongBone, true, true},
    {BoneBase::Metatarsal, "Metatarsal", BoneClass::LongBone, true, true},
    {BoneBase::Tarsometatarsus, "Tarsometatarsus", BoneClass::LongBone, true, false},
}};

const BaseRow& row(BoneBase b) {
  for (const BaseRow& r : kBases)
    if (r.base == b) return r;
  return kBases[0];
}

}  // namespace

std::string_view boneBaseName(BoneBase b) { return row(b).name; }

std::optional<BoneBase> boneBaseFromName(std::string_view name) {
  for (const BaseRow& r : kBases)
    if (r.name == name) return r.base;
  return std::nullopt;
}

BoneClass boneClass(BoneBase b) { return row(b).cls; }
bool boneBaseIsSided(BoneBase b) { return row(b).sided; }
bool boneBaseTakesIndex(BoneBase b) { return row(b).indexed; }

bool boneBaseAllowedIn(BoneBase b, Region r) {
  switch (b) {
    case BoneBase::Skull:
    case BoneBase::Mandible: return r == Region::Head;
    case BoneBase::Cervical: return r == Region::Neck;
    case BoneBase::Thoracic: return r == Region::Chest || r == Region::Abdomen;
    case BoneBase::Lumbar:
    case BoneBase::Sacrum:
    case BoneBase::Synsacrum:
    case BoneBase::Pelvis: return r == Region::Abdomen;
    case BoneBase::Caudal: return r == Region::Tail || r == Region::Abdomen;
    case BoneBase::Pygostyle: return r == Region::Tail;
    case BoneBase::Rib: return r == Region::Chest || r == Region::Neck || r == Region::Abdomen;
    case BoneBase::Sternum:
    case BoneBase::Scapula:
    case BoneBase::Clavicle:
    case BoneBase::Coracoid:
    case BoneBase::Furcula: return r == Region::Chest;
    case BoneBase::Humerus: return r == Region::UpperArm;
    case BoneBase::Radius:
    case BoneBase::Ulna: return r == Region::Forearm;
    case BoneBase::Carpal:
    case BoneBase::Metacarpal:
    case BoneBase::Carpometacarpus: return r == Region::Manus;
    case BoneBase::Phalanx: return r == Region::Manus || r == Region::Pes;
    case BoneBase::Femur: return r == Region::Thigh;
    case BoneBase::Patella:
    case BoneBase::Tibia:
    case BoneBase::Fibula:
    case BoneBase::Tibiotarsus: return r == Region::LowerLeg;
    case BoneBase::Tarsal:
    case BoneBase::Metatarsal:
    case BoneBase::Tarsometatarsus: return r == Region::Pes;
  }
  return false;
}

std::optional<BoneName> parseBoneName(std::string_view s) {
  BoneName n;
  if (s.size() >= 2 && s.substr(0, 2) == "Lt") {
    n.side = Side::Left;
    s.remove_prefix(2);
  } else if (s.size() >= 2 && s.substr(0, 2) == "Rt") {
    n.side = Side::Right;
    s.remove_prefix(2);
  }
  size_t i = 0;
  while (i < s.size() && std::isalpha(static_cast<unsigned char>(s[i]))) ++i;
  auto base = boneBaseFromName(s.substr(0, i));
  if (!base) return std::nullopt;
  n.base = *base;
  s.remove_prefix(i);
  auto readNumber = [&](int maxDigits) -> int {
    size_t k = 0;
    int v = 0;
    while (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) {
      if (static_cast<int>(k) < maxDigits) v = v * 10 + (s[k] - '0');  // more digits: refused below, never overflows
      ++k;
    }
    if (k == 0 || static_cast<int>(k) > maxDigits) return -2;
    s.remove_prefix(k);
    return v;
  };
  if (!s.empty() && std::isdigit(static_cast<unsigned char>(s[0]))) {
    n.index = readNumber(3);
    if (n.index < 0) return std::nullopt;
  }
  if (!s.empty() && s[0] == '_') {
    s.remove_prefix(1);
    n.sub = readNumber(1);
    if (n.sub < 0 || n.index < 0) return std::nullopt;
  }
  if (!s.empty()) return std::nullopt;
  return n;
}

std::string formatBoneName(const BoneName& n) {
  std::string out(sideName(n.side));
  out += boneBaseName(n.base);
  if (n.index >= 0) {
    // Series (vertebrae, ribs) use two digits (three from 100); digit numbers of the hand and
    // foot use one.
    bool digitNumbered = n.base == BoneBase::Metacarpal || n.base == BoneBase::Metatarsal ||
                         n.base == BoneBase::Phalanx || n.base == BoneBase::Carpal ||
                         n.base == BoneBase::Tarsal;
    if (!digitNumbered && n.index < 10) out += '0';
    out += std::to_string(n.index);
  }
  if (n.sub >= 0) {
    out += '_';
    out += std::to_string(n.sub);
  }
  return out;
}

std::string checkBoneName(std::string_view name, Slot slot) {
  auto n = parseBoneName(name);
  std::string quoted = "'" + std::string(name) + "'";
  if (!n)
    return quoted + " does not follow the naming convention [Lt|Rt]Base[NN][_N] with a known base "
                    "(Skull, Cervical, Rib, Humerus, ...)";
  if (formatBoneName(*n) != name)
    return quoted + " is not in canonical form; expected '" + formatBoneName(*n) + "'";
  Region r = slotRegion(slot);
  if (!boneBaseAllowedIn(n->base, r))
    return quoted + ": a " + std::string(boneBaseName(n->base)) + " does not belong in a " +
           std::string(regionName(r)) + " part";
  if (boneBaseIsSided(n->base)) {
    if (n->side == Side::Center)
      return quoted + " needs a side prefix (Lt or Rt)";
    if (slotSide(slot) != Side::Center && n->side != slotSide(slot))
      return quoted + " is on the wrong side for slot " + std::string(slotName(slot));
  } else if (n->side != Side::Center) {
    return quoted + ": a " + std::string(boneBaseName(n->base)) + " takes no side prefix";
  }
  if (boneBaseTakesIndex(n->base) && n->index < 0)
    return quoted + " needs an index (for example " + std::string(boneBaseName(n->base)) + "01)";
  if (!boneBaseTakesIndex(n->base) && n->index >= 0)
    return quoted + ": a " + std::string(boneBaseName(n->base)) + " takes no index";
  if (n->sub >= 0 && n->base != BoneBase::Phalanx)
    return quoted + ": only phalanges take a sub-index";
  if (n->base == BoneBase::Phalanx && n->sub < 0)
    return quoted + " needs digit and phalanx numbers (for example LtPhalanx3_1)";
  return {};
}

std::optional<std::string_view> seriesPrefix(std::string_view entry) {
  if (entry.size() < 2 || entry.back() != '*') return std::nullopt;
  return entry.substr(0, entry.size() - 1);
}

std::vector<std::string> expandSeries(std::string_view prefix, const std::vector<std::string>& names) {
  std::vector<std::pair<int, std::string>> hits;
  for (const std::string& name : names) {
    if (name.size() <= prefix.size() || std::string_view(name).substr(0, prefix.size()) != prefix)
      continue;
    std::string_view rest = std::string_view(name).substr(prefix.size());
    bool digits = !rest.empty() && rest.size() <= 3 &&
                  std::all_of(rest.begin(), rest.end(),
                              [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
    if (!digits) continue;
    hits.emplace_back(std::stoi(std::string(rest)), name);
  }
  std::sort(hits.begin(), hits.end());
  std::vector<std::string> out;
  out.reserve(hits.size());
  for (auto& h : hits) out.push_back(std::move(h.second));
  return out;
}

}  // namespace bm
