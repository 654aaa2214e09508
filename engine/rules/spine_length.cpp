#include "engine/rules/spine_length.h"

#include <algorithm>
#include <map>

#include <glm/geometric.hpp>

#include "engine/bone_names.h"

namespace bm {
namespace {

bool inSeries(BoneBase b) {
  return b == BoneBase::Cervical || b == BoneBase::Thoracic || b == BoneBase::Lumbar || b == BoneBase::Caudal;
}

// The point the series meets beyond its last vertebra: the nearest other vertebra of the part
// (the sacrum after the lumbars) when it lies within two gaps, else one gap straight on.
glm::vec3 farJunction(const PartState& part, const std::vector<std::string>& chain, float* firstLength) {
  const BoneState& last = *part.findBone(chain.back());
  const glm::vec3 m = vertebraPoint(last), prev = vertebraPoint(*part.findBone(chain[chain.size() - 2]));
  const float gap = glm::length(m - prev);
  *firstLength = vertebraLength(last);
  const BoneState* next = nullptr;
  float best = 2.0f * gap;
  for (const BoneState& b : part.bones) {
    auto n = parseBoneName(b.name);
    if (!n || boneClass(n->base) != BoneClass::Vertebra || std::find(chain.begin(), chain.end(), b.name) != chain.end())
      continue;
    const float d = glm::length(vertebraPoint(b) - m);
    if (d < best) best = d, next = &b;
  }
  if (next) {
    *firstLength = vertebraLength(*next);
    return vertebraPoint(*next);
  }
  return m + (m - prev);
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

SpineLengthResult lengthenSpine(PartState& part, float factor, const glm::vec3& fixedEnd,
                                const VertebraCurveOptions& options) {
  SpineLengthResult r;
  const std::vector<std::string> chain = mainSeries(part, fixedEnd);
  if (chain.size() < 2) {
    r.error = std::string(slotName(part.slot)) + ": fewer than two vertebrae in a series, no curve to lengthen";
    return r;
  }
  VertebraCurveInput in;
  for (const std::string& n : chain) r.axis.push_back(vertebraPoint(*part.findBone(n)));
  r.axis.push_back(farJunction(part, chain, &in.inFirstLength));
  const glm::vec3 origin = r.axis.front();
  // The same curve, `factor` times as large about the fixed vertebra: each vertebra moves there
  // first, so that the curve the rule fills has the chain's own shape.
  for (size_t i = 0; i < chain.size(); ++i) {
    BoneState& b = *part.findBone(chain[i]);
    const glm::vec3 d = (factor - 1.0f) * (r.axis[i] - origin);
    for (glm::vec3& p : b.mesh.positions) p += d;
    ++b.mesh.version;
  }
  in.outChain = chain;
  in.inPoints = {origin + factor * (r.axis.back() - origin)};
  in.templateBone = chain[chain.size() / 2];
  in.restPlacement = part.placement;
  for (const std::string& n : chain) {
    auto v = parseBoneName(n);
    for (const BoneState& b : part.bones)
      if (auto rib = parseBoneName(b.name); v && rib && rib->base == BoneBase::Rib && rib->index == v->index)
        in.protectedBones.push_back(n);
  }
  VertebraCurveResult c = connectVertebrae(part, in, options);
  if (!c.ok) {
    r.error = c.error;
    return r;
  }
  r.ok = true;
  r.added = c.added;
  r.removed = c.removed;
  r.moved = c.moved;
  return r;
}

}  // namespace bm
