#include "engine/rules/vertebra_curve.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "engine/bone_names.h"
#include "engine/rules/frames.h"
#include "engine/rules/spine_curve.h"

namespace bm {

float vertebraLength(const BoneState& b) {
  if (b.hasJoint("front") && b.hasJoint("back")) return glm::length(b.joint("front") - b.joint("back"));
  Aabb box = bounds(b.mesh.positions);
  return box.empty() ? 0 : glm::length(box.size()) * 0.5f;
}

glm::vec3 vertebraPoint(const BoneState& b) {
  if (b.hasJoint("mid")) return b.joint("mid");
  if (b.hasJoint("front") && b.hasJoint("back")) return 0.5f * (b.joint("front") + b.joint("back"));
  return bounds(b.mesh.positions).centre();
}

namespace {

// The chain overshot the in part's first point where its next step turns away from that point
// by more than acos(-kOvershootCos) (0: a right angle; a chain at rest heads straight at it).
constexpr float kOvershootCos = 0.0f;

// The direction a vertebra runs in spine order (from the far end of the chain towards the in
// part): back -> front or front -> back, whichever agrees with the chain.
glm::vec3 vertebraAxis(const BoneState& b, const glm::vec3& chainDir) {
  if (!(b.hasJoint("front") && b.hasJoint("back"))) return chainDir;
  glm::vec3 d = b.joint("front") - b.joint("back");
  float l = glm::length(d);
  if (!(l > 0)) return chainDir;
  d /= l;
  return glm::dot(d, chainDir) >= 0 ? d : -d;
}

std::string nextFreeName(const PartState& part, const std::string& prefix) {
  int maxIndex = 0;
  for (const BoneState& b : part.bones) {
    auto n = parseBoneName(b.name);
    if (n && formatBoneName({n->side, n->base, -1, -1}) == prefix && n->index > maxIndex) maxIndex = n->index;
  }
  auto base = parseBoneName(prefix + "01");
  if (!base) return prefix + std::to_string(maxIndex + 1);
  base->index = std::min(kMaxSeriesIndex, maxIndex + 1);
  return formatBoneName(*base);
}

// The ribs of a thoracic vertebra: the part's ribs with its index (LtRib05 and RtRib05 for
// Thoracic05). Empty for other vertebrae. Pointers last until the part's bone list changes.
std::vector<BoneState*> ribsOf(PartState& part, const std::string& vertebra) {
  std::vector<BoneState*> ribs;
  auto v = parseBoneName(vertebra);
  if (!v || v->base != BoneBase::Thoracic || v->index < 0) return ribs;
  for (BoneState& b : part.bones) {
    auto n = parseBoneName(b.name);
    if (n && n->base == BoneBase::Rib && n->index == v->index) ribs.push_back(&b);
  }
  return ribs;
}

BoneState* boneById(PartState& part, std::uint32_t id) {
  for (BoneState& b : part.bones)
    if (b.id == id) return &b;
  return nullptr;
}

// Copies of the template's ribs for an inserted vertebra, named with its index and placed as the
// template's are on the template; appended to the part. Returns their ids.
std::vector<std::uint32_t> copyRibs(PartState& out, const std::vector<BoneState>& templateRibs,
                                    const std::string& vertebra, std::uint32_t& nextId) {
  std::vector<std::uint32_t> ids;
  auto v = parseBoneName(vertebra);
  if (!v) return ids;
  for (const BoneState& rib : templateRibs) {
    auto n = parseBoneName(rib.name);
    if (!n) continue;
    n->index = v->index;
    BoneState copy = rib;
    copy.id = nextId++;
    copy.inserted = true;
    copy.name = formatBoneName(*n);
    ids.push_back(copy.id);
    out.bones.push_back(std::move(copy));
  }
  return ids;
}

// Renumbers the chain (a whole series, in spine order) 1..n, ascending or descending towards the
// junction, and each thoracic's ribs with it, so that rib and vertebra indices keep matching.
void renumberSeries(PartState& out, const std::vector<BoneState*>& chain, bool ascending) {
  std::vector<std::vector<BoneState*>> ribs;
  for (BoneState* b : chain) ribs.push_back(ribsOf(out, b->name));  // before any name changes
  auto base = parseBoneName(chain.front()->name);
  const int n = static_cast<int>(chain.size());
  for (int i = 0; i < n; ++i) {
    base->index = std::min(kMaxSeriesIndex, ascending ? i + 1 : n - i);
    chain[size_t(i)]->name = formatBoneName(*base);
    for (BoneState* rib : ribs[size_t(i)]) {
      auto rn = parseBoneName(rib->name);
      rn->index = base->index;
      rib->name = formatBoneName(*rn);
    }
  }
}

}  // namespace

VertebraCurveResult connectVertebrae(PartState& out, const VertebraCurveInput& in,
                                     const VertebraCurveOptions& opt) {
  VertebraCurveResult r;
  if (in.outChain.empty() || in.inPoints.empty()) {
    r.error = "no vertebrae to connect";
    return r;
  }
  std::vector<BoneState*> chain;
  for (const std::string& n : in.outChain) {
    BoneState* b = out.findBone(n);
    if (!b) {
      r.error = "vertebra '" + n + "' is not in the " + std::string(slotName(out.slot)) + " part";
      return r;
    }
    chain.push_back(b);
  }
  // Rest spacing of the out chain: mid-to-mid distance over the mean of the two lengths.
  std::vector<float> len(chain.size());
  for (size_t i = 0; i < chain.size(); ++i) len[i] = vertebraLength(*chain[i]);
  // A vertebra whose front and back joints (nearly) coincide has no usable length: it takes the
  // chain's median, so that it neither fills the curve with hundreds of copies nor collapses.
  std::vector<float> sorted = len;
  std::sort(sorted.begin(), sorted.end());
  const float median = std::max(1e-4f, sorted[sorted.size() / 2]);
  for (float& l : len)
    if (!(l > 0.25f * median)) l = median;
  float spacingRest = 1.0f;
  if (chain.size() >= 2) {
    float sumD = 0, sumL = 0;
    for (size_t i = 0; i + 1 < chain.size(); ++i) {
      sumD += glm::length(vertebraPoint(*chain[i + 1]) - vertebraPoint(*chain[i]));
      sumL += 0.5f * (len[i] + len[i + 1]);
    }
    if (sumL > 0) spacingRest = std::clamp(sumD / sumL, 0.5f, 10.0f);
  } else if (in.inPoints.size() >= 2 && in.inFirstLength > 0) {
    // A lone vertebra (a bird's synsacrum) has no spacing of its own: the in series' is taken.
    spacingRest = std::clamp(glm::length(in.inPoints[1] - in.inPoints[0]) / in.inFirstLength, 0.5f, 10.0f);
  }

  // The curve: out mids in order, then the in points.
  // Out vertebrae that now lie beyond the in part's first point (a part pushed into its
  // neighbour) would fold the curve back on itself: the curve skips them.
  std::vector<glm::vec3> pts;
  const glm::vec3 o1 = vertebraPoint(*chain.front());
  const glm::vec3 toIn = in.inPoints.front() - o1;
  const float reach = glm::length(toIn);
  const glm::vec3 dirIn = reach > 1e-7f ? toIn / reach : glm::vec3(0, 0, 1);
  // Compression: walking the chain from its far end towards the junction, once the chain runs
  // on away from the in part's first point (it would have to turn back by more than a right
  // angle to reach it), the rest was pushed into the in part: the curve skips those vertebrae and
  // they are removed first. (A hanging tail pushed forward into the abdomen kept them, folded the
  // curve back on itself and grew the chain.)
  std::vector<std::string> pushedInNames;
  for (size_t i = 0; i < chain.size(); ++i) {
    glm::vec3 p = vertebraPoint(*chain[i]);
    bool pushed = !pushedInNames.empty();
    if (!pushed && i > 0) {
      const glm::vec3 along = p - vertebraPoint(*chain[i - 1]), toFirstIn = in.inPoints.front() - p;
      pushed = glm::dot(along, toFirstIn) < -kOvershootCos * glm::length(along) * glm::length(toFirstIn);
    }
    if (pushed) pushedInNames.push_back(chain[i]->name);
    if (i == 0 || (!pushed && glm::dot(p - o1, dirIn) < reach * 0.98f)) pts.push_back(p);
  }
  const size_t outPoints = pts.size();
  for (const glm::vec3& p : in.inPoints) pts.push_back(p);
  SpineCurve curve(pts, opt.samplesPerSegment);
  const float total = curve.lengthAtPoint(outPoints);  // first out mid -> first in point

  // Required length for the current chain, then how many to add or remove.
  auto required = [&](const std::vector<float>& l) {
    float s = 0;
    for (size_t i = 0; i + 1 < l.size(); ++i) s += 0.5f * (l[i] + l[i + 1]);
    s += 0.5f * (l.back() + in.inFirstLength);
    return s * spacingRest;
  };
  const BoneState* templ = out.findBone(in.templateBone);
  if (!templ) templ = chain[chain.size() / 2];
  float templLen = vertebraLength(*templ);
  if (!(templLen > 0.25f * median)) templLen = median;
  float extra = total - required(len);
  int toAdd = 0, toRemove = 0;
  if (extra > 0) {
    toAdd = std::min(opt.maxInserted, int(std::floor(extra / (templLen * spacingRest) + 1.0f - opt.changeThreshold)));
  } else {
    toRemove = int(std::floor(-extra / (templLen * spacingRest) + 1.0f - opt.changeThreshold));
  }
  if (!pushedInNames.empty()) {
    toAdd = 0;  // a chain pushed into its neighbour is compressed, never grown
    toRemove = std::max(toRemove, int(pushedInNames.size()));
  }

  // Removal: from the junction end inwards, keeping the meeting vertebra, protected ones and
  // at least minKept.
  // By id: a name may repeat while a series is being renumbered.
  std::vector<std::uint32_t> removedIds;
  if (toRemove > 0) {
    for (size_t k = chain.size() >= 2 ? chain.size() - 2 : 0; toRemove > 0 && chain.size() > size_t(std::max(1, opt.minKept));) {
      const std::string& name = chain[k]->name;
      bool prot = std::find(in.protectedBones.begin(), in.protectedBones.end(), name) != in.protectedBones.end();
      if (!prot && chain.size() >= 2) {
        removedIds.push_back(chain[k]->id);
        chain.erase(chain.begin() + long(k));
        len.erase(len.begin() + long(k));
        --toRemove;
        ++r.removed;
      }
      if (k == 0) break;
      --k;
    }
  }

  // Insertion: copies of the template between the last out vertebra and the in part. Copies are
  // appended to the part's bone list; pointers into it are refreshed afterwards.
  std::vector<std::uint32_t> chainIds;
  for (BoneState* b : chain) chainIds.push_back(b->id);
  std::string prefix;
  if (auto n = parseBoneName(templ->name)) prefix = formatBoneName({n->side, n->base, -1, -1});
  std::uint32_t nextId = 0;
  for (const BoneState& b : out.bones) nextId = std::max(nextId, b.id + 1);
  // Whether series indices grow towards the junction (Cervical01 .. 07 towards the chest).
  bool ascending = true;
  if (chain.size() >= 2) {
    auto f = parseBoneName(chain.front()->name), b = parseBoneName(chain.back()->name);
    if (f && b && f->index >= 0 && b->index >= 0) ascending = f->index < b->index;
  }
  // Copies: push_back below may move the part's bones (and `templ` with them). A thoracic
  // template's ribs are copied with it, onto each inserted vertebra.
  const BoneState templCopy = *templ;
  std::vector<BoneState> templRibs;
  for (const BoneState* rib : ribsOf(out, templ->name)) templRibs.push_back(*rib);
  std::vector<std::pair<std::uint32_t, std::vector<std::uint32_t>>> insertedRibs;  // vertebra id -> rib ids
  for (int i = 0; i < toAdd; ++i) {
    BoneState copy = templCopy;
    copy.id = nextId++;
    copy.inserted = true;
    copy.name = nextFreeName(out, prefix);
    chainIds.push_back(copy.id);
    len.push_back(templLen);
    const std::string name = copy.name;
    const std::uint32_t id = copy.id;
    out.bones.push_back(std::move(copy));
    if (!templRibs.empty()) insertedRibs.push_back({id, copyRibs(out, templRibs, name, nextId)});
    ++r.added;
  }
  if (!removedIds.empty()) {
    out.bones.erase(std::remove_if(out.bones.begin(), out.bones.end(),
                                   [&](const BoneState& b) {
                                     return std::find(removedIds.begin(), removedIds.end(), b.id) != removedIds.end();
                                   }),
                    out.bones.end());
  }
  chain.clear();
  for (std::uint32_t id : chainIds)
    for (BoneState& bone : out.bones)
      if (bone.id == id) chain.push_back(&bone);

  // Even spacing that fills the curve exactly from the first out mid to the first in point.
  float req = required(len);
  const float m = req > 0 ? total / req : 1.0f;
  r.spacing = m;
  float s = 0;
  glm::vec3 chainDir = curve.tangentAt(0);
  for (size_t i = 0; i < chain.size(); ++i) {
    if (i > 0) s += 0.5f * (len[i - 1] + len[i]) * spacingRest * m;
    BoneState& b = *chain[i];
    glm::vec3 target = curve.pointAt(s);
    glm::vec3 tangent = curve.tangentAt(s);
    glm::vec3 from = vertebraPoint(b);
    glm::vec3 axis = vertebraAxis(b, chainDir);
    glm::quat q = rotationBetween(axis, tangent, glm::vec3(0, 1, 0));
    for (glm::vec3& p : b.mesh.positions) p = target + q * (p - from);
    ++b.mesh.version;
    // An inserted vertebra's ribs go with it (the others follow theirs afterwards, type 5).
    for (const auto& [vertebra, ribs] : insertedRibs)
      if (vertebra == b.id)
        for (std::uint32_t id : ribs)
          if (BoneState* rib = boneById(out, id)) {
            for (glm::vec3& p : rib->mesh.positions) p = target + q * (p - from);
            ++rib->mesh.version;
          }
    chainDir = tangent;
    r.moved.push_back(b.name);
  }
  // Renumber the series in spine order so that later connections expand it in the right order.
  if (!prefix.empty() && (r.added > 0 || r.removed > 0)) {
    bool series = true;
    for (BoneState* b : chain) {
      auto n = parseBoneName(b->name);
      series = series && n && formatBoneName({n->side, n->base, -1, -1}) == prefix && n->index >= 0;
    }
    if (series) {
      renumberSeries(out, chain, ascending);
      r.moved.clear();
      for (BoneState* b : chain) r.moved.push_back(b->name);
    }
  }
  if (r.added > 0) {
    const size_t firstInserted = chain.size() - size_t(r.added);
    if (firstInserted > 0) r.insertedPath.push_back(vertebraPoint(*chain[firstInserted - 1]));
    for (size_t i = firstInserted; i < chain.size(); ++i) r.insertedPath.push_back(vertebraPoint(*chain[i]));
    r.insertedPath.push_back(in.inPoints.front());
  }
  const float junction = 0.5f * (len.back() + in.inFirstLength) * spacingRest * m;
  const float lastToIn = total - s;
  r.gap = std::fabs(lastToIn - junction);
  r.ok = true;
  return r;
}

}  // namespace bm
