// Part commands: choose the animal for a slot (or None), move / turn / scale parts. With the
// model's mirror option on, the same change is made to the mirror slot (left <-> right, exact
// reflection in the X = 0 plane); centre slots have no mirror.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "app/editor/model/editor_model.h"
#include "engine/creature/creature_state.h"

namespace bm::app {

// Sets `slot` to `animal`'s part; an empty animal is None (removes the part and every connection
// it is in). Switching the animal of a placed part keeps its placement (thesis 4.6). A new part
// with snapToSocket on lands on the socket of the neighbour it hangs from (its proximal part, else
// any placed neighbour), baked into its translate/rotate; `state` (the current evaluation, may be
// null) gives that neighbour's present shape; parts that hang from the new one and were placed
// before it (still at rest, unconnected) snap onto it too. Fails when the animal lacks the part.
CommandResult setPart(EditorModel& m, Slot slot, const std::string& animal,
                      const CreatureState* state = nullptr);

// The numeric transform panel: sets one part's placement values.
CommandResult setPlacementValues(EditorModel& m, Slot slot, const glm::vec3& translate,
                                 const glm::vec3& rotateDegrees, float scale);

// The part panel's Length and Thickness (issue 13 item 2): sets one part's factors, and the mirror
// slot's too in mirror mode, as one undo step. Fails outside the document's range
// (kMinProportion..kMaxProportion) and for a head, whose skull never deforms.
CommandResult setProportions(EditorModel& m, Slot slot, float length, float thickness);
// `base` with `slot`'s factors set (and the mirror slot's with `mirror`): the length handle's
// preview every frame of its drag. Pure.
EditorSnapshot proportionedSnapshot(const EditorSnapshot& base, Slot slot, float length, float thickness, bool mirror);

// Gizmo drags: `base` is the snapshot when the drag began; the result is `base` with every part
// of `slots` moved by the creature-space similarity `delta` (rigid times uniform scale). Pure:
// the drag previews with it every frame and commits once on release. `state` (may be null) gives
// snapped pivots; without it the asset pivot is used.
EditorSnapshot transformedSnapshot(const EditorSnapshot& base, const Library& lib,
                                   const std::vector<Slot>& slots, const glm::mat4& delta,
                                   bool mirror, const CreatureState* state = nullptr);

// The placement whose user transform is `delta` after `p`'s, about the pre-user pivot `q`.
PartPlacement composePlacement(const PartPlacement& p, const glm::vec3& q, const glm::mat4& delta);
// The placement of a snapping part whose socket moves by `socketDelta` (carrying the part with
// it) such that the part moves by `delta` in all: `delta` after p's user transform, with the
// socket's motion taken back out. About the pre-user pivot `q`.
PartPlacement followPlacement(const PartPlacement& p, const glm::vec3& q, const glm::mat4& delta,
                              const glm::mat4& socketDelta);
// Euler degrees (X, then Y, then Z, as documents store them) of a rotation matrix.
glm::vec3 eulerDegreesXYZ(const glm::mat3& r);
// The reflection of a placement in X = 0 (what the mirror slot gets).
PartPlacement mirroredPlacement(const PartPlacement& p);
// The pivot about which `slot`'s user transform acts (after any snap), in creature space.
glm::vec3 preUserPivot(const Library& lib, const EditorSnapshot& snap, Slot slot,
                       const CreatureState* state);

}  // namespace bm::app
