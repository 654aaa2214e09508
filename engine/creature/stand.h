// Standing (issue 13 item 3): the creature turned and lifted as one so that its feet meet one
// ground plane, y = 0. The feet are its pedes, and each manus that its own animal and its body's
// animal stand on (a dog's forepaw on a dog's chest, not a human hand or an eagle's wing tip:
// creatureFeet). Measured on the placed parts (before the
// connections run: a snapped foot already sits where its connection will keep it). The builder
// stands every animal it builds the same way, so a whole animal at rest already stands.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "engine/creature/creature_state.h"
#include "engine/document.h"
#include "engine/mesh.h"
#include "engine/part.h"

namespace bm {

// The slots of `parts` (one animal's) that it stands on: each pes, and each manus whose lowest
// point is within kForefootOfHeight of the animal's ground.
std::vector<Slot> feetOf(const std::vector<const PartAsset*>& parts);
// feetOf for one slot of a library animal.
bool standsOn(const Library& lib, const std::string& animal, Slot slot);
// The feet of a creature: each pes its own animal stands on, and each manus that both its own
// animal and the chest's animal stand on (a bear's paw on a human is a hand, an eagle's wing tip
// on a dog is no foot).
std::vector<Slot> creatureFeet(const Library& lib, const Document& doc);

struct StandResult {
  std::optional<glm::mat4> motion;  // rigid: a turn about the feet, then a lift; none without feet
  int feet = 0;
  float worstContact = 0;  // metres: the foot furthest from the ground plane after the motion
};

// The motion that stands skins `feet` moved first by `start`: their lowest points fitted by a
// plane (a line for two feet, a point for one), the plane turned level and moved to y = 0.
// With `across` (the body's horizontal left-right axis) the contacts are fitted by a line seen from
// the side and the body only pitched about `across`, never rolled: two sides of two lengths stand
// upright, the shorter side's foot above the ground.
StandResult standOn(const std::vector<const QuadMesh*>& feet, const glm::mat4& start = glm::mat4(1.0f),
                    std::optional<glm::vec3> across = std::nullopt);
// The turn about the chest's pivot that takes back its pitch and roll and keeps its heading:
// the body as its own animal stands, facing where the artist turned it. Identity without one.
glm::mat4 levelBody(const PartState* chest);
// Standing the placed parts of `doc`: the body levelled (levelBody), then standOn its feet, so
// the result depends on the creature's parts, not on how it was tilted before.
StandResult standMotion(const Library& lib, const Document& doc);

// True when `motion` moves no point within `reach` metres of the origin by more than
// `tolerance`: standing a creature that stands already writes nothing into its document.
inline constexpr float kStillMetres = 1e-5f;  // a hundredth of a millimetre, float noise of a fit
bool isStill(const glm::mat4& motion, float reach, float tolerance = kStillMetres);

}  // namespace bm
