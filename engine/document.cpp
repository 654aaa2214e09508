#include "engine/document.h"

#include <glm/gtc/matrix_transform.hpp>

namespace bm {

bool PartPlacement::operator==(const PartPlacement& o) const {
  return slot == o.slot && animal == o.animal && snap == o.snap && translate == o.translate &&
         rotateDegrees == o.rotateDegrees && scale == o.scale;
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

std::vector<DocumentProblem> checkDocument(const Library& lib, const Document& doc) {
  std::vector<DocumentProblem> out;
  bool seen[kSlotCount] = {};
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
    if (!(p.scale > 0.0f) || p.scale > 1000.0f)
      out.push_back({field + ".scale", "scale must be > 0 and at most 1000"});
  }
  for (size_t i = 0; i < doc.connections.size(); ++i) {
    const PartConnection& c = doc.connections[i];
    std::string field = "connections[" + std::to_string(i) + "]";
    std::string desc = std::string(slotName(c.out)) + " -> " + std::string(slotName(c.in));
    if (!doc.find(c.out)) out.push_back({field + ".out", desc + ": no part in slot " + std::string(slotName(c.out))});
    if (!doc.find(c.in)) out.push_back({field + ".in", desc + ": no part in slot " + std::string(slotName(c.in))});
    if (!connectionAllowed(c.out, c.in))
      out.push_back({field, desc + ": these slots do not share a joint, no rule connects them"});
    for (size_t j = 0; j < i; ++j) {
      const PartConnection& d = doc.connections[j];
      if ((d.out == c.out && d.in == c.in) || (d.out == c.in && d.in == c.out))
        out.push_back({field, desc + ": these parts are already connected by connections[" + std::to_string(j) + "]"});
    }
  }
  return out;
}

glm::vec3 partPivot(const PartAsset& part) {
  if (auto prox = proximalSlot(part.slot)) {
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
