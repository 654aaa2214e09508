#include "engine/text.h"
#include "engine/document.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace bm {

bool PartPlacement::operator==(const PartPlacement& o) const {
  return slot == o.slot && animal == o.animal && snap == o.snap && align == o.align && translate == o.translate &&
         rotateDegrees == o.rotateDegrees && scale == o.scale && length == o.length &&
         thickness == o.thickness && attach == o.attach;
}

bool takesProportions(Slot s) { return slotRegion(s) != Region::Head; }

std::string_view attachSiteName(AttachSite s) {
  switch (s) {
    case AttachSite::Back: return "back";
    case AttachSite::Front: return "front";
  }
  return "";
}

std::optional<AttachSite> attachSiteFromName(std::string_view name) {
  if (name == "back") return AttachSite::Back;
  if (name == "front") return AttachSite::Front;
  return std::nullopt;
}

bool Document::hasExtraParts() const {
  for (const PartPlacement& p : parts)
    if (isExtraSlot(p.slot)) return true;
  return false;
}

bool Document::namesExtraSlots() const {
  if (hasExtraParts()) return true;
  for (const PartConnection& c : connections)
    if (isExtraSlot(c.out) || isExtraSlot(c.in)) return true;
  return false;
}

const PartPlacement* Document::find(Slot s) const {
  for (const PartPlacement& p : parts)
    if (p.slot == s) return &p;
  return nullptr;
}

PartPlacement* Document::find(Slot s) {
  for (PartPlacement& p : parts)
    if (p.slot == s) return &p;
  return nullptr;
}

namespace {

std::string number(float v) { return formatG(v); }

// Every axis finite and within `limit`; one problem naming the first axis that is not.
void checkAxes(const glm::vec3& v, float limit, const std::string& field, const char* unit,
               std::vector<DocumentProblem>& out) {
  for (int k = 0; k < 3; ++k)
    if (!(std::fabs(v[k]) <= limit)) {
      out.push_back({field + "[" + std::to_string(k) + "]",
                     number(v[k]) + " " + unit + "; expected at most " + number(limit) + " either way"});
      return;
    }
}

void checkPlacement(const PartPlacement& p, const std::string& field, std::vector<DocumentProblem>& out) {
  checkAxes(p.translate, kMaxTranslateMetres, field + ".translate", "m", out);
  checkAxes(p.rotateDegrees, kMaxRotateDegrees, field + ".rotate", "degrees", out);
  if (!(p.scale >= kMinScale && p.scale <= kMaxScale))
    out.push_back({field + ".scale", "scale " + number(p.scale) + "; expected " + number(kMinScale) + " to " +
                                         number(kMaxScale)});
  for (const auto& [v, name] : {std::pair{p.length, "length"}, std::pair{p.thickness, "thickness"}}) {
    if (!(v >= kMinProportion && v <= kMaxProportion))
      out.push_back({field + "." + name, std::string(name) + " " + number(v) + "; expected " +
                                             number(kMinProportion) + " to " + number(kMaxProportion)});
    else if (v != 1.0f && !takesProportions(p.slot))
      out.push_back({field + "." + name, std::string(name) + " " + number(v) + " on the " +
                                             std::string(slotName(p.slot)) +
                                             ": the skull never deforms (thesis 3.2.3.4); scale the head instead"});
  }
}

void checkHold(const UnlinkHold& h, const std::string& field, std::vector<DocumentProblem>& out) {
  for (const auto& [m, name] : {std::pair{&h.outPlacement, "out"}, std::pair{&h.inPlacement, "in"}})
    for (int i = 0; i < 16; ++i)
      if (!(std::fabs((*m)[i / 4][i % 4]) <= kMaxHoldEntry)) {
        out.push_back({field + ".hold." + name + "[" + std::to_string(i) + "]",
                       number((*m)[i / 4][i % 4]) + "; expected at most " + number(kMaxHoldEntry) + " either way"});
        return;
      }
}

// The extra pair's upper arms and the second chest say where they hang; no other part does.
void checkAttachment(const Document& doc, const PartPlacement& p, const std::string& field,
                     std::vector<DocumentProblem>& out) {
  const bool root = isAttachedRoot(p.slot);
  if (root && !p.attach)
    out.push_back({field + ".attach", std::string(slotName(p.slot)) +
                                          " hangs on a socket of the Chest: it needs attach (where it hangs)"});
  if (!root && p.attach)
    out.push_back({field + ".attach", "only an extra limb's upper arm (LtUpperArm#2, RtUpperArm#2) and a second "
                                      "trunk's chest (Chest#2) have attach"});
  if (!p.attach) return;
  if (p.attach->to != Slot::Chest)
    out.push_back({field + ".attach.to", std::string(slotName(p.attach->to)) + "; an attached part hangs from the Chest"});
  const AttachSite want = p.slot == Slot::Chest2 ? AttachSite::Front : AttachSite::Back;
  if (root && p.attach->site != want)
    out.push_back({field + ".attach.site", std::string(attachSiteName(p.attach->site)) + "; " +
                                               std::string(slotName(p.slot)) + " hangs on the Chest's " +
                                               std::string(attachSiteName(want))});
  if (p.slot == Slot::Chest2 && doc.find(Slot::Neck))
    out.push_back({field + ".slot", "Chest#2 stands where the Chest's neck leaves it: the Neck slot must be empty "
                                    "(a second trunk's neck is Neck#2)"});
}

}  // namespace

std::vector<DocumentProblem> checkDocument(const Library& lib, const Document& doc) {
  std::vector<DocumentProblem> out;
  bool seen[kPartSlotCount] = {};
  for (size_t i = 0; i < doc.parts.size(); ++i) {
    const PartPlacement& p = doc.parts[i];
    std::string field = "parts[" + std::to_string(i) + "]";
    int si = static_cast<int>(p.slot);
    if (seen[si])
      out.push_back({field + ".slot", "slot " + std::string(slotName(p.slot)) + " appears twice"});
    seen[si] = true;
    const Animal* a = lib.find(p.animal);
    if (!a) {
      out.push_back({field + ".animal", "unknown animal '" + p.animal + "'"});
    } else if (!a->part(p.slot)) {
      out.push_back({field + ".animal", "animal '" + p.animal + "' has no " +
                                            std::string(slotName(p.slot)) + " part"});
    }
    checkPlacement(p, field, out);
    checkAttachment(doc, p, field, out);
  }
  // The first connection of each unordered pair of slots, so a repeat is found in O(1).
  int firstOfPair[kPartSlotCount][kPartSlotCount];
  for (auto& row : firstOfPair)
    for (int& v : row) v = -1;
  for (size_t i = 0; i < doc.connections.size(); ++i) {
    const PartConnection& c = doc.connections[i];
    std::string field = "connections[" + std::to_string(i) + "]";
    std::string desc = std::string(slotName(c.out)) + " -> " + std::string(slotName(c.in));
    if (!doc.find(c.out)) out.push_back({field + ".out", desc + ": no part in slot " + std::string(slotName(c.out))});
    if (!doc.find(c.in)) out.push_back({field + ".in", desc + ": no part in slot " + std::string(slotName(c.in))});
    if (!connectionAllowed(c.out, c.in))
      out.push_back({field, desc + ": these slots do not share a joint, no rule connects them"});
    else if (c.out == Slot::Chest && isExtraSlot(c.in))
      out.push_back({field, desc + ": an extra limb connects to the chest, not the chest to it (out " +
                                std::string(slotName(c.in)) + ", in Chest)"});
    int a = std::min(static_cast<int>(c.out), static_cast<int>(c.in));
    int b = std::max(static_cast<int>(c.out), static_cast<int>(c.in));
    if (firstOfPair[a][b] >= 0)
      out.push_back({field, desc + ": these parts are already connected by connections[" +
                                std::to_string(firstOfPair[a][b]) + "]"});
    else
      firstOfPair[a][b] = static_cast<int>(i);
    if (c.hold) checkHold(*c.hold, field, out);
  }
  if (out.size() > kMaxDocumentProblems) {
    size_t more = out.size() - kMaxDocumentProblems;
    std::string from = out[kMaxDocumentProblems].field;
    out.resize(kMaxDocumentProblems);
    out.push_back({from, "and " + std::to_string(more) + " more problem(s) from here on, not listed"});
  }
  return out;
}

glm::vec3 partPivot(const PartAsset& part) {
  if (auto prox = proximalSlot(part.slot)) {  // an asset is of one of the 17 slots
    if (const Border* b = part.findBorder(*prox); b && !b->loop.empty()) {
      glm::vec3 sum(0);
      for (std::uint32_t v : b->loop) sum += part.skin.positions[v];
      return sum / static_cast<float>(b->loop.size());
    }
  }
  glm::vec3 sum(0);
  if (part.skin.positions.empty()) return sum;
  for (const glm::vec3& p : part.skin.positions) sum += p;
  return sum / static_cast<float>(part.skin.positions.size());
}

glm::vec3 partPivot(const PartAsset& part, Slot slot) {
  if (slot != Slot::Chest2) return partPivot(part);
  // The second chest stands on its abdomen border: scaled about it, it stays on its socket.
  if (const Border* b = part.findBorder(Slot::Abdomen); b && !b->loop.empty()) {
    glm::vec3 sum(0);
    for (std::uint32_t v : b->loop) sum += part.skin.positions[v];
    return sum / static_cast<float>(b->loop.size());
  }
  return partPivot(part);
}

glm::mat4 placementMatrix(const PartPlacement& p, const glm::vec3& pivot) {
  glm::mat4 m(1.0f);
  m = glm::translate(m, pivot + p.translate);
  m = glm::rotate(m, glm::radians(p.rotateDegrees.z), glm::vec3(0, 0, 1));
  m = glm::rotate(m, glm::radians(p.rotateDegrees.y), glm::vec3(0, 1, 0));
  m = glm::rotate(m, glm::radians(p.rotateDegrees.x), glm::vec3(1, 0, 0));
  m = glm::scale(m, glm::vec3(p.scale));
  m = glm::translate(m, -pivot);
  return m;
}

}  // namespace bm
