// The evaluated creature: every placed part in creature space, after the connections ran.
// Produced only by evaluate() (engine/creature/evaluate.h); treat as immutable once returned.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "engine/anatomy.h"
#include "engine/document.h"
#include "engine/mesh.h"
#include "engine/part.h"

namespace bm {

struct TransitionBand;  // engine/skin/transition_band.h

// A transition band the skin stage laid on one of a part's borders (the border towards
// `neighbour`, which then has the socket's count): kept so that the connection, run again (a
// rejoin), lays the same band again instead of treating its rows as the part's own.
struct BandOnBorder {
  Slot neighbour = Slot::Chest;
  std::shared_ptr<const TransitionBand> band;
};

struct BoneState {
  std::uint32_t id = 0;  // stable within its part for a whole evaluation (names may be renumbered)
  std::string name;      // current name; inserted or removed vertebrae renumber their series
  const Bone* asset = nullptr;  // joints, binding, targets (an inserted vertebra: its template's)
  TriMesh mesh;                 // creature space, current
  bool inserted = false;        // a vertebra added by a type B connection
  glm::vec3 joint(std::string_view jointName) const;  // mean of the joint's vertices, current
  bool hasJoint(std::string_view jointName) const;
};

struct PartState {
  Slot slot = Slot::Chest;
  std::string animal;
  const PartAsset* asset = nullptr;
  glm::mat4 placement{1.0f};  // asset space -> creature space (snap, then the user transform)
  glm::vec3 pivot{0};         // creature space
  QuadMesh skin;              // creature space, current
  // The skin's borders, current: the asset's, renumbered when rings are cut (engine/skin/extrude.h).
  std::vector<Border> borders;
  std::vector<BoneState> bones;
  std::vector<Locator> locators;  // creature space, current
  std::vector<BandOnBorder> bands;  // transition bands on its borders (engine/skin/skin_stage.cpp)
  std::uint64_t version = 0;      // bumped whenever anything above changes

  BoneState* findBone(std::string_view name);
  const BoneState* findBone(std::string_view name) const;
  const Locator* findLocator(std::string_view name) const;
  const Border* findBorder(Slot neighbour) const;
  std::vector<std::string> boneNames() const;
  // Moves skin, bones and locators by a rigid (or similarity) transform.
  void transform(const glm::mat4& m);
};

struct BoneChange {
  std::string bone;
  std::string rule;         // e.g. "A (limb stretch)"
  float lengthRatio = 1;    // new / old shaft length
  float diameterRatio = 1;  // allometric
};

// What the skin stage did for one connection (issue 5; engine/skin/skin_stage.h).
struct SkinStageStats {
  bool ran = false;
  std::string skinPart;           // the part whose skin moved to the other (normally the out part)
  float seamGapBefore = 0;        // metres: largest paired-vertex distance before snapping
  int verticesMoved = 0;          // by skin follow
  float maxFollowDisplacement = 0;
  int ringsAdded = 0;             // edge loops extruded for inserted vertebrae
  float shortenedBy = 0;          // metres the border was pulled back for removed vertebrae
  bool volumeMeasured = false;
  double volumeBefore = 0, volumeAfter = 0;  // both parts welded at the seam, before / after smoothing
  float smoothMaxMove = 0;
  int encloseRounds = 0;          // rounds of pushing the skin back out over bones (0: none needed)
  int boneVerticesOutside = 0;    // bone vertices of the moved part outside its connected group's welded skin
  double followMs = 0, extrudeMs = 0, seamMs = 0, smoothMs = 0;
  int ringsCut = 0;               // edge loops removed behind the border for removed vertebrae
  int bandRows = 0;               // rows of the transition band joining borders of different counts (0: none)
  int bandQuads = 0;              // quads of that band
  std::vector<std::string> problems;  // a stage that could not run, and why
};

// One end of a joint a connection made: a joint of a bone, found by the bone's id (stable while
// series are renumbered), or a locator of the part.
struct JointEnd {
  Slot slot = Slot::Chest;
  std::uint32_t bone = 0;  // BoneState::id
  std::string joint;       // the bone's joint; empty: `locator` instead
  std::string locator;
};

// A joint a connection made (engine/rules/connection_joints.h), measured in any later state: the
// distance between its two ends, which must stay what it was when the connection made it.
struct JointProbe {
  std::string name;      // "LtHumerus -> LtScapula"
  JointEnd a, b;
  float madeDistance = 0;  // metres, right after the connection's bone stage
};

// What a connection made that later stages build on: the skin stage extrudes along the inserted
// vertebrae's path or cuts rings for removed ones, the final check measures the joints, and the
// merged surface welds the seam pairs. Results, not statistics: they shape the creature.
struct ConnectionResult {
  int vertebraeAdded = 0;
  int vertebraeRemoved = 0;
  // The inserted vertebrae's path for the skin's extrusion: the last original out vertebra's
  // curve point, each inserted one's, then the in part's first point (empty: none inserted).
  std::vector<glm::vec3> extrusionPath;
  std::vector<JointProbe> joints;  // the joints this connection made (its final check: evaluate.h)
  // Each seam pair: (vertex of the out part's skin, vertex of the in part's skin), coincident.
  std::vector<std::array<std::uint32_t, 2>> seamPairs;
};

// One connection in an evaluated state: what it made, then statistics for the report (nothing in
// the engine reads those back).
struct ConnectionStats {
  PartConnection connection;
  ConnectionResult made;
  std::vector<std::string> rules;  // connection types used, e.g. "1 limb bone"
  std::vector<BoneChange> bones;
  float largestJointGap = 0;  // metres, after the connection
  int rejoins = 0;            // times a later connection's move made it run again
  double milliseconds = 0;
  std::vector<std::string> notes;  // e.g. a connection list entry that had nothing to connect
  SkinStageStats skin;
};

// Parts are shared between the cached states of successive connections (copy on write): a copy
// of a CreatureState copies 17 pointers, and edit() clones a part only when another state still
// shares it. So caching the state after every connection costs only the parts that changed.
struct CreatureState {
  std::array<std::shared_ptr<PartState>, kPartSlotCount> parts;  // by Slot, the extra pair's included
  std::vector<ConnectionStats> connections;  // one per document connection, in order

  const PartState* part(Slot s) const { return parts[static_cast<int>(s)].get(); }
  // The part for writing: cloned first when it is shared with another state. Null if absent.
  PartState* edit(Slot s);
  // The part as it is now, kept alive even after later edits replace it.
  std::shared_ptr<const PartState> snapshot(Slot s) const { return parts[static_cast<int>(s)]; }
};

// The creature's plane of symmetry: through the chest's pivot, across its placed x axis (the
// creature's left); the world's x = 0 plane without a chest.
struct Midplane {
  glm::vec3 point{0};
  glm::vec3 normal{1, 0, 0};
  glm::vec3 reflect(const glm::vec3& p) const { return p - 2.0f * glm::dot(p - point, normal) * normal; }
  float distance(const glm::vec3& p) const { return glm::dot(p - point, normal); }
};
Midplane midplaneOf(const CreatureState& state);

}  // namespace bm
