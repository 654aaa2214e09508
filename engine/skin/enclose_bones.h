// Keeping the bones under the skin (beyond the thesis; architecture.md, "Bones stay under the
// skin"). On these low-resolution skins one smoothing step can let a bone end just under the
// surface poke through, and a built part's skin can dip into another part's (an eagle's thigh
// into its chest), so that the welded surface covers a bone twice and an inside test by ray
// parity calls it outside. After a connection's smoothing, on that connection's two parts only:
//
// 1. Separation: every vertex of the mover's skin that is not on one of its borders and lies
//    inside another part's skin, at most `maxSeparationDepth` deep, moves out to that skin's
//    nearest point plus `margin`. Deeper overlaps (a part placed inside another on purpose) are
//    left as they are, and so is a vertex whose position before the connection (`moverReference`)
//    was inside that skin already: the overlap is the animal's own (an eagle's thigh root in its
//    chest), not the connection's doing, and an animal connected where it sits keeps its shape.
//    A few rounds, each re-testing.
// 2. Enclosure: every bone vertex of the two parts that lies inside no part's skin pushes the
//    skin quad of the two parts nearest to it out past itself by `margin` (the largest push wins
//    per skin vertex; seam partners move together; `locked` vertices never move). So does a
//    bone vertex of another part that lay inside one of the two skins before the connection
//    (`guarded`, from bystanderBonesUnderSkin) and is outside every skin now, if the two skins
//    are within `maxSeparationDepth` of it: a tail connection that reshapes the abdomen must not
//    uncover the femur heads of thighs connected before it. In the same rounds, a bone vertex of
//    the two parts that lies inside both of their skins (the welded surface would cover it
//    twice, and a parity test call it outside: a wing root over the body's own scapula, a man's
//    neck vertebra under a lion's chest) pulls the nearest quad of one of them, at most
//    `maxSeparationDepth` away and uncovering none of its own part's bones, in past itself by
//    `margin`: of the skin whose nearest point lies inside the other skin (the move stays hidden),
//    else of the nearer one. A few rounds. On a midline connection (both parts central: a neck, a
//    second trunk) the round stays mirror-symmetric across the creature's midplane
//    (creature_state.h midplaneOf): a pull is decided for the image of a mirror pair on the
//    plane's positive side and made at both images (on the plane, at the quads on both sides of
//    the midline edge). Where a second trunk stands on the first (Chest2 -> Chest), before the
//    skins move each vertex also takes the larger of its own push and its mirror image's
//    reflected, a vertex on the plane moving within it.
//    The rounds run until one moves nothing. A push scales with the part of its closest point
//    that may move (locked corners do not), and is not made where under half of it may (beside a
//    locked border: that border's own connection covers the bone there). A bone vertex a round
//    found outside is never pulled in afterwards, nor is a quad within reach of one: pushes and
//    pulls would otherwise undo each other round after round where a bone lies under both skins
//    at the seam (the bat's neck moved 3 cm). The last round's tests give the pair's count of
//    bone vertices outside (EncloseStats::boneVerticesOutside).
//
// "Inside a part's skin" is always against that part's own skin closed by a fan over each border
// (engine/mesh_checks.h capBorders), never against a welded group: a vertebra reaching into the
// next part is inside that part, two overlapping parts do not cancel, and the answer for the two
// parts does not depend on which other connections ran. Other parts are only read, and only those
// already in an evaluated connection whose skin's bounding box meets the two parts' (a part not
// yet connected never shapes this connection, which the evaluation cache relies on); the result
// is the same for the same geometry of the parts that overlap, so removing an unrelated
// connection changes nothing here.
//
// Deterministic (the parallel loops give one answer per vertex, gathered in index order; Embree
// queries are exact per call).
// Cost per round O((V + B) log F) over the two parts' skin vertices V, bone vertices B and the
// overlapping parts' faces F, plus a BVH build per overlapping part; a round after the first casts
// rays only for the points whose rays pass near what the last one moved (inside_cache.h), and a
// closed skin made from the same skin and borders as one made before is reused (the last 24 per
// thread). Never throws or prints.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "engine/creature/creature_state.h"
#include "engine/skin/seam.h"

namespace bm {

struct EncloseOptions {
  float margin = 1e-3f;             // metres the skin ends up beyond a bone vertex or another skin
  float maxSeparationDepth = 0.05f; // metres; deeper overlaps are left alone
  int separationRounds = 3;
  // A guard: the rounds end when one moves nothing (every shipped animal, moved or where it
  // sits, within 2 rounds that move); a round that still moves at this count ends them unsettled.
  int enclosureRounds = 8;
};

struct EncloseStats {
  int separationRounds = 0;       // rounds that moved anything
  int skinVerticesSeparated = 0;  // mover skin vertices moved out of another part (counted per round)
  int enclosureRounds = 0;        // rounds that pushed the skin out over a bone vertex
  // The pair's bone vertices inside no skin, from the last round's tests when that round moved
  // nothing (the final skins; the same answers boneVerticesOutsideSkins gives for the pair's
  // slots); -1 when the rounds did not settle or did not run.
  int boneVerticesOutside = -1;
};

// The two parts of one connection after its seam was paired and smoothed.
struct EnclosedPair {
  PartState* mover = nullptr;  // the part whose skin moved to the other's (skin_stage.h)
  PartState* fixed = nullptr;
  const SeamPairing* pairing = nullptr;       // mover = pair.out, fixed = pair.in
  std::vector<std::uint32_t> moverLocked;     // skin vertices that never move (other borders)
  std::vector<std::uint32_t> fixedLocked;
  // The mover's skin positions before the connection, vertex for vertex (ignored when the count
  // differs: rings were cut or extruded); null: every overlap counts.
  const std::vector<glm::vec3>* moverReference = nullptr;
  // Other parts' bone vertices that were under the pair's skins before the connection
  // (bystanderBonesUnderSkin): the pair's skins keep them covered. Null: none.
  const std::vector<glm::vec3>* guarded = nullptr;
};

// The bone vertices of parts other than the pair that lie inside one of the pair's skins: taken before a connection reshapes the pair's skins, so that it
// cannot uncover a neighbour's bone (a tail connection reshaping the abdomen over a femur head).
std::vector<glm::vec3> bystanderBonesUnderSkin(const CreatureState& state, const PartState& mover,
                                               const PartState& fixed);

// `state` supplies the other parts (read only); the two parts are edited through `pair`.
EncloseStats keepBonesUnderSkin(const CreatureState& state, EnclosedPair& pair, const EncloseOptions& options);

// Bone vertices of `parts` that lie inside no skin of `state` (each part's skin closed by fans
// over its borders). The count the skin stage reports and tests hold at zero.
int boneVerticesOutsideSkins(const CreatureState& state, const std::vector<Slot>& parts);

// For each part of `state` (in slot order), its bone vertices that lie inside no skin of the
// state: the final-state count of the report, whichever connection moved them last.
std::vector<std::pair<Slot, int>> boneVerticesOutsideEachPart(const CreatureState& state);

// Bone vertices of `part` that lie outside its own skin (each border loop capped by a fan).
int boneVerticesOutsideSkin(const PartState& part);

}  // namespace bm
