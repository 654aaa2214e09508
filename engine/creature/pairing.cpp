#include "engine/creature/pairing.h"

#include <algorithm>
#include <array>

namespace bm {
namespace {

// Linked either way; an unlinked connection may be made again (it is then linked anew).
bool connectedEitherWay(const Document& doc, Slot a, Slot b) {
  for (const PartConnection& c : doc.connections)
    if (!c.unlinked && ((c.out == a && c.in == b) || (c.out == b && c.in == a))) return true;
  return false;
}

std::string groupText(const std::vector<Slot>& g) {
  std::string s;
  for (Slot x : g) s += (s.empty() ? "" : ", ") + std::string(slotName(x));
  return s.empty() ? "(nothing)" : s;
}

}  // namespace

PairingResult findPairing(const Document& doc, const std::vector<Slot>& first,
                          const std::vector<Slot>& second) {
  PairingResult r;
  if (first.empty() || second.empty()) {
    r.message = "select two parts: the first connects to the second";
    return r;
  }
  for (Slot a : first)
    if (std::find(second.begin(), second.end(), a) != second.end()) {
      r.message = std::string(slotName(a)) + " is in both selected groups: they are already connected";
      return r;
    }
  std::vector<PartConnection> valid;
  bool neighboursButConnected = false;
  for (Slot a : first) {
    if (!doc.find(a)) continue;
    for (Slot b : second) {
      if (!doc.find(b) || !connectionAllowed(a, b)) continue;
      if (connectedEitherWay(doc, a, b)) {
        neighboursButConnected = true;
        continue;
      }
      // An extra limb always connects to the chest (its rules move the limb, not the trunk).
      if (a == Slot::Chest && isExtraSlot(b)) valid.push_back({b, a});
      else valid.push_back({a, b});
    }
  }
  r.candidates = static_cast<int>(valid.size());
  if (valid.empty()) {
    r.message = "no valid connection between " + groupText(first) + " and " + groupText(second) +
                (neighboursButConnected ? ": the neighbouring parts are already connected"
                                        : ": no part of the first group borders a part of the second");
    return r;
  }
  auto rank = [](const PartConnection& c) {
    bool proximal = proximalSlot(c.out) == c.in;
    return std::array<int, 3>{proximal ? 0 : 1, static_cast<int>(c.out), static_cast<int>(c.in)};
  };
  r.connection = *std::min_element(valid.begin(), valid.end(),
                                   [&](const auto& x, const auto& y) { return rank(x) < rank(y); });
  if (valid.size() > 1)
    r.message = std::to_string(valid.size()) + " possible connections; chose " +
                std::string(slotName(r.connection->out)) + " to " + std::string(slotName(r.connection->in));
  return r;
}

std::vector<Slot> connectedGroup(const Document& doc, Slot s) {
  std::array<bool, kPartSlotCount> in{};
  in[static_cast<int>(s)] = true;
  for (bool grew = true; grew;) {
    grew = false;
    for (const PartConnection& c : doc.connections) {
      if (c.unlinked) continue;
      bool a = in[static_cast<int>(c.out)], b = in[static_cast<int>(c.in)];
      if (a != b) {
        in[static_cast<int>(c.out)] = in[static_cast<int>(c.in)] = true;
        grew = true;
      }
    }
  }
  std::vector<Slot> out;
  for (int i = 0; i < kPartSlotCount; ++i)
    if (in[i]) out.push_back(static_cast<Slot>(i));
  return out;
}

}  // namespace bm
