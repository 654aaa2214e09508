#include "engine/rules/spine_length.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <glm/geometric.hpp>

#include "engine/bone_names.h"
#include "engine/rules/vertebra_curve.h"

namespace bm {
namespace {

bool inSeries(BoneBase b) {
  return b == BoneBase::Cervical || b == BoneBase::Thoracic || b == BoneBase::Lumbar || b == BoneBase::Caudal;
}

// The point at arc length `s` along a polyline.
glm::vec3 pointAt(const std::vector<glm::vec3>& line, float s) {
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const float l = glm::length(line[i + 1] - line[i]);
    if (s <= l || i + 2 == line.size()) return l > 0 ? line[i] + (line[i + 1] - line[i]) * std::min(1.0f, s / l) : line[i];
    s -= l;
  }
  return line.front();
}

float arcLength(const std::vector<glm::vec3>& line) {
  float s = 0;
  for (size_t i = 0; i + 1 < line.size(); ++i) s += glm::length(line[i + 1] - line[i]);
  return s;
}

// The ribs of a thoracic (LtRib05 and RtRib05 for Thoracic05), by bone id.
std::vector<std::uint32_t> ribsOf(const PartState& part, const std::string& vertebra) {
  std::vector<std::uint32_t> ids;
  auto v = parseBoneName(vertebra);
  if (!v || v->base != BoneBase::Thoracic) return ids;
  for (const BoneState& b : part.bones)
    if (auto n = parseBoneName(b.name); n && n->base == BoneBase::Rib && n->index == v->index) ids.push_back(b.id);
  return ids;
}

BoneState* byId(PartState& part, std::uint32_t id) {
  for (BoneState& b : part.bones)
    if (b.id == id) return &b;
  return nullptr;
}

// One place of the new chain: the original vertebra it is, or copies of.
struct Slotting {
  size_t original = 0;
  bool copy = false;
};

// Which original fills each place of the new chain, from the fixed end: the first and last stay
// the ends, original i goes near place i * (places - 1) / (n - 1), and the places between two
// originals take copies of the first of them. Shorter, an original whose place an earlier one took
// goes, unless it carries ribs (then it stays, and the chain is that much longer).
std::vector<Slotting> slotting(size_t n, float factor, const std::vector<bool>& keep) {
  const long last = std::max(1L, std::lround(float(n - 1) * factor));
  std::vector<Slotting> out;
  long previous = -1;
  for (size_t i = 0; i < n; ++i) {
    long place = std::lround(double(i) * double(last) / double(n - 1));
    if (i > 0 && i + 1 < n && place <= previous && !keep[i]) continue;
    place = std::max(place, previous + 1);
    while (long(out.size()) < place) out.push_back({out.back().original, true});
    out.push_back({i, false});
    previous = place;
  }
  return out;
}

}  // namespace

std::vector<std::string> mainSeries(const PartState& part, const glm::vec3& fixedEnd) {
  std::map<BoneBase, std::vector<std::pair<int, std::string>>> series;
  for (const BoneState& b : part.bones)
    if (auto n = parseBoneName(b.name); n && inSeries(n->base) && n->index >= 0 && b.hasJoint("mid"))
      series[n->base].push_back({n->index, b.name});
  std::vector<std::pair<int, std::string>> best;
  for (auto& [base, list] : series)
    if (list.size() > best.size()) best = list;
  std::sort(best.begin(), best.end());
  std::vector<std::string> out;
  for (auto& e : best) out.push_back(e.second);
  if (out.size() >= 2 && glm::length(vertebraPoint(*part.findBone(out.back())) - fixedEnd) <
                             glm::length(vertebraPoint(*part.findBone(out.front())) - fixedEnd))
    std::reverse(out.begin(), out.end());
  return out;
}

namespace {

// Every vertebra of the new chain and its ribs, moved (or copied) onto its place on the scaled
// curve `line`, then named in spine order. `ascending`: indices grow from the fixed end.
void placeChain(PartState& part, const std::vector<BoneState>& before, const std::vector<std::uint32_t>& chainIds,
                const std::vector<glm::vec3>& mids, const std::vector<Slotting>& slots,
                const std::vector<glm::vec3>& line, bool ascending, SpineLengthResult& r) {
  std::uint32_t nextId = 0;
  for (const BoneState& b : part.bones) nextId = std::max(nextId, b.id + 1);
  const auto was = [&](std::uint32_t id) { return *std::find_if(before.begin(), before.end(), [&](const BoneState& b) { return b.id == id; }); };
  const float total = arcLength(line), gaps = float(slots.size() - 1);
  auto base = parseBoneName(was(chainIds.front()).name);
  std::vector<std::uint32_t> used;
  for (size_t j = 0; j < slots.size(); ++j) {
    const size_t i = slots[j].original;
    const glm::vec3 d = pointAt(line, total * float(j) / gaps) - mids[i];
    std::vector<std::uint32_t> pieces{chainIds[i]};
    for (std::uint32_t rib : ribsOf(part, was(chainIds[i]).name)) pieces.push_back(rib);
    base->index = std::min(kMaxSeriesIndex, ascending ? int(j) + 1 : int(slots.size() - j));
    for (std::uint32_t id : pieces) {
      BoneState moved = was(id);
      for (glm::vec3& p : moved.mesh.positions) p += d;
      ++moved.mesh.version;
      auto name = parseBoneName(moved.name);
      name->index = base->index;
      moved.name = formatBoneName(id == chainIds[i] ? *base : *name);
      if (slots[j].copy) {
        moved.id = nextId++;
        moved.inserted = true;
        part.bones.push_back(std::move(moved));
        r.moved.push_back(part.bones.back().name);
      } else {
        *byId(part, id) = std::move(moved);
        used.push_back(id);
        r.moved.push_back(byId(part, id)->name);
      }
    }
  }
  // Originals that found no place (a shorter chain), gone.
  part.bones.erase(std::remove_if(part.bones.begin(), part.bones.end(),
                                  [&](const BoneState& b) {
                                    return std::find(chainIds.begin(), chainIds.end(), b.id) != chainIds.end() &&
                                           std::find(used.begin(), used.end(), b.id) == used.end();
                                  }),
                   part.bones.end());
}

}  // namespace

SpineLengthResult lengthenSpine(PartState& part, float factor, const glm::vec3& fixedEnd) {
  SpineLengthResult r;
  const std::vector<std::string> chain = mainSeries(part, fixedEnd);
  if (chain.size() < 2) {
    r.error = std::string(slotName(part.slot)) + ": fewer than two vertebrae in a series, no curve to lengthen";
    return r;
  }
  std::vector<std::uint32_t> ids;
  std::vector<glm::vec3> mids;
  std::vector<bool> keep;
  for (const std::string& n : chain) {
    const BoneState& b = *part.findBone(n);
    ids.push_back(b.id);
    mids.push_back(vertebraPoint(b));
    keep.push_back(ids.size() == 1 || !ribsOf(part, n).empty());
  }
  r.axis = mids;
  // The same curve, `factor` times as large about the fixed vertebra; past the far vertebra the
  // part rides with it (its junction keeps its size, as a vertebra does).
  std::vector<glm::vec3> line;
  for (const glm::vec3& p : r.axis) line.push_back(r.axis.front() + factor * (p - r.axis.front()));
  const std::vector<Slotting> slots = slotting(chain.size(), factor, keep);
  auto first = parseBoneName(chain.front()), last = parseBoneName(chain.back());
  const bool ascending = first && last && first->index < last->index;
  const std::vector<BoneState> before = part.bones;
  placeChain(part, before, ids, mids, slots, line, ascending, r);
  for (const Slotting& s : slots) r.added += s.copy ? 1 : 0;
  r.removed = int(chain.size()) - (int(slots.size()) - r.added);
  r.ok = true;
  return r;
}

}  // namespace bm
