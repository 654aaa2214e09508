#include "engine/creature/proportions.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "engine/bone_names.h"
#include "engine/rules/follow_rules.h"
#include "engine/rules/limb_length.h"
#include "engine/rules/spine_length.h"
#include "engine/rules/vertebra_curve.h"
#include "engine/skin/axis_warp.h"
#include "engine/skin/skin_follow.h"

namespace bm {
namespace {

bool isSpinePart(Slot s) {
  const Region r = slotRegion(s);
  return r == Region::Neck || r == Region::Chest || r == Region::Abdomen || r == Region::Tail;
}

glm::vec3 borderCentre(const PartState& part, const Border& b) {
  glm::vec3 c(0);
  for (std::uint32_t v : b.loop) c += part.skin.positions[v];
  return b.loop.empty() ? c : c / float(b.loop.size());
}

glm::vec3 centroidOf(const std::vector<glm::vec3>& ps) {
  glm::vec3 c(0);
  for (const glm::vec3& p : ps) c += p;
  return ps.empty() ? c : c / float(ps.size());
}

// Skin follow (thesis 4.5.1) against the part's bones before: each skin vertex moves with its
// closest bone point, matched by id (a vertebra copied in has no reference, one taken away no
// current: neither binds); the fixed border stays.
void followSkin(PartState& part, const std::vector<BoneState>& before, const Border* fixed, ProportionResult& r) {
  std::vector<const TriMesh*> ref, cur;
  for (const BoneState& b : part.bones)
    for (const BoneState& was : before)
      if (was.id == b.id && was.mesh.positions.size() == b.mesh.positions.size()) {
        ref.push_back(&was.mesh);
        cur.push_back(&b.mesh);
      }
  SkinFollowOptions fo;
  if (fixed) fo.staticVertices = fixed->loop;
  SkinFollowStats fs = followBones(part.skin, ref, cur, fo);
  if (!fs.error.empty()) r.notes.push_back("skin follow: " + fs.error);
}

// The sternum lies along the ribcage, so it stretches with the curve; the other bones of a spine
// part (the sacrum and pelvis, the scapulae) are compact and ride on it rigidly.
bool stretchesWithCurve(const BoneState& b) {
  auto n = parseBoneName(b.name);
  return n && n->base == BoneBase::Sternum;
}

// A spine part: the series by rule B with its ribs, every other bone riding on the curve's
// stretch, the skin stretched along it.
void lengthenSpinePart(PartState& part, float length, const glm::vec3& fixedEnd, const Border* fixed,
                       ProportionResult& r) {
  const std::vector<BoneState> before = part.bones;
  SpineLengthResult s = lengthenSpine(part, length, fixedEnd);
  if (!s.ok) {
    r.notes.push_back(s.error);
    return;
  }
  r.vertebraeAdded = s.added;
  r.vertebraeRemoved = s.removed;
  r.changes.push_back({std::string(slotName(part.slot)) + " vertebrae", "B (vertebra curve, length)", length, 1.0f});
  for (BoneState& b : part.bones) {
    if (b.inserted || std::find(s.moved.begin(), s.moved.end(), b.name) != s.moved.end()) continue;
    for (const BoneState& was : before)
      if (was.id == b.id) {
        const glm::vec3 c = centroidOf(was.mesh.positions), d = stretchAlongAxis(s.axis, length, c) - c;
        for (size_t i = 0; i < b.mesh.positions.size(); ++i)
          b.mesh.positions[i] = stretchesWithCurve(b) ? stretchAlongAxis(s.axis, length, was.mesh.positions[i])
                                                      : was.mesh.positions[i] + d;
        ++b.mesh.version;
      }
  }
  moveLocatorsWithBones(part, before);
  followSkin(part, before, fixed, r);
}

// A limb part: its long bones by rule A, the skin following them (its fixed border stays).
void lengthenLimbPart(PartState& part, float length, const Border* fixed, const ConnectOptions& o,
                      ProportionResult& r) {
  const std::vector<BoneState> before = part.bones;
  LimbLengthResult l = lengthenLimbBones(part, length, o.allometry);
  for (const std::string& n : l.notes) r.notes.push_back(n);
  r.changes.insert(r.changes.end(), l.changes.begin(), l.changes.end());
  if (l.moved.empty()) return;
  moveLocatorsWithBones(part, before);
  followSkin(part, before, fixed, r);
}

// The line thickness widens about: the series' curve of a spine part, else from the fixed border's
// centre to the far border's (a limb segment) or to the farthest skin vertex (a manus, a pes).
std::vector<glm::vec3> thicknessAxis(const PartState& part, const Border* fixed) {
  const glm::vec3 start = fixed ? borderCentre(part, *fixed) : centroidOf(part.skin.positions);
  if (isSpinePart(part.slot)) {
    std::vector<glm::vec3> line;
    for (const std::string& n : mainSeries(part, start)) line.push_back(vertebraPoint(*part.findBone(n)));
    if (line.size() >= 2) return line;
  }
  for (const Border& b : part.borders)
    if (&b != fixed && !b.loop.empty()) return {start, borderCentre(part, b)};
  glm::vec3 far = start;
  for (const glm::vec3& p : part.skin.positions)
    if (glm::length(p - start) > glm::length(far - start)) far = p;
  return {start, far};
}

void thicken(PartState& part, float thickness, const Border* fixed) {
  const std::vector<glm::vec3> axis = thicknessAxis(part, fixed);
  for (glm::vec3& p : part.skin.positions) p = scaleAcrossAxis(axis, thickness, p);
  for (BoneState& b : part.bones) {
    for (glm::vec3& p : b.mesh.positions) p = scaleAcrossAxis(axis, thickness, p);
    ++b.mesh.version;
  }
  for (Locator& l : part.locators)
    if (l.name.rfind("frame/", 0) != 0) l.position = scaleAcrossAxis(axis, thickness, l.position);
}

}  // namespace

bool lengthChangesPart(const PartState& part) {
  if (!takesProportions(part.slot)) return false;
  if (isSpinePart(part.slot)) return mainSeries(part, part.pivot).size() >= 2;
  return std::any_of(part.bones.begin(), part.bones.end(), stretchesInLength);
}

PartAxis partAxisEnds(const PartState& part) {
  const Border* fixed = fixedBorder(part);
  const glm::vec3 start = fixed ? borderCentre(part, *fixed) : part.pivot;
  for (const Border& b : part.borders)
    if (&b != fixed && !b.loop.empty() && (part.slot != Slot::Chest || b.neighbour == Slot::Neck))
      return {start, borderCentre(part, b)};
  glm::vec3 far = start;
  for (const glm::vec3& p : part.skin.positions)
    if (glm::length(p - start) > glm::length(far - start)) far = p;
  return {start, far};
}

const Border* fixedBorder(const PartState& part) {
  if (part.slot == Slot::Chest) return part.findBorder(Slot::Abdomen);
  if (auto p = proximalSlot(part.slot)) return part.findBorder(*p);
  return nullptr;
}

ProportionResult applyProportions(PartState& part, float length, float thickness, const ConnectOptions& o) {
  ProportionResult r;
  if (length == 1.0f && thickness == 1.0f) return r;
  if (!takesProportions(part.slot)) {
    r.notes.push_back(std::string(slotName(part.slot)) + ": the skull never deforms; no length or thickness");
    return r;
  }
  std::vector<glm::vec3> before;
  for (const Border& b : part.borders) before.push_back(borderCentre(part, b));
  const Border* fixed = fixedBorder(part);
  const glm::vec3 fixedEnd = fixed ? borderCentre(part, *fixed) : part.pivot;
  if (length != 1.0f) {
    if (isSpinePart(part.slot))
      lengthenSpinePart(part, length, fixedEnd, fixed, r);
    else
      lengthenLimbPart(part, length, fixed, o, r);
  }
  if (thickness != 1.0f) thicken(part, thickness, fixed);
  ++part.skin.version;
  ++part.version;
  for (size_t i = 0; i < part.borders.size(); ++i)
    r.borderMoves.push_back({part.borders[i].neighbour, borderCentre(part, part.borders[i]) - before[i]});
  return r;
}

}  // namespace bm
