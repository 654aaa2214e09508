#include "engine/text.h"
#include "app/editor/model/part_commands.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "app/editor/model/display_names.h"
#include "app/editor/model/stand_command.h"
#include "engine/creature/placement.h"
#include "engine/creature/size_match.h"

namespace bm::app {
namespace {

const glm::mat4 kMirrorX = glm::scale(glm::mat4(1.0f), glm::vec3(-1, 1, 1));

void removeSlot(EditorSnapshot& s, Slot slot) {
  auto& parts = s.doc.parts;
  parts.erase(std::remove_if(parts.begin(), parts.end(), [&](const PartPlacement& p) { return p.slot == slot; }),
              parts.end());
  auto touches = [&](const PartConnection& c) { return c.out == slot || c.in == slot; };
  auto& cs = s.doc.connections;
  cs.erase(std::remove_if(cs.begin(), cs.end(), touches), cs.end());
}

// Where a new part lands with snap to socket: the placement that puts its border on its
// neighbour's.
void snapNewPart(const Library& lib, const EditorSnapshot& snap, PartPlacement& p, const CreatureState* state) {
  const PartAsset* asset = lib.part(p.animal, p.slot);
  if (!asset) return;
  std::vector<Slot> order;
  if (auto prox = proximalSlot(p.slot)) order.push_back(*prox);
  for (Slot n : neighbours(p.slot))
    if (std::find(order.begin(), order.end(), n) == order.end()) order.push_back(n);
  for (Slot n : order) {
    const PartPlacement* np = snap.doc.find(n);
    if (!np) continue;
    PartState target;
    if (const PartState* live = state ? state->part(n) : nullptr; live && live->animal == np->animal) {
      target = *live;
    } else if (const PartAsset* na = lib.part(np->animal, n)) {
      target = instantiatePart(*na, *np);
    } else {
      continue;
    }
    PartPlacement rest = p;
    rest.translate = glm::vec3(0);
    rest.rotateDegrees = glm::vec3(0);
    rest.scale = 1;
    PartState mover = instantiatePart(*asset, rest);
    glm::mat4 t = snapTransform(mover, target, p.align);
    const float scale = p.scale;  // about the pivot, the border centre: it stays on the socket
    p = composePlacement(rest, partPivot(*asset, p.slot), t);
    p.scale = scale;
    return;
  }
}

// A part of the back pair (app/editor/model/extra_pair.h) chosen in its own selector: it snaps,
// the upper arm hangs from the chest's back, and it is connected to the pair's parts beside it
// that are there, so that it lands on its socket as the back pair's command puts it.
void addExtraPart(EditorSnapshot& next, PartPlacement p) {
  p.snap = true;
  if (isAttachedRoot(p.slot))
    p.attach = LimbAttachment{Slot::Chest, p.slot == Slot::Chest2 ? AttachSite::Front : AttachSite::Back};
  next.doc.parts.push_back(p);
  if (const std::optional<Slot> in = proximalSlot(p.slot); in && next.doc.find(*in))
    next.doc.connections.push_back({p.slot, *in});
  for (Slot n : neighbours(p.slot))
    if (proximalSlot(n) == p.slot && next.doc.find(n))
      next.doc.connections.push_back(n == Slot::Head2 ? PartConnection{p.slot, n} : PartConnection{n, p.slot});
}

// Not moved or turned since it was chosen (its scale is size matching's, see fitArrival).
bool atRest(const PartPlacement& p) { return p.translate == glm::vec3(0) && p.rotateDegrees == glm::vec3(0); }

// A part chosen before the part it hangs from had nowhere to snap and sits where its own animal
// has it (often inside another part). When that proximal part arrives, such a part, untouched
// (at rest) and unconnected, snaps onto it, and so on outwards.
void resnapWaitingParts(const Library& lib, EditorSnapshot& snap, Slot arrived) {
  for (Slot n : neighbours(arrived)) {
    if (proximalSlot(n) != arrived) continue;
    PartPlacement* p = snap.doc.find(n);
    if (!p || !atRest(*p)) continue;
    bool connected = std::any_of(snap.doc.connections.begin(), snap.doc.connections.end(),
                                 [&](const PartConnection& c) { return c.out == n || c.in == n; });
    if (connected) continue;
    PartPlacement moved = *p;
    snapNewPart(lib, snap, moved, nullptr);
    *p = moved;
    resnapWaitingParts(lib, snap, n);
  }
}

// A part the artist left on its socket, give or take a nudge: its border centre within this
// fraction of the socket's radius from the socket's centre.
constexpr float kSeatedOfRadius = 0.1f;

bool seated(const CreatureState& placed, Slot s) {
  const std::optional<Slot> prox = proximalSlot(s);
  const PartState* part = placed.part(s);
  const PartState* socket = prox ? placed.part(*prox) : nullptr;
  if (!part || !socket) return false;
  const Border* mb = part->findBorder(*prox);
  const Border* sb = socket->findBorder(s);
  if (!mb || !sb) return false;
  const BorderFrame m = borderFrame(part->skin, mb->loop), t = borderFrame(socket->skin, sb->loop);
  return m.valid && t.valid && glm::length(m.centre - t.centre) <= kSeatedOfRadius * t.radius;
}

// After size matching moved sockets (or another animal's part took a slot): each part of `slots`
// (nearest the chest first) that sat on its socket in `before` and does not snap by itself is put
// back on it, keeping its new scale.
void keepSeated(const Library& lib, const Document& before, EditorSnapshot& next, const std::vector<Slot>& slots) {
  CreatureState was;
  placeParts(lib, before, was);
  for (Slot s : slots) {
    PartPlacement* p = next.doc.find(s);
    if (!p || p->snap || !seated(was, s)) continue;
    PartPlacement q = *p;
    snapNewPart(lib, next, q, nullptr);
    *p = q;
  }
}

// What a part's arrival in `slot` resizes (with size matching on) and re-seats: the part, and the
// parts hanging from it.
void fitArrival(const EditorModel& m, EditorSnapshot& next, Slot slot, bool swapped) {
  const Library& lib = *m.library;
  const Document& before = m.current.doc;
  if (m.matchSizes) matchSizes(lib, before, next.doc, slot);
  std::vector<Slot> moved;
  if (swapped) moved.push_back(slot);
  for (Slot s : partsHangingFrom(next.doc, slot)) moved.push_back(s);
  keepSeated(lib, before, next, moved);
}

// A part sized within this of its own scale is not worth a word in the status line (the note
// prints two decimals).
constexpr float kUnremarkableScale = 0.005f;

// ", sized 1.65x to fit the Neck" when the part arrived at another scale than its own.
std::string sizeNote(const Document& doc, Slot slot) {
  const PartPlacement* p = doc.find(slot);
  const std::optional<Slot> ref = sizeReference(doc, slot);
  if (!p || !ref || std::abs(p->scale - 1.0f) < kUnremarkableScale) return "";
  char x[32];
  std::snprintf(x, sizeof x, "%.2fx", double(p->scale));
  return std::string(", sized ") + x + " to fit the " + slotDisplayName(*ref);
}

}  // namespace

glm::vec3 eulerDegreesXYZ(const glm::mat3& m) {
  // m = Rz(c) Ry(b) Rx(a); glm is column-major, m[col][row].
  float sb = std::clamp(-m[0][2], -1.0f, 1.0f);
  float a, b = std::asin(sb), c;
  if (std::abs(sb) < 0.99999f) {
    a = std::atan2(m[1][2], m[2][2]);
    c = std::atan2(m[0][1], m[0][0]);
  } else {  // gimbal lock: put everything in Z
    a = 0;
    c = std::atan2(-m[1][0], m[1][1]);
  }
  return glm::degrees(glm::vec3(a, b, c));
}

PartPlacement composePlacement(const PartPlacement& p, const glm::vec3& q, const glm::mat4& delta) {
  glm::mat4 u = placementMatrix(p, q);
  glm::mat4 w = delta * u;
  glm::mat3 lin(w);
  float s = std::cbrt(glm::determinant(lin));
  PartPlacement out = p;
  if (!(s > 0) || !std::isfinite(s)) return p;  // reflections and degenerate scales are refused
  out.scale = s;
  out.rotateDegrees = eulerDegreesXYZ(lin / s);
  out.translate = glm::vec3(w * glm::vec4(q, 1.0f)) - q;
  return out;
}

PartPlacement mirroredPlacement(const PartPlacement& p) {
  PartPlacement out = p;
  out.slot = mirrorSlot(p.slot);
  out.translate.x = -p.translate.x;
  out.rotateDegrees.y = -p.rotateDegrees.y;
  out.rotateDegrees.z = -p.rotateDegrees.z;
  return out;
}

glm::vec3 preUserPivot(const Library& lib, const EditorSnapshot& snap, Slot slot, const CreatureState* state) {
  const PartPlacement* p = snap.doc.find(slot);
  if (!p) return glm::vec3(0);
  if (const PartState* ps = state ? state->part(slot) : nullptr; ps && ps->animal == p->animal && p->snap)
    return ps->pivot - p->translate;
  const PartAsset* a = lib.part(p->animal, slot);
  return a ? partPivot(*a, slot) : glm::vec3(0);
}

CommandResult setPart(EditorModel& m, Slot slot, const std::string& animal, const CreatureState* state) {
  if (!m.library) return {false, "no animal library is loaded"};
  std::vector<Slot> slots{slot};
  if (m.mirror && mirrorSlot(slot) != slot) slots.push_back(mirrorSlot(slot));
  EditorSnapshot next = m.current;
  std::string label = slotDisplayName(slot) + ": " + (animal.empty() ? "None" : animalDisplayName(m.library, animal));
  std::vector<std::pair<Slot, bool>> arrived;  // and whether it replaced another animal's part
  for (Slot s : slots) {
    if (animal.empty()) {
      removeSlot(next, s);
      continue;
    }
    // The chest's neck border is the second trunk's socket (app/editor/model/second_trunk.h).
    if (s == Slot::Neck && next.doc.find(Slot::Chest2))
      return {false, "the chest's front carries the second trunk: set Front trunk (centaur) to None for a Neck"};
    if (s == Slot::Chest2 && next.doc.find(Slot::Neck))
      return {false, "the second chest stands where the Neck is: choose it in Front trunk (centaur), which removes the neck"};
    if (!m.library->part(animal, s)) {
      const Animal* a = m.library->find(animal);
      return {false, a ? "the " + a->info.name + " has no " + slotDisplayName(s)
                       : "no animal '" + animal + "' in the library"};
    }
    const SnapAlign align = m.keepPosture ? SnapAlign::Posture : SnapAlign::Socket;
    if (PartPlacement* p = next.doc.find(s)) {
      if (p->animal == animal) continue;
      arrived.emplace_back(s, true);
      p->animal = animal;  // placement kept (thesis 4.6), then resized to its socket
      p->align = align;
      continue;
    }
    arrived.emplace_back(s, false);
    PartPlacement p;
    p.slot = s;
    p.animal = animal;
    p.align = align;
    // The mirror side of a part already placed takes its reflection; otherwise snap.
    const PartPlacement* other = next.doc.find(mirrorSlot(s));
    if (isExtraSlot(s)) {
      addExtraPart(next, p);  // snaps once connected: the socket is cut when the chest is placed
      continue;
    }
    if (mirrorSlot(s) != s && other && std::find(slots.begin(), slots.end(), mirrorSlot(s)) != slots.end()) {
      PartPlacement mp = mirroredPlacement(*other);
      p.translate = mp.translate;
      p.rotateDegrees = mp.rotateDegrees;
      p.scale = mp.scale;
    } else if (m.snapToSocket) {
      snapNewPart(*m.library, next, p, state);
    }
    next.doc.parts.push_back(p);
  }
  for (const auto& [s, swapped] : arrived) {
    fitArrival(m, next, s, swapped);
    if (m.snapToSocket) resnapWaitingParts(*m.library, next, s);
  }
  if (m.autoStand && !arrived.empty()) keepStanding(*m.library, m.current.doc, next);
  const std::string sized = arrived.empty() ? "" : sizeNote(next.doc, arrived.front().first);
  if (!commit(m, std::move(next), label)) return {true, ""};
  return {true, label + sized};
}

CommandResult setPlacementValues(EditorModel& m, Slot slot, const glm::vec3& translate,
                                 const glm::vec3& rotateDegrees, float scale) {
  if (!(scale > 0) || scale > 1000) return {false, "scale must be in (0, 1000]"};
  EditorSnapshot next = m.current;
  PartPlacement* p = next.doc.find(slot);
  if (!p) return {false, slotDisplayName(slot) + " has no part"};
  p->translate = translate;
  p->rotateDegrees = rotateDegrees;
  p->scale = scale;
  if (m.mirror && mirrorSlot(slot) != slot)
    if (PartPlacement* q = next.doc.find(mirrorSlot(slot))) {
      PartPlacement mp = mirroredPlacement(*p);
      q->translate = mp.translate;
      q->rotateDegrees = mp.rotateDegrees;
      q->scale = mp.scale;
    }
  commit(m, std::move(next), "transform " + partDisplayName(m.library, m.current.doc, slot));
  return {true, ""};
}

EditorSnapshot proportionedSnapshot(const EditorSnapshot& base, Slot slot, float length, float thickness, bool mirror) {
  EditorSnapshot next = base;
  for (Slot s : {slot, mirror ? mirrorSlot(slot) : slot})
    if (PartPlacement* p = next.doc.find(s)) {
      p->length = length;
      p->thickness = thickness;
    }
  return next;
}

CommandResult setProportions(EditorModel& m, Slot slot, float length, float thickness) {
  if (!takesProportions(slot)) return {false, slotDisplayName(slot) + ": the skull never deforms; scale it instead"};
  for (float v : {length, thickness})
    if (!(v >= kMinProportion && v <= kMaxProportion))
      return {false, "length and thickness must be from " + formatG(kMinProportion) + " to " + formatG(kMaxProportion)};
  const PartPlacement* p = m.current.doc.find(slot);
  if (!p) return {false, slotDisplayName(slot) + " has no part"};
  if (p->length == length && p->thickness == thickness) return {true, ""};
  EditorSnapshot next = proportionedSnapshot(m.current, slot, length, thickness, m.mirror);
  const std::string name = partDisplayName(m.library, m.current.doc, slot);
  commit(m, std::move(next), "proportions of " + name);
  return {true, name + ": length x" + formatFixed(length, 2) + ", thickness x" + formatFixed(thickness, 2) +
                    (m.mirror && mirrorSlot(slot) != slot ? " (both sides)" : "")};
}

namespace {

// Where `part` meets `socket` in `state`: the socket's border centre; `fallback` (the part's
// snapped pivot, the same point when it snaps onto the part it hangs from) without a state.
glm::vec3 socketCentre(const CreatureState* state, Slot socket, Slot part, const glm::vec3& fallback) {
  const PartState* t = state ? state->part(socket) : nullptr;
  const Border* b = t ? t->findBorder(part) : nullptr;
  const BorderFrame f = b ? borderFrame(t->skin, b->loop) : BorderFrame{};
  return f.valid ? f.centre : fallback;
}

// How a snapped part is carried when its socket's part moves by `socketDelta`: the snap is
// rigid, so it follows the socket's centre `c` and turn, but not its scale.
glm::mat4 carriedBy(const glm::mat4& socketDelta, const glm::vec3& c) {
  const glm::mat3 lin(socketDelta);
  const glm::mat3 r = lin / std::cbrt(glm::determinant(lin));
  glm::mat4 out(r);
  out[3] = glm::vec4(glm::vec3(socketDelta * glm::vec4(c, 1.0f)) - r * c, 1.0f);
  return out;
}

}  // namespace

PartPlacement followPlacement(const PartPlacement& p, const glm::vec3& q, const glm::mat4& delta,
                              const glm::mat4& socketDelta) {
  const glm::mat4 w = delta * placementMatrix(p, q) * glm::inverse(socketDelta);
  const glm::mat3 lin(w);
  const float s = std::cbrt(glm::determinant(lin));
  if (!(s > 0) || !std::isfinite(s)) return p;
  PartPlacement out = p;
  const glm::vec3 pivot = glm::vec3(socketDelta * glm::vec4(q, 1.0f));  // the snapped pivot, moved
  out.scale = s;
  out.rotateDegrees = eulerDegreesXYZ(lin / s);
  out.translate = glm::vec3(w * glm::vec4(pivot, 1.0f)) - pivot;
  return out;
}

EditorSnapshot transformedSnapshot(const EditorSnapshot& base, const Library& lib, const std::vector<Slot>& slots,
                                   const glm::mat4& delta, bool mirror, const CreatureState* state) {
  // Each moved slot's motion: `delta`, or its reflection for the mirror side of a sided slot.
  std::array<std::optional<glm::mat4>, kPartSlotCount> motion;
  for (Slot s : slots) motion[static_cast<int>(s)] = delta;
  if (mirror)
    for (Slot s : slots)
      if (Slot m = mirrorSlot(s); m != s && !motion[static_cast<int>(m)])
        motion[static_cast<int>(m)] = kMirrorX * delta * kMirrorX;
  EditorSnapshot next = base;
  for (Slot s : allPartSlots()) {
    const std::optional<glm::mat4>& d = motion[static_cast<int>(s)];
    PartPlacement* p = next.doc.find(s);
    if (!d || !p) continue;
    const glm::vec3 q = preUserPivot(lib, base, s, state);
    // A snapping part is carried by its socket: when that moves too, only the difference is its own.
    const std::optional<Slot> socket = p->snap ? snapTarget(lib, base.doc, s) : std::nullopt;
    const std::optional<glm::mat4>& moves = socket ? motion[static_cast<int>(*socket)] : std::nullopt;
    *p = moves ? followPlacement(*p, q, *d, carriedBy(*moves, socketCentre(state, *socket, s, q)))
               : composePlacement(*p, q, *d);
  }
  return next;
}

}  // namespace bm::app
