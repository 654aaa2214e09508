#include "engine/creature/size_match.h"

#include <algorithm>

#include <glm/geometric.hpp>
#include <vector>

#include "engine/creature/extra_limbs.h"
#include "engine/creature/placement.h"

namespace bm {
namespace {

// True when `slot` hangs from `root` (root's part is on its chain towards the chest).
bool hangsFrom(Slot slot, Slot root) {
  for (std::optional<Slot> p = proximalSlot(slot); p; p = proximalSlot(*p))
    if (*p == root) return true;
  return false;
}

int depth(Slot s) {
  int d = 0;
  for (std::optional<Slot> p = proximalSlot(s); p; p = proximalSlot(*p)) ++d;
  return d;
}

// The radius of the socket the chest `chest` gets for the extra upper arm in `slot` (cut as
// placement cuts it); 0 when none can be cut.
float extraSocketRadius(const PartAsset& chest, const Document& doc, Slot slot) {
  PartState c = instantiatePart(chest, PartPlacement{});
  cutExtraSockets(c, doc);
  const Border* b = c.findBorder(slot);
  if (!b) return 0.0f;
  const BorderFrame f = borderFrame(c.skin, b->loop);
  return f.valid ? f.radius : 0.0f;
}

// A second chest (a centaur's man's) is as broad across its shoulders as the first chest (the
// horse's) is across its own: a torso sized to the neck border it stands on, as other parts are
// sized to their sockets, would be as wide at the waist as a horse's neck, 2.6 times a man.
constexpr float kSecondChestWidthOfFirst = 1.0f;

// Side to side, over the part's skin at rest (asset space: animals face +Z, X is lateral).
float partWidth(const PartAsset& p) {
  float lo = 1e30f, hi = -1e30f;
  for (const glm::vec3& v : p.skin.positions) lo = std::min(lo, v.x), hi = std::max(hi, v.x);
  return hi > lo ? hi - lo : 0.0f;
}

// A wing pair on a body spans at most this many of the body's lengths: a pegasus or griffin in
// art spans about twice its length (an eagle itself spans four times its own; scaled to a
// horse's back at the socket's width it would span four horse lengths).
constexpr float kMaxSpanOfBodyLength = 2.0f;

// Front to back, over every part of the animal at rest (asset space: animals face +Z).
float animalLength(const Animal& a) {
  float lo = 1e30f, hi = -1e30f;
  for (const auto& p : a.parts)
    for (const glm::vec3& v : p->skin.positions) lo = std::min(lo, v.z), hi = std::max(hi, v.z);
  return hi > lo ? hi - lo : 0.0f;
}

// How far `a`'s forelimb on the side of `upperArm` reaches from its shoulder border's centre.
float forelimbReach(const Animal& a, Slot upperArm) {
  const PartAsset* arm = a.part(upperArm);
  const Border* b = arm ? arm->findBorder(Slot::Chest) : nullptr;
  if (!b) return 0.0f;
  const BorderFrame f = borderFrame(arm->skin, b->loop);
  float reach = 0;
  const Side side = slotSide(upperArm);
  for (Slot s : {upperArm, slotOf(Region::Forearm, side), slotOf(Region::Manus, side)})
    if (const PartAsset* p = a.part(s))
      for (const glm::vec3& v : p->skin.positions) reach = std::max(reach, glm::length(v - f.centre));
  return reach;
}

// The largest scale of an extra forelimb pair of `limb` on the body of `body` at `bodyScale`
// (kMaxSpanOfBodyLength); no limit when either cannot be measured.
float extraPairScaleLimit(const Animal& limb, Slot upperArm, const Animal& body, float bodyScale) {
  const float reach = forelimbReach(limb, upperArm), length = animalLength(body) * bodyScale;
  if (!(reach > 0) || !(length > 0)) return kMaxScale;
  return kMaxSpanOfBodyLength * length / (2.0f * reach);
}

}  // namespace

std::vector<Slot> partsHangingFrom(const Document& doc, Slot root) {
  std::vector<Slot> out;
  for (const PartPlacement& p : doc.parts)
    if (hangsFrom(p.slot, root)) out.push_back(p.slot);
  std::stable_sort(out.begin(), out.end(), [](Slot a, Slot b) { return depth(a) < depth(b); });
  return out;
}

float borderRadius(const PartAsset& asset, Slot neighbour) {
  for (const Border& b : asset.borders)
    if (b.neighbour == neighbour) {
      const BorderFrame f = borderFrame(asset.skin, b.loop);
      return f.valid ? f.radius : 0.0f;
    }
  return 0.0f;
}

std::optional<Slot> sizeReference(const Document& doc, Slot slot) {
  if (std::optional<Slot> prox = proximalSlot(slot); prox && doc.find(*prox)) return prox;
  for (Slot n : neighbours(slot))
    if (doc.find(n)) return n;
  return std::nullopt;
}

std::optional<float> socketScale(const Library& lib, const Document& doc, Slot slot) {
  const PartPlacement* p = doc.find(slot);
  const std::optional<Slot> ref = sizeReference(doc, slot);
  if (!p || !ref) return std::nullopt;
  const PartPlacement* rp = doc.find(*ref);
  const PartAsset* own = lib.part(p->animal, slot);
  const PartAsset* other = lib.part(rp->animal, *ref);
  if (!own || !other) return std::nullopt;
  // Assets name the 17 slots: an extra pair's parts meet their own instance by the base names.
  // A second chest is sized by its breadth, not by the neck border it stands on (above).
  const bool trunk = slot == Slot::Chest2;
  const float mine = trunk ? partWidth(*own) : borderRadius(*own, baseSlot(*ref));
  const float socket = (trunk                                          ? kSecondChestWidthOfFirst * partWidth(*other)
                        : isExtraSlot(slot) && *ref == Slot::Chest ? extraSocketRadius(*other, doc, slot)
                                                                   : borderRadius(*other, baseSlot(slot))) *
                       rp->scale;
  if (!(mine > 0) || !(socket > 0)) return std::nullopt;
  float fit = socket / mine;
  if (isExtraSlot(slot) && *ref == Slot::Chest && slotRegion(slot) == Region::UpperArm)
    if (const Animal *limb = lib.find(p->animal), *body = lib.find(rp->animal); limb && body)
      fit = std::min(fit, extraPairScaleLimit(*limb, baseSlot(slot), *body, rp->scale));
  return std::clamp(fit, kMinScale, kMaxScale);
}

void matchSizes(const Library& lib, const Document& before, Document& doc, Slot arrived) {
  // Each hanging part's scale over its socket scale, measured before anything is resized.
  std::vector<std::pair<Slot, float>> relative;
  for (Slot s : partsHangingFrom(doc, arrived)) {
    const PartPlacement* was = before.find(s);
    const std::optional<float> fit = socketScale(lib, before, s);
    relative.emplace_back(s, was && fit ? was->scale / *fit : 1.0f);
  }
  if (std::optional<float> fit = socketScale(lib, doc, arrived)) doc.find(arrived)->scale = *fit;
  for (const auto& [s, ratio] : relative)
    if (std::optional<float> fit = socketScale(lib, doc, s))
      doc.find(s)->scale = std::clamp(*fit * ratio, kMinScale, kMaxScale);
}

std::vector<Slot> fitUnscaledParts(const Library& lib, Document& doc, const std::vector<Slot>& unscaled) {
  std::vector<Slot> order = unscaled;
  std::stable_sort(order.begin(), order.end(), [](Slot a, Slot b) { return depth(a) < depth(b); });
  std::vector<Slot> changed;
  for (Slot s : order) {
    PartPlacement* p = doc.find(s);
    const std::optional<Slot> prox = proximalSlot(s);
    const PartPlacement* ref = prox ? doc.find(*prox) : nullptr;
    if (!p || !ref) continue;
    const std::optional<float> fit = socketScale(lib, doc, s);
    const float scale = ref->animal == p->animal ? ref->scale : fit.value_or(p->scale);
    if (scale == p->scale) continue;
    p->scale = scale;
    changed.push_back(s);
  }
  return changed;
}

}  // namespace bm
