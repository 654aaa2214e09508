#include "engine/import/import_animal.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>

#include <glm/geometric.hpp>

#include "engine/builder/connections.h"
#include "engine/import/cut_parts.h"
#include "engine/import/import_bones.h"
#include "engine/validate.h"

namespace bm::import {
namespace {

std::string metres(float m) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(m >= 10 ? 0 : m >= 0.1f ? 2 : 1) << (m >= 0.1f ? m : m * 1000)
    << (m >= 0.1f ? " m" : " mm");
  return s.str();
}

// Scale and placement: the mesh's size within the animals' range, every joint near the mesh.
std::vector<std::string> sanityProblems(const SkinnedModel& m) {
  std::vector<std::string> out;
  if (m.positions.empty()) return {"the mesh has no vertices"};
  const Aabb box = bounds(m.positions);
  const float size = glm::length(box.size());
  if (!(size <= kMaxAnimalMetres))
    out.push_back("absurd scale: the mesh is " + metres(size) + " across (at most " + metres(kMaxAnimalMetres) +
                  "); was it modelled in centimetres or millimetres? scale it to metres before exporting");
  else if (size < kMinAnimalMetres)
    out.push_back("absurd scale: the mesh is " + metres(size) + " across (at least " + metres(kMinAnimalMetres) +
                  "); scale it to metres before exporting");
  if (!out.empty()) return out;
  for (const ModelJoint& j : m.joints) {
    const glm::vec3 d = glm::max(box.min - j.head, j.head - box.max);
    const float outside = glm::length(glm::max(d, glm::vec3(0)));
    if (outside > kJointOutsideShare * size) {
      out.push_back("the mesh is far from its joints: joint '" + j.name + "' is " + metres(outside) +
                    " outside the mesh (apply the armature's and the mesh's transforms so they line up)");
      break;
    }
  }
  return out;
}

// How far the model's right side is from the mirror of its left: the largest distance from a
// vertex of the right part to the nearest vertex of the mirrored left one.
float asymmetry(const QuadMesh& left, const QuadMesh& right) {
  float worst = 0;
  for (const glm::vec3& r : right.positions) {
    float best = 1e30f;
    for (const glm::vec3& l : left.positions) best = std::min(best, glm::length(glm::vec3(-l.x, l.y, l.z) - r));
    worst = std::max(worst, best);
  }
  return worst;
}

glm::vec3 loopCentre(const PartAsset& p, Slot n) {
  const Border* b = p.findBorder(n);
  if (!b) return meanPoint(p.skin.positions);
  glm::vec3 c(0);
  for (std::uint32_t v : b->loop) c += p.skin.positions[v];
  return c / static_cast<float>(b->loop.size());
}

void addFrames(std::array<PartAsset, kSlotCount>& parts) {
  // The frame locators lie this far from the pivot (as the builder's).
  constexpr float kFrameReach = 0.1f;
  const PartAsset& chest = parts[static_cast<int>(Slot::Chest)];
  const glm::vec3 trunk = glm::normalize(loopCentre(chest, Slot::Neck) - loopCentre(chest, Slot::Abdomen));
  for (PartAsset& p : parts) {
    const auto prox = proximalSlot(p.slot);
    const glm::vec3 pivot = prox ? loopCentre(p, *prox) : meanPoint(p.skin.positions);
    glm::vec3 cranial = trunk;
    if (p.slot == Slot::Neck) cranial = loopCentre(p, Slot::Head) - loopCentre(p, Slot::Chest);
    if (p.slot == Slot::Head || p.slot == Slot::Tail) {
      const glm::vec3 far = meanPoint(p.skin.positions) - pivot;
      cranial = p.slot == Slot::Head ? far : -far;
    }
    if (glm::length(cranial) == 0) cranial = trunk;
    p.locators.push_back({"frame/pivot", pivot});
    p.locators.push_back({"frame/lateral", pivot + glm::vec3(kFrameReach, 0, 0)});
    p.locators.push_back({"frame/cranial", pivot + glm::normalize(cranial) * kFrameReach});
  }
}

// The right part as the mirror of the left: skin, borders (same indices), bones.
PartAsset mirroredPart(const PartAsset& left) {
  PartAsset r;
  r.animal = left.animal;
  r.slot = mirrorSlot(left.slot);
  r.skin = mirrored(left.skin);
  for (const Border& b : left.borders) r.borders.push_back({mirrorSlot(b.neighbour), b.loop});
  for (const Bone& b : left.bones) r.bones.push_back(builder::mirroredBone(b));
  return r;
}

// The parts: centre and left from the cut and the bones, right ones mirrored from the left,
// with a note when the model's own right side is not the mirror of its left.
std::array<PartAsset, kSlotCount> makeParts(const CutResult& cut, builder::SlotBones& bones, const std::string& id,
                                            float size, std::vector<std::string>& notes) {
  std::array<PartAsset, kSlotCount> parts;
  float worst = 0;
  Slot worstSlot = Slot::RtUpperArm;
  for (Slot s : allSlots()) {
    const int i = static_cast<int>(s);
    if (!cut.parts[i] || slotSide(s) == Side::Right) continue;
    PartAsset& p = parts[i];
    p.animal = id;
    p.slot = s;
    p.skin = cut.parts[i]->skin;
    p.borders = cut.parts[i]->borders;
    p.bones = std::move(bones[i]);
    if (slotSide(s) == Side::Center) {
      const std::size_t n = p.bones.size();
      for (std::size_t k = 0; k < n; ++k)
        if (p.bones[k].name.rfind("Lt", 0) == 0) p.bones.push_back(builder::mirroredBone(p.bones[k]));
      continue;
    }
    parts[static_cast<int>(mirrorSlot(s))] = mirroredPart(p);
    const float a = asymmetry(p.skin, cut.parts[static_cast<int>(mirrorSlot(s))]->skin);
    if (a > worst) worst = a, worstSlot = mirrorSlot(s);
  }
  if (worst > kSymmetryShare * size)
    notes.push_back("the model is not symmetric: its right side is up to " + metres(worst) + " from the mirrored left (" +
                    std::string(slotName(worstSlot)) + "); the right parts are made as the left's mirror");
  else
    notes.push_back("left and right are mirrors (within " + metres(worst) + "); the right parts are the left's mirror");
  return parts;
}

}  // namespace

CutShifts cutShiftsFrom(const CutShiftEntries& entries, std::vector<std::string>& problems) {
  CutShifts shifts{};
  std::array<const std::string*, kSlotCount> givenBy{};
  for (const auto& [name, loops] : entries) {
    const auto s = slotFromName(name);
    if (!s) {
      problems.push_back("cut entry '" + name + "': not a slot name");
      continue;
    }
    if (!proximalSlot(*s)) {
      problems.push_back("cut entry '" + name + "': no cut ends at the " + name + " (cuts are named by the slot beyond them)");
      continue;
    }
    for (Slot side : {*s, mirrorSlot(*s)}) {
      const int i = static_cast<int>(side);
      if (givenBy[i] && shifts[i] != loops) {
        problems.push_back("cut entry '" + name + "': " + std::to_string(loops) + " loops, but '" + *givenBy[i] + "' says " +
                           std::to_string(shifts[i]) + " (both sides move together)");
        break;
      }
      shifts[i] = loops;
      givenBy[i] = &name;
    }
  }
  return shifts;
}

// A note names at most this many of the model's bone meshes that were not used.
constexpr std::size_t kNamedUnusedMeshes = 8;

ImportResult importAnimal(const SkinnedModel& model, const ImportOptions& options) {
  // The share of the work done after each stage (the bones take most of it).
  constexpr float kMapped = 0.05f, kCut = 0.3f, kBones = 0.85f;
  auto progress = [&](float done) {
    if (options.progress) options.progress(done);
  };
  ImportResult r;
  r.problems = sanityProblems(model);
  if (!r.problems.empty()) return r;
  const CutShifts shifts = cutShiftsFrom(options.cuts, r.problems);
  if (!r.problems.empty()) return r;
  const JointMapping map = mapJoints(model, options.map);
  r.mapping = map;
  progress(kMapped);
  // Cut also when the mapping has problems: the preview shows where the mapped joints cut.
  const CutResult cut = cutParts(model, map, shifts);
  r.preview = cut.preview;
  progress(kCut);
  if (!map.ok()) {
    r.problems = map.problems;
    return r;
  }
  r.notes = cut.notes;
  if (!cut.ok()) {
    r.problems = cut.problems;
    return r;
  }
  const PlanCounts counts = nearestPlan(model, map, cut);
  BoneResult bones = generateBones(model, map, cut, counts);
  progress(kBones);
  if (!bones.problems.empty()) {
    r.problems = bones.problems;
    return r;
  }
  r.notes.push_back(std::string("bones made from the joint chain in the counts of a ") +
                    (counts.plan == builder::BodyPlan::Bird    ? "bird"
                     : counts.plan == builder::BodyPlan::Biped ? "biped"
                                                               : "quadruped") +
                    " (" + std::to_string(counts.cervical) +
                    " cervical, " + std::to_string(counts.thoracic) + " thoracic, " + std::to_string(counts.lumbar) +
                    " lumbar vertebrae)");
  if (bones.fromModel > 0 || !bones.unusedMeshes.empty()) {
    std::string unused;
    for (std::size_t i = 0; i < bones.unusedMeshes.size() && i < kNamedUnusedMeshes; ++i)
      unused += (i ? ", " : "") + bones.unusedMeshes[i];
    if (bones.unusedMeshes.size() > kNamedUnusedMeshes) unused += ", ...";
    r.notes.push_back(std::to_string(bones.fromModel) + " bone(s) take the model's own bone meshes" +
                      (unused.empty() ? std::string()
                                      : "; " + std::to_string(bones.unusedMeshes.size()) +
                                            " bone mesh(es) match no bone made and are not used (" + unused + ")"));
  }
  const float size = glm::length(bounds(model.positions).size());
  std::array<PartAsset, kSlotCount> parts = makeParts(cut, bones.bones, options.id, size, r.notes);
  std::array<bool, kSlotCount> present{};
  for (Slot s : allSlots()) present[static_cast<int>(s)] = cut.parts[static_cast<int>(s)].has_value();
  builder::Specimen spec;
  spec.plan = counts.plan;
  spec.hasTailPart = present[static_cast<int>(Slot::Tail)];
  spec.spine.lumbar = counts.lumbar;
  builder::addConnections(spec, parts, present);
  addFrames(parts);
  Animal a;
  a.info.id = options.id;
  a.info.name = options.name.empty() ? options.id : options.name;
  a.info.stance = counts.plan == builder::BodyPlan::Biped ? Stance::Plantigrade : Stance::Digitigrade;
  for (Slot s : allSlots())
    if (present[static_cast<int>(s)]) a.parts.push_back(std::make_shared<const PartAsset>(std::move(parts[static_cast<int>(s)])));
  for (const AnimalProblem& p : validateAnimal(a))
    if (!p.problem.warning)
      r.problems.push_back(std::string(slotName(p.slot)) + ": " + p.problem.field + ": " + p.problem.message);
    else
      r.notes.push_back(std::string(slotName(p.slot)) + ": " + p.problem.message);
  if (r.problems.empty()) r.animal = std::move(a);
  progress(1.0f);
  return r;
}

}  // namespace bm::import
