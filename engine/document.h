// The creature document (docs/formats.md, "Creature document"): which animal's part sits in each
// slot, how the artist placed it, and the connections in the order they were made. Everything
// the user sees is a function of (Library, Document).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "engine/anatomy.h"
#include "engine/part.h"

namespace bm {

// What a document may hold (docs/formats.md, "Creature document"). Past these the evaluation
// would run on numbers it cannot represent (Embree refuses coordinates near 1e18) or on counts
// that only a broken file has; the loader and checkDocument refuse them first.
inline constexpr float kMaxTranslateMetres = 1000.0f;  // |translate| per axis: 100 times the largest animal
inline constexpr float kMinScale = 0.001f;             // a millimetre bone would shrink under float precision
inline constexpr float kMaxScale = 1000.0f;            // with kMaxTranslateMetres keeps parts within 1e6 m
// Length and thickness factors per part (issue 13 item 2): a quarter to four times, the span of
// the animals' own proportions (a giraffe's neck is about four dog necks for its body); beyond it
// the allometric fit is extrapolated far past its data (engine/rules/allometry.h).
inline constexpr float kMinProportion = 0.25f;
inline constexpr float kMaxProportion = 4.0f;
inline constexpr float kMaxRotateDegrees = 36000.0f;   // |rotate| per axis: a hundred turns; the editor keeps +-180
inline constexpr float kMaxHoldEntry = 1e7f;  // |entry| of a hold matrix: placements within the limits above stay under 2e5
inline constexpr std::size_t kMaxDocumentParts = kPartSlotCount;  // one per slot, the extra pair's included
// One per pair of neighbouring slots: the 16 joints of the 17 slots, the extra pair's 6 and the
// second trunk's 9.
inline constexpr std::size_t kMaxDocumentConnections = 31;
inline constexpr std::size_t kMaxDocumentProblems = 50;       // then one line says how many more

// How a snapping part is turned as it lands on its socket (issue 13 item 3).
enum class SnapAlign {
  Socket,   // its border faces the socket's: normals opposed, dorsal sides together (documents before it)
  Posture,  // it keeps the orientation it has in its own animal, relative to the part it hangs
            // from (legs keep pointing down under an upright chest, wings keep their spread)
};

// Where an extra limb's root part hangs (issue 13 item 4; docs/formats.md, "Extra limb pairs"):
// the part it hangs from and the place on it. The chest's skin gets a socket cut there
// (engine/skin/limb_socket.h, engine/skin/trunk_socket.h).
enum class AttachSite : std::uint8_t {
  Back,   // dorsal, over the shoulder blades: wings
  Front,  // where the neck leaves the chest: a second trunk's chest (a centaur's), the Neck slot empty
};
std::string_view attachSiteName(AttachSite s);
std::optional<AttachSite> attachSiteFromName(std::string_view name);

// Whether a part of this slot takes length and thickness factors: every slot but the head.
bool takesProportions(Slot s);

struct LimbAttachment {
  Slot to = Slot::Chest;
  AttachSite site = AttachSite::Back;
  bool operator==(const LimbAttachment& o) const { return to == o.to && site == o.site; }
};

struct PartPlacement {
  Slot slot = Slot::Chest;  // an extra slot (LtUpperArm2) for the extra pair's parts
  std::string animal;
  bool snap = false;             // first move rigidly onto the socket of its first connection
  SnapAlign align = SnapAlign::Socket;  // how it turns as it snaps (here and in the editor's snapping)
  glm::vec3 translate{0};        // metres
  glm::vec3 rotateDegrees{0};    // about X, then Y, then Z
  float scale = 1.0f;            // uniform, about the pivot
  // Length along the part's axis and thickness across it (docs/formats.md, "Length and
  // thickness"), driving the bone rules (engine/creature/proportions.h); 1: the part as its animal
  // has it. The head has neither (the skull never deforms).
  float length = 1.0f;
  float thickness = 1.0f;
  // The extra pair's upper arms (site back) and the second trunk's chest (site front) only, and
  // required there: where the part hangs.
  std::optional<LimbAttachment> attach{};

  bool operator==(const PartPlacement& o) const;
};

// Disconnect mode 1 (thesis 4.6, "unlink, keeping the shape"): where the two parts were placed
// when the connection was unlinked (PartState::placement, asset -> creature space). The
// connection is then evaluated with the out part brought back to where it sat relative to the in
// part at that moment, and its result moved with the out part: the shape is kept and both parts
// move freely (docs/architecture.md, "Evaluation contract").
struct UnlinkHold {
  glm::mat4 outPlacement{1.0f};
  glm::mat4 inPlacement{1.0f};
  bool operator==(const UnlinkHold& o) const {
    return outPlacement == o.outPlacement && inPlacement == o.inPlacement;
  }
};

struct PartConnection {
  PartConnection() = default;
  PartConnection(Slot o, Slot i) : out(o), in(i) {}
  Slot out = Slot::Neck;  // the connecting part: only it deforms
  Slot in = Slot::Chest;  // the connected-to part: stays put
  // Unlinked (disconnect mode 1): the two parts no longer select and move as one group. Without
  // a hold (a document of format 1 that only said "unlinked": true) the connection follows its
  // parts as a linked one does, until the editor holds it where it is.
  bool unlinked = false;
  std::optional<UnlinkHold> hold;
  // The same joint, linked or not.
  bool joins(const PartConnection& o) const { return out == o.out && in == o.in; }
  bool operator==(const PartConnection& o) const {
    return joins(o) && unlinked == o.unlinked && hold == o.hold;
  }
};

// The creature's pose (issue 14 item 4; docs/formats.md, "Pose"): for each posed joint, by its
// default name (engine/rig/joints.h: LtThigh_Femur), its turn from rest in the joint's own rest
// frame (+Y along the bone, +Z up, or forward for a bone that runs nearly vertical), in degrees
// about X, then Y, then Z: Blender's XYZ Euler of a pose bone. Empty: the rest pose. It is
// applied after the evaluation (engine/rig/pose.h) and never changes the evaluated state.
using Pose = std::map<std::string, glm::vec3>;
inline constexpr std::size_t kMaxPoseJoints = 1000;  // ten times the joints of the largest creature
inline constexpr float kMaxPoseDegrees = 3600.0f;    // |angle| per axis: ten turns; the editor keeps +-180

struct Document {
  std::vector<PartPlacement> parts;         // at most one per slot
  std::vector<PartConnection> connections;  // evaluated in this order
  Pose pose;                                // the rig's pose; empty at rest

  const PartPlacement* find(Slot s) const;
  PartPlacement* find(Slot s);
  bool hasExtraParts() const;  // any part in an extra slot
  // Any part or connection naming an extra slot: the document is written as version 2 (a
  // version 1 file may name none, not even in a connection whose part is missing).
  bool namesExtraSlots() const;
  bool operator==(const Document& o) const { return sameShape(o) && pose == o.pose; }
  // The same parts and connections: the same evaluation, whatever the pose.
  bool sameShape(const Document& o) const { return parts == o.parts && connections == o.connections; }
};

// A problem with a document entry, e.g. field "parts[3].animal".
struct DocumentProblem {
  std::string field;
  std::string message;
};

// Checks the document against the library: known animals that have the slot, one part per
// slot, placements within the limits above, connections between parts that exist, allowed by
// the anatomy, and not repeated. Linear in the document's size; at most kMaxDocumentProblems
// problems, then one saying how many more were found.
std::vector<DocumentProblem> checkDocument(const Library& lib, const Document& doc);

// The part's pivot: the centre of its proximal border; the chest's pivot is its skin centroid.
glm::vec3 partPivot(const PartAsset& part);
// The pivot of `part` in `slot`: a second trunk's chest (Chest#2) turns and scales about the
// centre of its abdomen border, where it stands; every other slot as above.
glm::vec3 partPivot(const PartAsset& part, Slot slot);

// The user transform of a placement about `pivot`: translate * rotate(Z*Y*X) * scale, about pivot.
glm::mat4 placementMatrix(const PartPlacement& p, const glm::vec3& pivot);

}  // namespace bm
