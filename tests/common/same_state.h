// Whether two evaluated creatures are the same, bit for bit (timings aside), and if not, the
// first difference in words: the check behind "a cached evaluation equals a fresh one".
#pragma once

#include <string>

#include "engine/creature/creature_state.h"

namespace bm::testutil {

inline std::string partDifference(const PartState& a, const PartState& b) {
  if (a.asset != b.asset || a.animal != b.animal) return "animal";
  if (a.placement != b.placement || a.pivot != b.pivot) return "placement";
  if (a.skin.positions != b.skin.positions || a.skin.quads != b.skin.quads) return "skin";
  if (a.bones.size() != b.bones.size()) return "bone count";
  for (size_t i = 0; i < a.bones.size(); ++i) {
    const BoneState &x = a.bones[i], &y = b.bones[i];
    if (x.id != y.id || x.name != y.name || x.asset != y.asset || x.inserted != y.inserted)
      return "bone " + x.name + " identity";
    if (x.mesh.positions != y.mesh.positions) return "bone " + x.name + " vertices";
  }
  if (a.locators.size() != b.locators.size()) return "locator count";
  for (size_t i = 0; i < a.locators.size(); ++i)
    if (a.locators[i].name != b.locators[i].name || a.locators[i].position != b.locators[i].position)
      return "locator " + a.locators[i].name;
  return {};
}

inline bool sameProbes(const std::vector<JointProbe>& a, const std::vector<JointProbe>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].name != b[i].name || a[i].madeDistance != b[i].madeDistance) return false;
  return true;
}

inline std::string statsDifference(const ConnectionStats& a, const ConnectionStats& b) {
  if (!(a.connection == b.connection)) return "connection";
  if (a.rules != b.rules || a.notes != b.notes) return "rules or notes";
  if (a.made.vertebraeAdded != b.made.vertebraeAdded || a.made.vertebraeRemoved != b.made.vertebraeRemoved) return "vertebra counts";
  if (a.largestJointGap != b.largestJointGap || a.rejoins != b.rejoins) return "joint gap or rejoins";
  if (!sameProbes(a.made.joints, b.made.joints)) return "joints";
  if (a.made.extrusionPath != b.made.extrusionPath) return "extrusion path";
  if (a.made.seamPairs != b.made.seamPairs || a.skin.boneVerticesOutside != b.skin.boneVerticesOutside ||
      a.skin.ringsAdded != b.skin.ringsAdded || a.skin.ringsCut != b.skin.ringsCut || a.skin.problems != b.skin.problems ||
      a.skin.bandRows != b.skin.bandRows || a.skin.bandQuads != b.skin.bandQuads)
    return "skin stage";
  return {};
}

// Empty when equal; else e.g. "Neck: bone Cervical03 vertices".
inline std::string stateDifference(const CreatureState& a, const CreatureState& b) {
  for (Slot s : allPartSlots()) {
    const PartState *x = a.part(s), *y = b.part(s);
    if (!x || !y) {
      if (x != y) return std::string(slotName(s)) + ": present in one only";
      continue;
    }
    if (std::string d = partDifference(*x, *y); !d.empty()) return std::string(slotName(s)) + ": " + d;
  }
  if (a.connections.size() != b.connections.size()) return "connection count";
  for (size_t k = 0; k < a.connections.size(); ++k)
    if (std::string d = statsDifference(a.connections[k], b.connections[k]); !d.empty())
      return "connections[" + std::to_string(k) + "]: " + d;
  return {};
}

}  // namespace bm::testutil
