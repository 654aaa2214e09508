#include "engine/skin/creature_surface.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "engine/quad/quad_kit.h"

namespace bm {
namespace {

// An unlinked connection's parts move freely: its seam is welded only while they still meet
// (every pair within this distance, metres: float noise after a hold's round trip is ~1e-7).
constexpr float kUnlinkedSeamTolerance = 1e-5f;

bool seamMeets(const CreatureState& state, const ConnectionStats& c) {
  const PartState* out = state.part(c.connection.out);
  const PartState* in = state.part(c.connection.in);
  for (const auto& pr : c.made.seamPairs)
    if (pr[0] >= out->skin.positions.size() || pr[1] >= in->skin.positions.size() ||
        glm::length(out->skin.positions[pr[0]] - in->skin.positions[pr[1]]) > kUnlinkedSeamTolerance)
      return false;
  return true;
}

}  // namespace

CreatureSurfaceInput creatureSurfaceInput(const CreatureState& state) {
  CreatureSurfaceInput in;
  for (Slot s : allPartSlots())
    if (const PartState* p = state.part(s)) {
      in.slots.push_back(s);
      in.parts.push_back({std::string(slotName(s)), &p->skin});
    }
  auto index = [&](Slot s) -> int {
    auto it = std::find(in.slots.begin(), in.slots.end(), s);
    return it == in.slots.end() ? -1 : int(it - in.slots.begin());
  };
  for (const ConnectionStats& c : state.connections) {
    int a = index(c.connection.out), b = index(c.connection.in);
    if (a < 0 || b < 0) continue;
    if (c.connection.unlinked && !seamMeets(state, c)) continue;  // unlinked and moved apart
    for (const auto& pr : c.made.seamPairs)
      in.welds.push_back({std::uint32_t(a), pr[0], std::uint32_t(b), pr[1]});
  }
  return in;
}

namespace {

// Closes, with a flat quad grid, every border of a part whose neighbouring slot holds no part,
// and puts the cap's quads at the end of that part's group (the groups stay contiguous).
void capMissingNeighbours(const CreatureState& state, const CreatureSurfaceInput& in, MergedSurface& m) {
  std::vector<std::vector<std::array<std::uint32_t, 4>>> caps(in.slots.size());
  for (std::size_t i = 0; i < in.slots.size(); ++i)
    for (const Border& b : state.part(in.slots[i])->borders) {
      if (state.part(b.neighbour) || b.loop.size() < 4 || b.loop.size() % 4 != 0) continue;
      quad::VertexLoop loop;
      for (std::uint32_t v : b.loop) loop.push_back(m.vertexOf[i][v]);
      const std::size_t before = m.mesh.quads.size();
      quad::CapOptions opt;
      opt.height = 0.0f;
      quad::addCap(m.mesh, loop, opt);
      caps[i].insert(caps[i].end(), m.mesh.quads.begin() + long(before), m.mesh.quads.end());
      m.mesh.quads.resize(before);
    }
  std::vector<std::array<std::uint32_t, 4>> quads;
  quads.reserve(m.mesh.quads.size());
  for (std::size_t i = 0; i < m.groups.size(); ++i) {
    MergedGroup& g = m.groups[i];
    const auto first = m.mesh.quads.begin() + long(g.firstQuad);
    g.firstQuad = static_cast<std::uint32_t>(quads.size());
    quads.insert(quads.end(), first, first + long(g.quadCount));
    quads.insert(quads.end(), caps[i].begin(), caps[i].end());
    g.quadCount = static_cast<std::uint32_t>(quads.size()) - g.firstQuad;
  }
  m.mesh.quads = std::move(quads);
  ++m.mesh.version;
}

}  // namespace

MergedSurface mergeCreature(const CreatureState& state) {
  CreatureSurfaceInput in = creatureSurfaceInput(state);
  MergedSurface m = mergeParts(in.parts, in.welds);
  if (m.ok()) capMissingNeighbours(state, in, m);
  return m;
}

MergedSurface mergeAnimal(const Animal& animal, float tolerance) {
  std::vector<const PartAsset*> parts;
  std::vector<MergeInput> inputs;
  for (Slot s : allSlots())
    if (const PartAsset* p = animal.part(s)) {
      parts.push_back(p);
      inputs.push_back({std::string(slotName(s)), &p->skin});
    }
  std::vector<Weld> welds;
  for (std::uint32_t a = 0; a < parts.size(); ++a)
    for (std::uint32_t b = a + 1; b < parts.size(); ++b) {
      const Border* ab = parts[a]->findBorder(parts[b]->slot);
      const Border* ba = parts[b]->findBorder(parts[a]->slot);
      if (!ab || !ba) continue;
      for (std::uint32_t va : ab->loop) {
        const glm::vec3& p = parts[a]->skin.positions[va];
        for (std::uint32_t vb : ba->loop)
          if (glm::length(parts[b]->skin.positions[vb] - p) <= tolerance) {
            welds.push_back({a, va, b, vb});
            break;
          }
      }
    }
  return mergeParts(inputs, welds);
}

}  // namespace bm
