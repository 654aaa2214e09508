// Plausibility advice (issue 14 item 5; the thesis's future work, 5.2): whether the creature
// would stand, whether its limb bones could carry it, and whether its sides match. Advice only:
// nothing here changes the creature or blocks an edit.
//
// - Balance (balance.cpp): the centre of mass of the skins (uniform density, each part's skin
//   closed by fans over its borders) against the support polygon, the convex hull seen from
//   above of the feet's footprints (each foot's skin below half its height).
// - Bone load (bone_load.cpp): each load-bearing limb part's bones against the load they carry.
//   Bone stress scales with the weight a leg carries over its bones' cross-section; across
//   mammals bone diameter grows as body mass^0.36 (Alexander et al. 1979, 37 species). A part
//   is compared with itself in its own animal: the diameter its bones would need for the weight
//   they carry now, from the diameter they had for the weight they carried there.
// - Symmetry (symmetry.cpp): each left part against its right part mirrored in the chest's
//   midplane.
// Deterministic; O(V) in the skin and bone vertices plus a hull over the foot contacts.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/creature/creature_state.h"
#include "engine/document.h"

namespace bm {

inline constexpr float kBodyDensity = 1000.0f;  // kg/m^3: bodies are mostly water (about 1,000-1,100)
inline constexpr float kBoneDiameterMassExponent = 0.36f;  // d ~ M^0.36 (Alexander et al. 1979)
// A limb part's bones thinner than this fraction of what its load asks for are flagged: stress
// goes as 1/d^2, so 0.7 means twice the stress its own animal's bones bear.
inline constexpr float kThinBoneFraction = 0.7f;
// Sides differing by more than this fraction of the creature's size are flagged (a centimetre on
// a horse: past what the eye forgives on a silhouette).
inline constexpr float kAsymmetryOfSize = 0.005f;

struct Balance {
  float massKg = 0;
  glm::vec3 centreOfMass{0};
  std::vector<glm::vec3> support;     // the support polygon at the lowest foot's height, counter-clockwise in (x, z)
  std::optional<float> margin;        // metres from the centre of mass (seen from above) to the
                                      // polygon's edge: positive inside; none without feet
};

struct LimbLoad {
  Slot slot = Slot::Chest;
  float diameterRatio = 1;  // the bones' diameter over the diameter their load asks for
};

struct SideDifference {
  Slot left = Slot::LtUpperArm;
  float metres = 0;          // the largest distance between a left point mirrored and its right one
  bool sameAnimal = true;    // false: the two sides come from different animals
};

struct Plausibility {
  Balance balance;
  std::vector<LimbLoad> limbs;          // load-bearing limb parts, in slot order
  std::vector<SideDifference> sides;    // placed left/right pairs, in slot order
  float size = 0;                       // metres: the creature's largest extent
  std::vector<std::string> advice;      // one line per finding, most serious first; empty: none
};

// The balance of `state`'s skins on the feet `feet` (creatureFeet).
Balance balanceOf(const CreatureState& state, const std::vector<Slot>& feet);

// The limb parts that carry the body (the chains ending in `feet`), each against its own animal.
std::vector<LimbLoad> limbLoads(const Library& lib, const Document& doc, const CreatureState& state,
                                const std::vector<Slot>& feet, float massKg);

// Every placed left/right pair.
std::vector<SideDifference> sideDifferences(const CreatureState& state);

// All of it, with the advice lines.
Plausibility assessPlausibility(const Library& lib, const Document& doc, const CreatureState& state);

// The mass of `animal` whole at rest (its parts' closed skins), kg; 0 when it has no parts.
float animalMassKg(const Animal& animal);

}  // namespace bm
