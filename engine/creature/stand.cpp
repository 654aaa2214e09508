#include "engine/creature/stand.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>

#include "engine/creature/placement.h"
#include "engine/rules/frames.h"

namespace bm {
namespace {

// A manus is a foot when it reaches this close to its animal's ground, as a fraction of the
// animal's height: a quadruped's forepaw does (the crocodile's sprawl 7%, the others 0), a human
// hand at the thigh, a T. rex's arm or an eagle's wing tip does not (40% and more).
constexpr float kForefootOfHeight = 0.2f;
// Fitting the contacts again after the turn, since another vertex may then be a foot's lowest:
// two rounds leave under 0.1 mm on the built-in animals.
constexpr int kStandRounds = 3;
// Feet closer than this in the ground plane give no direction to level along (metres).
constexpr float kMinFootSpread = 1e-3f;

constexpr std::array<Slot, 4> kFootSlots{Slot::LtPes, Slot::RtPes, Slot::LtManus, Slot::RtManus};

float lowestY(const QuadMesh& m) {
  float y = std::numeric_limits<float>::max();
  for (const glm::vec3& p : m.positions) y = std::min(y, p.y);
  return y;
}

glm::vec3 lowestPoint(const QuadMesh& m, const glm::mat4& motion) {
  glm::vec3 best(0, std::numeric_limits<float>::max(), 0);
  for (const glm::vec3& p : m.positions) {
    const glm::vec3 q(motion * glm::vec4(p, 1.0f));
    if (q.y < best.y) best = q;
  }
  return best;
}

// The upward normal of the plane (or line, or point) through the contacts, least squares.
glm::vec3 groundNormal(const std::vector<glm::vec3>& c) {
  glm::vec3 mean(0);
  for (const glm::vec3& p : c) mean += p;
  mean /= float(c.size());
  double sxx = 0, sxz = 0, szz = 0, sxy = 0, szy = 0;
  for (const glm::vec3& p : c) {
    const glm::vec3 d = p - mean;
    sxx += d.x * d.x, sxz += d.x * d.z, szz += d.z * d.z, sxy += d.x * d.y, szy += d.z * d.y;
  }
  const double det = sxx * szz - sxz * sxz, spread2 = double(kMinFootSpread) * kMinFootSpread * c.size();
  if (det > spread2 * spread2) {  // y = a x + b z through the mean
    const double a = (sxy * szz - szy * sxz) / det, b = (szy * sxx - sxy * sxz) / det;
    return glm::normalize(glm::vec3(float(-a), 1.0f, float(-b)));
  }
  if (sxx + szz > spread2) {  // the feet on a line: level that line, keep the turn about it
    glm::vec3 far = c.front();
    for (const glm::vec3& p : c)
      if (glm::length(p - mean) > glm::length(far - mean)) far = p;
    const glm::vec3 along = glm::normalize(far - mean);
    const glm::vec3 across = glm::normalize(glm::cross(along, glm::vec3(0, 1, 0)));
    return glm::normalize(glm::cross(across, along)) * (glm::cross(across, along).y < 0 ? -1.0f : 1.0f);
  }
  return glm::vec3(0, 1, 0);
}

// The upward normal of the line through the contacts seen from the side (their left-right
// positions along the horizontal `across` dropped), least squares: a pitch, never a roll. Feet
// side by side give no slope.
glm::vec3 sagittalNormal(const std::vector<glm::vec3>& c, const glm::vec3& across) {
  const glm::vec3 forward = glm::normalize(glm::cross(across, glm::vec3(0, 1, 0)));
  double mf = 0, my = 0;
  for (const glm::vec3& p : c) mf += glm::dot(p, forward), my += p.y;
  mf /= double(c.size()), my /= double(c.size());
  double sff = 0, sfy = 0;
  for (const glm::vec3& p : c) {
    const double f = glm::dot(p, forward) - mf;
    sff += f * f, sfy += f * (p.y - my);
  }
  if (sff <= double(kMinFootSpread) * kMinFootSpread * c.size()) return glm::vec3(0, 1, 0);
  return glm::normalize(glm::vec3(0, 1, 0) - float(sfy / sff) * forward);
}

}  // namespace

std::vector<Slot> feetOf(const std::vector<const PartAsset*>& parts) {
  float lo = std::numeric_limits<float>::max(), hi = -lo;
  for (const PartAsset* p : parts)
    for (const glm::vec3& v : p->skin.positions) lo = std::min(lo, v.y), hi = std::max(hi, v.y);
  std::vector<Slot> out;
  for (const PartAsset* p : parts) {
    const Region r = slotRegion(p->slot);
    if (r == Region::Pes || (r == Region::Manus && lowestY(p->skin) - lo <= kForefootOfHeight * (hi - lo)))
      out.push_back(p->slot);
  }
  return out;
}

bool standsOn(const Library& lib, const std::string& animal, Slot slot) {
  const Animal* a = lib.find(animal);
  if (!a || !a->part(slot)) return false;
  std::vector<const PartAsset*> parts;
  for (const auto& p : a->parts) parts.push_back(p.get());
  const std::vector<Slot> feet = feetOf(parts);
  return std::find(feet.begin(), feet.end(), slot) != feet.end();
}

bool isStill(const glm::mat4& motion, float reach, float tolerance) {
  float worst = glm::length(glm::vec3(motion[3]));
  for (int c = 0; c < 3; ++c) worst += reach * glm::length(glm::vec3(motion[c]) - glm::vec3(glm::mat4(1.0f)[c]));
  return worst <= tolerance;
}

StandResult standOn(const std::vector<const QuadMesh*>& feet, const glm::mat4& start, std::optional<glm::vec3> across) {
  StandResult out;
  out.feet = int(feet.size());
  if (feet.empty()) return out;
  glm::mat4 motion = start;
  for (int round = 0; round < kStandRounds; ++round) {
    std::vector<glm::vec3> contacts;
    for (const QuadMesh* f : feet) contacts.push_back(lowestPoint(*f, motion));
    glm::vec3 centre(0);
    for (const glm::vec3& c : contacts) centre += c;
    centre /= float(contacts.size());
    const glm::vec3 normal = across ? sagittalNormal(contacts, *across) : groundNormal(contacts);
    const glm::mat4 level(glm::mat3_cast(rotationBetween(normal, glm::vec3(0, 1, 0))));
    motion = glm::translate(glm::mat4(1.0f), centre) * level * glm::translate(glm::mat4(1.0f), -centre) * motion;
  }
  // Only the turn is kept: it is made about the feet where they are now, so standing moves the
  // feet straight up or down (turning the body level about its chest and back about its feet
  // would slide it along the ground each time).
  glm::vec3 feetNow(0);
  for (const QuadMesh* f : feet) feetNow += lowestPoint(*f, glm::mat4(1.0f));
  feetNow /= float(feet.size());
  motion = glm::translate(glm::mat4(1.0f), feetNow) * glm::mat4(glm::mat3(motion)) * glm::translate(glm::mat4(1.0f), -feetNow);
  float ground = std::numeric_limits<float>::max(), top = -ground;
  for (const QuadMesh* f : feet) {
    const float y = lowestPoint(*f, motion).y;
    ground = std::min(ground, y), top = std::max(top, y);
  }
  out.motion = glm::translate(glm::mat4(1.0f), glm::vec3(0, -ground, 0)) * motion;
  out.worstContact = top - ground;
  return out;
}

glm::mat4 levelBody(const PartState* chest) {
  if (!chest) return glm::mat4(1.0f);
  const glm::mat3 a(chest->placement);
  const glm::mat3 r = a / std::cbrt(glm::determinant(a));
  const glm::vec3 forward = r * glm::vec3(0, 0, 1);  // animals face +Z (engine/part.h)
  const float heading = std::hypot(forward.x, forward.z) > 1e-6f ? std::atan2(forward.x, forward.z) : 0.0f;
  const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), heading, glm::vec3(0, 1, 0)) * glm::mat4(glm::transpose(r));
  return glm::translate(glm::mat4(1.0f), chest->pivot) * turn * glm::translate(glm::mat4(1.0f), -chest->pivot);
}

std::vector<Slot> creatureFeet(const Library& lib, const Document& doc) {
  const PartPlacement* chest = doc.find(Slot::Chest);
  std::vector<Slot> out;
  for (Slot s : kFootSlots) {
    const PartPlacement* p = doc.find(s);
    if (!p || !standsOn(lib, p->animal, s)) continue;
    // A forefoot carries the creature only when its body walks on its hands too: a bear's paw
    // on a human's arm is a hand.
    if (slotRegion(s) == Region::Manus && chest && lib.part(chest->animal, s) && !standsOn(lib, chest->animal, s)) continue;
    out.push_back(s);
  }
  return out;
}

StandResult standMotion(const Library& lib, const Document& doc) {
  CreatureState placed;
  placeParts(lib, doc, placed);
  std::vector<const QuadMesh*> feet;
  for (Slot s : creatureFeet(lib, doc))
    if (placed.part(s)) feet.push_back(&placed.part(s)->skin);
  const PartState* chest = placed.part(Slot::Chest);
  const glm::mat4 level = levelBody(chest);
  // The body's left-right axis once levelled: standing never rolls it about its length (feet of
  // two heights on the two sides, halfway through an edit, would tip it on its side).
  std::optional<glm::vec3> across;
  if (chest) across = glm::normalize(glm::mat3(level) * glm::vec3(chest->placement[0]));
  return standOn(feet, level, across);
}

}  // namespace bm
