#include "engine/creature/placement.h"

#include <cmath>
#include <functional>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/euler_angles.hpp>

#include "engine/creature/extra_limbs.h"
#include "engine/creature/proportions.h"

namespace bm {

BorderFrame borderFrame(const QuadMesh& skin, const std::vector<std::uint32_t>& loop) {
  BorderFrame f;
  if (loop.size() < 3) return f;
  for (std::uint32_t v : loop)
    if (v >= skin.positions.size()) return f;
  glm::vec3 c(0);
  for (std::uint32_t v : loop) c += skin.positions[v];
  c /= float(loop.size());
  glm::vec3 n(0);
  for (size_t i = 0; i < loop.size(); ++i) {
    const glm::vec3& a = skin.positions[loop[i]];
    const glm::vec3& b = skin.positions[loop[(i + 1) % loop.size()]];
    n += glm::cross(a - c, b - c);
  }
  float nl = glm::length(n);
  if (!(nl > 0)) return f;
  n /= nl;
  glm::vec3 centroid(0);
  for (const glm::vec3& p : skin.positions) centroid += p;
  centroid /= float(skin.positions.size());
  if (glm::dot(n, c - centroid) < 0) n = -n;
  glm::vec3 d = skin.positions[loop[0]] - c;
  d -= n * glm::dot(d, n);
  float dl = glm::length(d);
  if (!(dl > 0)) return f;
  float r = 0;
  for (std::uint32_t v : loop) r += glm::length(skin.positions[v] - c);
  f.valid = true;
  f.centre = c;
  f.normal = n;
  f.dorsal = d / dl;
  f.radius = r / float(loop.size());
  return f;
}

PartState instantiatePart(const PartAsset& asset, const PartPlacement& p) {
  PartState s;
  s.slot = asset.slot;
  s.animal = asset.animal;
  s.asset = &asset;
  s.skin = asset.skin;
  s.borders = asset.borders;
  s.bones.reserve(asset.bones.size());
  for (const Bone& b : asset.bones)
    s.bones.push_back({static_cast<std::uint32_t>(s.bones.size()), b.name, &b, b.mesh, false});
  s.locators = asset.locators;
  s.pivot = partPivot(asset, p.slot);
  s.transform(placementMatrix(p, s.pivot));
  return s;
}

namespace {

// The rotation of a placement (a rotation times a uniform scale plus a shift).
glm::mat3 rotationOf(const glm::mat4& placement) {
  const glm::mat3 a(placement);
  const float det = glm::determinant(a);
  return det > 0 ? a / std::cbrt(det) : glm::mat3(1.0f);
}

}  // namespace

glm::mat4 snapTransform(const PartState& mover, const PartState& target, SnapAlign align) {
  const Border* mb = mover.findBorder(target.slot);
  const Border* tb = target.findBorder(mover.slot);
  if (!mb || !tb) return glm::mat4(1.0f);
  BorderFrame m = borderFrame(mover.skin, mb->loop);
  BorderFrame t = borderFrame(target.skin, tb->loop);
  if (!m.valid || !t.valid) return glm::mat4(1.0f);
  if (align == SnapAlign::Posture) {
    const glm::mat3 r = rotationOf(target.placement) * glm::transpose(rotationOf(mover.placement));
    glm::mat4 out(r);
    out[3] = glm::vec4(t.centre - r * m.centre, 1.0f);
    return out;
  }
  // Orthonormal frames (dorsal, normal, side); the target's with its normal reversed.
  glm::mat3 fm(m.dorsal, m.normal, glm::cross(m.dorsal, m.normal));
  glm::vec3 tn = -t.normal;
  glm::mat3 ft(t.dorsal, tn, glm::cross(t.dorsal, tn));
  glm::mat3 r = ft * glm::transpose(fm);
  glm::mat4 out(r);
  glm::vec3 shift = t.centre - r * m.centre;
  out[3] = glm::vec4(shift, 1.0f);
  return out;
}

std::optional<Slot> snapTarget(const Library& lib, const Document& doc, Slot s) {
  auto placed = [&](Slot other) {
    const PartPlacement* p = doc.find(other);
    return p && lib.part(p->animal, other);
  };
  const std::optional<Slot> prox = proximalSlot(s);
  std::optional<Slot> first;
  for (const PartConnection& c : doc.connections) {
    if (c.out != s && c.in != s) continue;
    const Slot other = c.out == s ? c.in : c.out;
    if (!placed(other)) continue;
    if (prox && other == *prox) return other;
    if (!first) first = other;
  }
  return first;
}

void placeParts(const Library& lib, const Document& doc, CreatureState& out) {
  for (auto& p : out.parts) p.reset();
  // Instantiate without the user transform first: snapping happens before it.
  for (const PartPlacement& p : doc.parts) {
    const PartAsset* asset = lib.part(p.animal, p.slot);
    if (!asset) continue;
    PartPlacement rest = p;
    rest.translate = glm::vec3(0);
    rest.rotateDegrees = glm::vec3(0);
    rest.scale = 1.0f;
    auto part = std::make_shared<PartState>(instantiatePart(*asset, rest));
    // Still in asset space: an extra pair's part takes its slot (and an upper arm its scapula),
    // and the chest gets its sockets for the extra upper arms. A socket that finds no place is
    // missing: the extra arm's connection then reports the border it lacks.
    if (isExtraSlot(p.slot))
      adoptExtraSlot(*part, p.slot, lib.part(p.animal, Slot::Chest), lib.part(p.animal, Slot::Abdomen),
                     p.slot == Slot::Chest2 ? secondTrunkSocketFacing(lib, doc) : std::nullopt);
    if (p.slot == Slot::Chest && doc.hasExtraParts()) cutExtraSockets(*part, doc);
    out.parts[static_cast<int>(p.slot)] = std::move(part);
  }
  // A snapping part snaps onto the connected neighbour on its trunk side (its proximal slot: a
  // head onto its neck, a neck onto its chest), or, with none connected there, onto the part of
  // its first connection; that part is placed first, so a chain of snapping parts (an eagle's
  // head and neck on a dog) ends up on the trunk whatever order the connections come in.
  std::array<int, kPartSlotCount> state{};  // 0 not yet, 1 being placed, 2 placed
  // Length and thickness (proportions.h): how far each part's borders moved, and how far a part
  // that does not snap was carried by the parts it hangs from (a head at the end of a longer neck).
  std::array<std::vector<std::pair<Slot, glm::vec3>>, kPartSlotCount> borderMoves;
  std::array<glm::vec3, kPartSlotCount> ride{};
  std::function<void(Slot)> finish = [&](Slot s) {
    const int i = static_cast<int>(s);
    if (state[i] != 0 || !out.parts[i]) return;
    state[i] = 1;
    const PartPlacement* p = doc.find(s);
    const std::optional<Slot> other = p->snap ? snapTarget(lib, doc, s) : std::nullopt;
    if (other) {
      finish(*other);  // a part in the middle of being placed (a cycle) is taken as it is
      out.edit(s)->transform(snapTransform(*out.part(s), *out.part(*other), p->align));
    }
    out.edit(s)->transform(placementMatrix(*p, out.part(s)->pivot));
    if (const std::optional<Slot> prox = proximalSlot(s); !other && prox && out.part(*prox)) {
      finish(*prox);
      ride[i] = ride[static_cast<int>(*prox)];
      for (const auto& [to, d] : borderMoves[static_cast<int>(*prox)])
        if (to == s) ride[i] += d;
      if (ride[i] != glm::vec3(0)) out.edit(s)->transform(glm::translate(glm::mat4(1.0f), ride[i]));
    }
    if (p->length != 1.0f || p->thickness != 1.0f)
      borderMoves[i] = applyProportions(*out.edit(s), p->length, p->thickness).borderMoves;
    state[i] = 2;
  };
  for (const PartPlacement& p : doc.parts) finish(p.slot);
}

PartPlacement withoutSnap(const PartPlacement& p, const PartAsset& asset, const glm::mat4& placement) {
  PartPlacement out = p;
  out.snap = false;
  const glm::mat3 a(placement);
  const float det = glm::determinant(a);
  const float s = det > 0 ? std::cbrt(det) : 1.0f;
  const glm::mat3 r = rotationOf(placement);
  float z = 0, y = 0, x = 0;
  glm::extractEulerAngleZYX(glm::mat4(r), z, y, x);  // r = Rz(z) Ry(y) Rx(x), as placementMatrix
  out.rotateDegrees = glm::degrees(glm::vec3(x, y, z));
  out.scale = s;
  const glm::vec3 pivot = partPivot(asset, p.slot);
  out.translate = glm::vec3(placement[3]) - pivot + a * pivot;
  return out;
}

void holdUnlinked(const Library& lib, Document& doc) {
  std::vector<Slot> free;
  for (const PartConnection& c : doc.connections)
    if (c.unlinked && !c.hold) free.insert(free.end(), {c.out, c.in});
  if (free.empty()) return;
  CreatureState placed;
  placeParts(lib, doc, placed);
  for (Slot s : free)
    if (PartPlacement* p = doc.find(s); p && p->snap && placed.part(s))
      *p = withoutSnap(*p, *placed.part(s)->asset, placed.part(s)->placement);
  placeParts(lib, doc, placed);
  for (PartConnection& c : doc.connections)
    if (c.unlinked && !c.hold && placed.part(c.out) && placed.part(c.in))
      c.hold = UnlinkHold{placed.part(c.out)->placement, placed.part(c.in)->placement};
}

}  // namespace bm
