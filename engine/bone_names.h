// Bone naming convention (docs/formats.md, "Bone names").
//
//   name   := [side] base [index] ["_" sub]
//   side   := "Lt" | "Rt"            required in sided slots and for paired chest bones
//   base   := one of the BoneBase names below, PascalCase
//   index  := 1 to 3 digits          series position (vertebrae, ribs, carpals) or digit number
//   sub    := 1 digit                phalanx number within a digit (Phalanx3_2)
//
// Examples: Skull, Mandible, Cervical03, Thoracic12, Sacrum, Caudal07, LtRib05, LtScapula,
// Sternum, Pelvis, LtHumerus, LtRadius, LtCarpal2, LtMetacarpal3, LtPhalanx3_1, LtFemur.
// Series indices have two digits, three from 100 (a neck that gained 200 vertebrae: Cervical150);
// a series sorts by its number (expandSeries), not as text.
//
// A generalized series entry (thesis Appendix B) names a whole numbered series: "Cervical*" or
// "LtRib*" stands for every bone of the part whose name is that prefix plus an index, in index
// order.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/anatomy.h"

namespace bm {

enum class BoneBase : std::uint8_t {
  // head
  Skull, Mandible,
  // vertebrae by region; Sacrum and Synsacrum are fused and carry no index
  Cervical, Thoracic, Lumbar, Sacrum, Synsacrum, Caudal, Pygostyle,
  // trunk
  Rib, Sternum, Scapula, Clavicle, Coracoid, Furcula, Pelvis,
  // forelimb
  Humerus, Radius, Ulna, Carpal, Metacarpal, Carpometacarpus, Phalanx,
  // hind limb
  Femur, Patella, Tibia, Fibula, Tibiotarsus, Tarsal, Metatarsal, Tarsometatarsus,
};

std::string_view boneBaseName(BoneBase b);
std::optional<BoneBase> boneBaseFromName(std::string_view name);

// What a bone is, for the connection rules.
enum class BoneClass : std::uint8_t { Skull, Mandible, Vertebra, Rib, Sternum, Scapula, Girdle, Pelvis, LongBone, Patella };
BoneClass boneClass(BoneBase b);

// Whether a bone of this base carries a side prefix.
bool boneBaseIsSided(BoneBase b);
// Whether the bone may appear in a part of this region (e.g. Femur only in Thigh).
bool boneBaseAllowedIn(BoneBase b, Region r);
// Whether the base takes a series index (Cervical03, LtRib05) or a digit number (LtMetacarpal3).
bool boneBaseTakesIndex(BoneBase b);

// The largest series index a name can carry (three digits): room for a part's own series plus
// the 200 vertebrae a type B connection may insert (VertebraCurveOptions::maxInserted).
inline constexpr int kMaxSeriesIndex = 999;

struct BoneName {
  Side side = Side::Center;
  BoneBase base = BoneBase::Skull;
  int index = -1;  // -1: none
  int sub = -1;    // -1: none
};

std::optional<BoneName> parseBoneName(std::string_view name);
std::string formatBoneName(const BoneName& n);

// Checks a bone name against the convention and the part's slot. Returns an empty string when
// it is valid, otherwise what is wrong and what was expected.
std::string checkBoneName(std::string_view name, Slot slot);

// "Cervical*" -> prefix "Cervical"; nullopt when the entry is not a series.
std::optional<std::string_view> seriesPrefix(std::string_view entry);
// The bones of `names` that belong to series `prefix` (prefix + index, no sub), in index order.
std::vector<std::string> expandSeries(std::string_view prefix, const std::vector<std::string>& names);

}  // namespace bm
