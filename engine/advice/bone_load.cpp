// Bone load: each load-bearing limb part's bones against the weight they carry (contract in
// plausibility.h).
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "engine/advice/plausibility.h"
#include "engine/creature/stand.h"
#include "engine/mesh_checks.h"
#include "engine/creature/placement.h"

namespace bm {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The long-bone parts of a limb, which carry it: a pes hangs from these two, a manus from the arm's.
bool carriesLoad(Slot s) {
  const Region r = slotRegion(s);
  return r == Region::UpperArm || r == Region::Forearm || r == Region::Thigh || r == Region::LowerLeg;
}

// The mean diameter of a part's bones: the cylinder of their volume over the distance between
// its two border centres (the part's length). nullopt without two borders or bones.
std::optional<double> meanBoneDiameter(const QuadMesh& skin, const std::vector<Border>& borders,
                                       const std::vector<const TriMesh*>& bones) {
  if (borders.size() < 2 || bones.empty()) return std::nullopt;
  const BorderFrame a = borderFrame(skin, borders[0].loop), b = borderFrame(skin, borders[1].loop);
  const double length = glm::length(glm::dvec3(a.centre - b.centre));
  double volume = 0;
  for (const TriMesh* m : bones) volume += std::fabs(enclosedVolume(*m));
  if (!(length > 0) || !(volume > 0)) return std::nullopt;
  return 2.0 * std::sqrt(volume / (kPi * length));
}

std::optional<double> placedDiameter(const PartState& p) {
  std::vector<const TriMesh*> bones;
  for (const BoneState& b : p.bones) bones.push_back(&b.mesh);
  return meanBoneDiameter(p.skin, p.borders, bones);
}

std::optional<double> assetDiameter(const PartAsset& p) {
  std::vector<const TriMesh*> bones;
  for (const Bone& b : p.bones) bones.push_back(&b.mesh);
  return meanBoneDiameter(p.skin, p.borders, bones);
}

// The weight one leg of `animal` carries at rest, in kg: its mass over the feet it stands on.
double ownLoadPerLeg(const Animal& animal) {
  std::vector<const PartAsset*> parts;
  for (const auto& p : animal.parts) parts.push_back(p.get());
  const std::size_t feet = feetOf(parts).size();
  return feet ? animalMassKg(animal) / double(feet) : 0.0;
}

// The limb parts above each foot (a pes: its lower leg and thigh).
std::vector<Slot> loadBearing(const std::vector<Slot>& feet) {
  std::vector<Slot> out;
  for (Slot f : feet)
    for (std::optional<Slot> s = proximalSlot(f); s && carriesLoad(*s); s = proximalSlot(*s)) out.push_back(*s);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

float animalMassKg(const Animal& animal) {
  double volume = 0;
  for (const auto& p : animal.parts) {
    BorderLoops loops;
    for (const Border& b : p->borders) loops.push_back(b.loop);
    volume += std::max(0.0, enclosedVolume(capBorders(p->skin, loops)));
  }
  return float(volume * kBodyDensity);
}

std::vector<LimbLoad> limbLoads(const Library& lib, const Document& doc, const CreatureState& state,
                                const std::vector<Slot>& feet, float massKg) {
  std::vector<LimbLoad> out;
  if (feet.empty() || !(massKg > 0)) return out;
  const double load = massKg / double(feet.size());
  for (Slot s : loadBearing(feet)) {
    const PartPlacement* placed = doc.find(s);
    const PartState* p = state.part(s);
    const Animal* own = placed ? lib.find(placed->animal) : nullptr;
    const PartAsset* asset = own ? own->part(s) : nullptr;
    if (!p || !asset) continue;
    const std::optional<double> now = placedDiameter(*p), was = assetDiameter(*asset);
    const double ownLoad = ownLoadPerLeg(*own);
    if (!now || !was || !(ownLoad > 0)) continue;
    // Its own animal's bones were right for their load: d ~ M^0.36 gives what this load asks for.
    const double need = *was * std::pow(load / ownLoad, double(kBoneDiameterMassExponent));
    out.push_back({s, float(*now / need)});
  }
  return out;
}

}  // namespace bm
