#include "engine/import/face_labels.h"

#include <algorithm>
#include <map>

namespace bm::import {
namespace {

// The nearest slot that both `a` and `b` are, or lie beyond (the abdomen for the two thighs).
Slot commonProximal(Slot a, Slot b) {
  for (std::optional<Slot> c = a; c; c = proximalSlot(*c))
    if (inSubtree(b, *c)) return *c;
  return Slot::Chest;
}

// The slot across each edge of face f (its own slot across an open edge).
std::vector<Slot> slotsAcross(const SkinnedModel& m, const EdgeFaces& e, const std::vector<Slot>& label, std::uint32_t f) {
  std::vector<Slot> across;
  for (std::size_t i = 0; i < m.faces[f].size(); ++i) {
    const auto& fs = e.faces.at(undirected(m.faces[f][i], m.faces[f][(i + 1) % m.faces[f].size()]));
    across.push_back(fs.size() == 2 ? label[fs[0] == f ? fs[1] : fs[0]] : label[f]);
  }
  return across;
}

}  // namespace

std::vector<SlotWeights> slotWeights(const SkinnedModel& m, const JointMapping& map) {
  std::vector<SlotWeights> w(m.positions.size(), SlotWeights{});
  for (std::size_t v = 0; v < m.positions.size(); ++v)
    for (int k = 0; k < 4; ++k)
      if (const auto& s = map.slotOf[m.influenceJoints[v][k]]; s && m.influenceWeights[v][k] > 0)
        w[v][static_cast<int>(*s)] += m.influenceWeights[v][k];
  return w;
}

// Whether `s` is `top` or lies beyond it (distal of it, away from the chest).
bool inSubtree(Slot s, Slot top) {
  for (std::optional<Slot> c = s; c; c = proximalSlot(*c))
    if (*c == top) return true;
  return false;
}

// Each face's slot: from the chest, step to the neighbour beyond whose joint more than half of
// the face's weight lies, until none does.
std::vector<Slot> faceLabels(const SkinnedModel& m, const std::vector<SlotWeights>& w) {
  // The weight beyond a joint must exceed this share of a face's weight for the face to cross.
  constexpr float kCrossShare = 0.5f;
  std::vector<Slot> label(m.faces.size(), Slot::Chest);
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    SlotWeights mean{};
    for (std::uint32_t v : m.faces[f])
      for (int s = 0; s < kSlotCount; ++s) mean[s] += w[v][s] / static_cast<float>(m.faces[f].size());
    Slot at = Slot::Chest;
    for (bool moved = true; moved;) {
      moved = false;
      float best = kCrossShare;
      Slot next = at;
      for (Slot c : neighbours(at)) {
        if (proximalSlot(c) != at) continue;
        float beyond = 0;
        for (Slot s : allSlots())
          if (inSubtree(s, c)) beyond += mean[static_cast<int>(s)];
        if (beyond > best) {
          best = beyond;
          next = c;
        }
      }
      if (next != at) {
        at = next;
        moved = true;
      }
    }
    label[f] = at;
  }
  return label;
}

// Faces of a slot cut off from its main region (a stray face across a joint) go to the slot
// around them, so each slot is one region.
void keepOneRegionPerSlot(const SkinnedModel& m, const EdgeFaces& e, std::vector<Slot>& label) {
  const auto adj = faceNeighbours(m.faces.size(), e);
  // Each round folds every stray region into its surroundings; a few rounds settle any mesh.
  constexpr int kCleanupRounds = 8;
  for (int round = 0; round < kCleanupRounds; ++round) {
    std::vector<int> comp(m.faces.size(), -1);
    std::vector<std::vector<std::uint32_t>> comps;
    for (std::uint32_t f = 0; f < m.faces.size(); ++f) {
      if (comp[f] >= 0) continue;
      comps.emplace_back();
      std::vector<std::uint32_t> stack{f};
      comp[f] = static_cast<int>(comps.size() - 1);
      while (!stack.empty()) {
        const std::uint32_t g = stack.back();
        stack.pop_back();
        comps.back().push_back(g);
        for (std::uint32_t h : adj[g])
          if (comp[h] < 0 && label[h] == label[g]) {
            comp[h] = comp[f];
            stack.push_back(h);
          }
      }
    }
    std::map<Slot, std::size_t> largest;
    for (const auto& c : comps) largest[label[c[0]]] = std::max(largest[label[c[0]]], c.size());
    bool changed = false;
    for (const auto& c : comps) {
      if (c.size() == largest[label[c[0]]]) continue;
      std::map<Slot, int> around;
      for (std::uint32_t g : c)
        for (std::uint32_t h : adj[g])
          if (label[h] != label[g]) around[label[h]]++;
      if (around.empty()) continue;
      const Slot to = std::max_element(around.begin(), around.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
      for (std::uint32_t g : c) label[g] = to;
      changed = true;
    }
    if (!changed) return;
  }
}

// Faces of two slots that are not neighbours but touch (the two thighs at the crotch, where
// each face's weight leans to one leg) go to the slot both hang from, a ring at a time, until no
// two such slots touch; a few rounds part any crotch or armpit.
void partNonNeighbours(const EdgeFaces& e, std::vector<Slot>& label) {
  constexpr int kPartingRounds = 4;
  for (int round = 0; round < kPartingRounds; ++round) {
    std::vector<std::pair<std::uint32_t, Slot>> moves;
    for (const auto& [edge, fs] : e.faces) {
      if (fs.size() != 2) continue;
      const Slot a = label[fs[0]], b = label[fs[1]];
      if (a == b || areNeighbours(a, b)) continue;
      const Slot to = commonProximal(a, b);
      moves.push_back({fs[0], to});
      moves.push_back({fs[1], to});
    }
    if (moves.empty()) return;
    for (const auto& [f, to] : moves) label[f] = to;
  }
}

// A quad with every corner on a cut (one that pokes into its neighbour's region on three sides,
// or lies between it on two opposite sides) leaves the cut's vertices there nothing behind them
// to draw a transition band into: it goes to that neighbour, until no such quad is left. A cut
// along a grid's lines or a staircase keeps its course; only its one-quad notches are filled.
void fillNotches(const SkinnedModel& m, const EdgeFaces& e, std::vector<Slot>& label) {
  constexpr int kNotchRounds = 8;  // each round fills the notches the last one uncovered
  for (int round = 0; round < kNotchRounds; ++round) {
    // All of a round's notches are found before any is filled, so the result does not depend on
    // the faces' order (a symmetric model stays symmetric).
    std::vector<std::pair<std::uint32_t, Slot>> fills;
    for (std::uint32_t f = 0; f < m.faces.size(); ++f) {
      if (m.faces[f].size() != 4) continue;
      const std::vector<Slot> a = slotsAcross(m, e, label, f);
      for (Slot other : a) {
        if (other == label[f]) continue;
        const int sides = static_cast<int>(std::count(a.begin(), a.end(), other));
        const bool between = (a[0] == other && a[2] == other) || (a[1] == other && a[3] == other);
        if (sides >= 3 || between) {
          fills.push_back({f, other});
          break;
        }
      }
    }
    if (fills.empty()) return;
    for (const auto& [f, to] : fills) label[f] = to;
  }
}

// The share of a vertex's weight beyond the joint into `b` (b and every slot past it).
float beyond(const SlotWeights& w, Slot b) {
  float sum = 0;
  for (Slot s : allSlots())
    if (inSubtree(s, b)) sum += w[static_cast<int>(s)];
  return sum;
}

}  // namespace bm::import
