// Plausibility advice: the three measures and the lines an artist reads (contract in
// plausibility.h).
#include "engine/advice/plausibility.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "engine/creature/stand.h"

namespace bm {
namespace {

std::string centimetres(float metres) { return std::to_string(std::lround(double(metres) * 100.0)) + " cm"; }

// Where the centre of mass lies off the support, in the body's words: "in front of", "behind",
// "to the left of" or "to the right of" (the largest of the two horizontal directions).
std::string offSide(const CreatureState& state, const Balance& b) {
  glm::vec3 nearest = b.support.front();
  for (std::size_t i = 0; i < b.support.size(); ++i) {
    const glm::vec3 &p = b.support[i], &q = b.support[(i + 1) % b.support.size()];
    const glm::vec3 pq = q - p;
    const float len2 = glm::dot(pq, pq);
    const float t = len2 > 0 ? std::clamp(glm::dot(b.centreOfMass - p, pq) / len2, 0.0f, 1.0f) : 0.0f;
    const glm::vec3 c = p + t * pq;
    const auto flat = [](glm::vec3 v) { return glm::vec3(v.x, 0, v.z); };
    if (glm::length(flat(b.centreOfMass - c)) < glm::length(flat(b.centreOfMass - nearest))) nearest = c;
  }
  glm::vec3 forward(0, 0, 1), left(1, 0, 0);
  if (const PartState* chest = state.part(Slot::Chest)) {
    forward = glm::mat3(chest->placement) * forward;
    left = glm::mat3(chest->placement) * left;
  }
  const glm::vec3 off = b.centreOfMass - nearest;
  const float f = glm::dot(off, forward) / std::max(glm::length(forward), 1e-6f);
  const float l = glm::dot(off, left) / std::max(glm::length(left), 1e-6f);
  if (std::fabs(f) >= std::fabs(l)) return f > 0 ? "in front of" : "behind";
  return l > 0 ? "to the left of" : "to the right of";
}

void balanceAdvice(const CreatureState& state, const Balance& b, std::vector<std::string>& out) {
  if (!b.margin) {
    out.push_back("It has no feet to stand on (a pes, or a forefoot its body walks on).");
    return;
  }
  if (*b.margin >= 0) return;
  out.push_back("It would tip over: its centre of mass is " + centimetres(-*b.margin) + " " + offSide(state, b) +
                " its feet (move the legs under the body).");
}

const LimbLoad* loadOf(const std::vector<LimbLoad>& limbs, Slot s) {
  for (const LimbLoad& l : limbs)
    if (l.slot == s) return &l;
  return nullptr;
}

// One line per thin limb part, or per pair when both sides are thin and of one animal.
void limbAdvice(const Document& doc, const std::vector<LimbLoad>& limbs, float massKg, std::size_t feet,
                std::vector<std::string>& out) {
  const auto animalOf = [&](Slot s) { const PartPlacement* p = doc.find(s); return p ? p->animal : std::string("?"); };
  const auto thin = [&](const LimbLoad* l) { return l && l->diameterRatio < kThinBoneFraction; };
  for (const LimbLoad& l : limbs) {
    if (!thin(&l)) continue;
    const LimbLoad* other = loadOf(limbs, mirrorSlot(l.slot));
    const bool pair = thin(other) && animalOf(other->slot) == animalOf(l.slot);
    if (pair && slotSide(l.slot) == Side::Right) continue;  // said with its left side
    const float ratio = pair ? std::min(l.diameterRatio, other->diameterRatio) : l.diameterRatio;
    const std::string who = pair ? "Both " + std::string(regionName(slotRegion(l.slot))) + " parts (" + animalOf(l.slot) + ") are"
                                 : std::string(slotName(l.slot)) + " (" + animalOf(l.slot) + ") is";
    out.push_back(who + " thin for the load: the bones are " + std::to_string(std::lround(ratio * 100.0f)) +
                  "% as thick as a " + std::to_string(std::lround(massKg)) + " kg body on " + std::to_string(feet) +
                  " legs asks for (scale up, or choose a sturdier animal's).");
  }
}

void sideAdvice(const std::vector<SideDifference>& sides, float size, std::vector<std::string>& out) {
  for (const SideDifference& d : sides) {
    if (d.metres <= kAsymmetryOfSize * size) continue;
    const std::string part(regionName(slotRegion(d.left)));
    out.push_back("The left and right " + part + " differ by " + centimetres(d.metres) +
                  (d.sameAnimal ? "" : " (they come from different animals)") +
                  " (mirror the edit to the other side).");
  }
}

float sizeOf(const CreatureState& state) {
  Aabb box;
  for (Slot s : allPartSlots())
    if (const PartState* p = state.part(s)) box.extend(bounds(p->skin.positions));
  if (box.empty()) return 0;
  const glm::vec3 e = box.max - box.min;
  return std::max({e.x, e.y, e.z});
}

}  // namespace

Plausibility assessPlausibility(const Library& lib, const Document& doc, const CreatureState& state) {
  Plausibility p;
  const std::vector<Slot> feet = creatureFeet(lib, doc);
  p.balance = balanceOf(state, feet);
  p.limbs = limbLoads(lib, doc, state, feet, p.balance.massKg);
  p.sides = sideDifferences(state);
  p.size = sizeOf(state);
  balanceAdvice(state, p.balance, p.advice);
  limbAdvice(doc, p.limbs, p.balance.massKg, feet.size(), p.advice);
  sideAdvice(p.sides, p.size, p.advice);
  return p;
}

}  // namespace bm
