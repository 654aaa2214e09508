#include "engine/rules/vertebra_curve.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>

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

// `chain` and `len` again from the bones' ids after the part's bones moved. A bone no longer in
// the part (two bones of one id: a removal took both) leaves the chain with its length, so the
// chain never holds a null (found by fuzz_evaluate on a second trunk).
void refreshChain(PartState& part, const std::vector<std::uint32_t>& ids, std::vector<BoneState*>& chain,
                  std::vector<float>& len) {
  std::vector<float> kept;
  chain.clear();
  for (std::size_t k = 0; k < ids.size(); ++k)
    if (BoneState* b = boneById(part, ids[k])) {
      chain.push_back(b);
      if (k < len.size()) kept.push_back(len[k]);
    }
  len = std::move(kept);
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

// The out chain's measures now: each vertebra's length (a degenerate one takes the median) and
// the spacing (mid-to-mid distance over the mean of the two lengths), for vertebrae that have no
// rest place (inserted ones) and for the counts.
struct ChainMeasures {
  std::vector<float> len;
  float median = 1e-4f;
  float spacing = 1.0f;
};

ChainMeasures chainMeasures(const std::vector<BoneState*>& chain, const VertebraCurveInput& in) {
  ChainMeasures r;
  for (const BoneState* b : chain) r.len.push_back(vertebraLength(*b));
  // A vertebra whose front and back joints (nearly) coincide has no usable length: it takes the
  // chain's median, so that it neither fills the curve with hundreds of copies nor collapses.
  std::vector<float> sorted = r.len;
  std::sort(sorted.begin(), sorted.end());
  r.median = std::max(1e-4f, sorted[sorted.size() / 2]);
  for (float& l : r.len)
    if (!(l > 0.25f * r.median)) l = r.median;
  if (chain.size() >= 2) {
    float sumD = 0, sumL = 0;
    for (size_t i = 0; i + 1 < chain.size(); ++i) {
      sumD += glm::length(vertebraPoint(*chain[i + 1]) - vertebraPoint(*chain[i]));
      sumL += 0.5f * (r.len[i] + r.len[i + 1]);
    }
    if (sumL > 0) r.spacing = std::clamp(sumD / sumL, 0.5f, 10.0f);
  } else if (in.inPoints.size() >= 2 && in.inFirstLength > 0) {
    // A lone vertebra (a bird's synsacrum) has no spacing of its own: the in series' is taken.
    r.spacing = std::clamp(glm::length(in.inPoints[1] - in.inPoints[0]) / in.inFirstLength, 0.5f, 10.0f);
  }
  return r;
}

// Which of the out mids `mids` (in spine order) a curve to `firstIn` takes, and which were pushed
// into the in part. Walking the chain from its far end towards the junction, once the chain runs
// on away from the in part's first point (it would have to turn back by more than a right angle
// to reach it), the rest was pushed into the in part: the curve skips those vertebrae and they are
// removed first (a hanging tail pushed forward into the abdomen kept them, folded the curve back
// on itself and grew the chain). A vertebra lying beyond the in point along the chain is skipped
// too. The first always takes part.
struct CurveTake {
  std::vector<bool> take, pushed;
};

CurveTake curveTake(const std::vector<glm::vec3>& mids, const glm::vec3& firstIn) {
  CurveTake c;
  const glm::vec3 o1 = mids.front();
  const glm::vec3 toIn = firstIn - o1;
  const float reach = glm::length(toIn);
  const glm::vec3 dirIn = reach > 1e-7f ? toIn / reach : glm::vec3(0, 0, 1);
  bool pushedSeen = false;
  for (size_t i = 0; i < mids.size(); ++i) {
    bool pushed = pushedSeen;
    if (!pushed && i > 0) {
      const glm::vec3 along = mids[i] - mids[i - 1], toFirstIn = firstIn - mids[i];
      pushed = glm::dot(along, toFirstIn) < -kOvershootCos * glm::length(along) * glm::length(toFirstIn);
    }
    pushedSeen = pushed;
    c.pushed.push_back(pushed);
    c.take.push_back(i == 0 || (!pushed && glm::dot(mids[i] - o1, dirIn) < reach * 0.98f));
  }
  return c;
}

// The control points of a curve through the taken mids, then the in points; `index[i]` is mid
// i's control point, or -1. Null when the curve would drop a point (two coincide).
struct CurveOfChain {
  std::unique_ptr<SpineCurve> curve;
  std::vector<int> index;
  size_t outPoints = 0;
};

CurveOfChain curveOfChain(const std::vector<glm::vec3>& mids, const std::vector<bool>& take,
                          const std::vector<glm::vec3>& inPoints, int samplesPerSegment) {
  CurveOfChain c;
  std::vector<glm::vec3> pts;
  for (size_t i = 0; i < mids.size(); ++i) {
    c.index.push_back(take[i] ? static_cast<int>(pts.size()) : -1);
    if (take[i]) pts.push_back(mids[i]);
  }
  c.outPoints = pts.size();
  for (const glm::vec3& p : inPoints) pts.push_back(p);
  const size_t expected = pts.size();
  c.curve = std::make_unique<SpineCurve>(std::move(pts), samplesPerSegment);
  if (c.curve->pointCount() != expected) c.index.assign(mids.size(), -1);
  return c;
}

glm::vec3 applyPoint(const glm::mat4& m, const glm::vec3& p) { return glm::vec3(m * glm::vec4(p, 1.0f)); }

// vertebraPoint of an asset bone at rest, in creature space by `m`.
glm::vec3 restMid(const Bone& b, const glm::mat4& m) {
  if (const Joint* j = b.findJoint("mid")) return applyPoint(m, b.jointPosition(*j));
  const Joint *f = b.findJoint("front"), *k = b.findJoint("back");
  if (f && k) return applyPoint(m, 0.5f * (b.jointPosition(*f) + b.jointPosition(*k)));
  return applyPoint(m, bounds(b.mesh.positions).centre());
}

// The asset bone's back -> front direction at rest in creature space by `m` (zero if it has none).
glm::vec3 restAxis(const Bone& b, const glm::mat4& m) {
  const Joint *f = b.findJoint("front"), *k = b.findJoint("back");
  if (!f || !k) return glm::vec3(0);
  const glm::vec3 d = glm::vec3(m * glm::vec4(b.jointPosition(*f) - b.jointPosition(*k), 0.0f));
  const float l = glm::length(d);
  return l > 1e-9f ? d / l : glm::vec3(0);
}

// Where a vertebra of the out chain sat at rest: on the curve through the chain as its own animal
// built it (the out part's placement applied to its asset) and the out part's own neighbour as it
// sat, with its tilt to that curve. Inserted vertebrae have none.
struct RestVertebra {
  float arc = 0;
  glm::quat tilt{1, 0, 0, 0};  // rest curve tangent -> the vertebra's own axis
  int restIndex = -1;          // control point on the rest curve
  std::optional<BoneName> name;  // the asset's (original) name
};

struct RestChain {
  std::map<std::uint32_t, RestVertebra> byId;
  float junction = 0;  // arc from the last rest vertebra to the neighbour's first point
};

RestChain restChain(const std::vector<BoneState*>& chain, const VertebraCurveInput& in, float nominalJunction,
                    int samplesPerSegment) {
  RestChain r;
  r.junction = nominalJunction;
  std::vector<const BoneState*> known;
  std::vector<glm::vec3> mids;
  for (const BoneState* b : chain)
    if (!b->inserted && b->asset) {
      known.push_back(b);
      mids.push_back(restMid(*b->asset, in.restPlacement));
    }
  if (known.empty()) return r;
  std::vector<glm::vec3> restIn = in.restInPoints;
  if (restIn.empty()) {
    // The own neighbour is unknown: one at the nominal junction, straight on from the last vertebra.
    glm::vec3 dir = restAxis(*known.back()->asset, in.restPlacement);
    if (mids.size() >= 2 && glm::dot(dir, mids.back() - mids[mids.size() - 2]) < 0) dir = -dir;
    if (glm::length(dir) == 0) dir = mids.size() >= 2 ? glm::normalize(mids.back() - mids[mids.size() - 2]) : glm::vec3(0, 0, 1);
    restIn = {mids.back() + dir * nominalJunction};
  }
  const CurveTake take = curveTake(mids, restIn.front());
  const CurveOfChain c = curveOfChain(mids, take.take, restIn, samplesPerSegment);
  const SpineCurve& curve = *c.curve;
  int lastIndex = -1;
  for (size_t i = 0; i < known.size(); ++i) {
    const int k = c.index[i];
    if (k < 0) continue;
    RestVertebra v;
    v.restIndex = k;
    v.arc = curve.lengthAtPoint(size_t(k));
    const glm::vec3 tangent = curve.tangentAt(v.arc);
    glm::vec3 axis = restAxis(*known[i]->asset, in.restPlacement);
    if (glm::dot(axis, tangent) < 0) axis = -axis;
    if (glm::length(axis) > 0) v.tilt = rotationBetween(tangent, axis, glm::vec3(0, 1, 0));
    v.name = parseBoneName(known[i]->asset->name);
    r.byId[known[i]->id] = v;
    lastIndex = k;
  }
  if (lastIndex >= 0 && size_t(lastIndex) + 1 == c.outPoints)
    r.junction = curve.lengthAtPoint(c.outPoints) - curve.lengthAtPoint(size_t(lastIndex));
  return r;
}

// The curve length between two neighbours of the final chain: their rest gap when they were
// neighbours at rest, else the nominal one for their lengths.
float gapBetween(const BoneState& a, const BoneState& b, float la, float lb, const RestChain& rest, float spacing) {
  const float nominal = 0.5f * (la + lb) * spacing;
  auto ra = rest.byId.find(a.id), rb = rest.byId.find(b.id);
  if (ra == rest.byId.end() || rb == rest.byId.end() || rb->second.restIndex != ra->second.restIndex + 1) return nominal;
  const auto &na = ra->second.name, &nb = rb->second.name;
  // Consecutive on the rest curve but not in their series: a vertebra between them was removed.
  if (na && nb && na->base == nb->base && na->index >= 0 && nb->index >= 0 && std::abs(na->index - nb->index) != 1)
    return nominal;
  return rb->second.arc - ra->second.arc;
}

float chainLength(const std::vector<BoneState*>& chain, const std::vector<float>& len, const RestChain& rest,
                  float spacing) {
  float s = rest.junction;
  for (size_t i = 0; i + 1 < chain.size(); ++i) s += gapBetween(*chain[i], *chain[i + 1], len[i], len[i + 1], rest, spacing);
  return s;
}

// Removes up to `count` vertebrae from the junction end inwards, keeping the meeting vertebra,
// protected ones (with ribs) and at least minKept; from `chain`, `len` and the part's bones (by
// id: a name may repeat while a series is being renumbered). Returns how many went.
int removeNearJunction(PartState& out, std::vector<BoneState*>& chain, std::vector<float>& len,
                       const VertebraCurveInput& in, const VertebraCurveOptions& opt, int count) {
  std::vector<std::uint32_t> removedIds;
  if (count > 0)
    for (size_t k = chain.size() >= 2 ? chain.size() - 2 : 0; count > 0 && chain.size() > size_t(std::max(1, opt.minKept));) {
      const std::string& name = chain[k]->name;
      const bool prot = std::find(in.protectedBones.begin(), in.protectedBones.end(), name) != in.protectedBones.end();
      if (!prot && chain.size() >= 2) {
        removedIds.push_back(chain[k]->id);
        chain.erase(chain.begin() + long(k));
        len.erase(len.begin() + long(k));
        --count;
      }
      if (k == 0) break;
      --k;
    }
  if (removedIds.empty()) return 0;
  std::vector<std::uint32_t> kept;
  for (BoneState* b : chain) kept.push_back(b->id);
  out.bones.erase(std::remove_if(out.bones.begin(), out.bones.end(),
                                 [&](const BoneState& b) {
                                   return std::find(removedIds.begin(), removedIds.end(), b.id) != removedIds.end();
                                 }),
                  out.bones.end());
  refreshChain(out, kept, chain, len);
  return static_cast<int>(removedIds.size());
}

// What insertion made: the series' name prefix and direction, and each inserted vertebra's rib copies.
struct Insertion {
  std::string prefix;     // "Cervical" for Cervical01..
  bool ascending = true;  // whether indices grow towards the junction (Cervical01 .. 07 towards the chest)
  std::vector<std::pair<std::uint32_t, std::vector<std::uint32_t>>> ribs;  // vertebra id -> rib ids
};

// Appends `count` copies of the template to the part and to the end of the chain (between the last
// out vertebra and the in part); a thoracic template's ribs are copied onto each. `chain` is
// refreshed (push_back may move the part's bones).
Insertion insertCopies(PartState& out, std::vector<BoneState*>& chain, std::vector<float>& len,
                       const BoneState& templ, float templLen, int count) {
  Insertion ins;
  std::vector<std::uint32_t> chainIds;
  for (BoneState* b : chain) chainIds.push_back(b->id);
  if (auto n = parseBoneName(templ.name)) ins.prefix = formatBoneName({n->side, n->base, -1, -1});
  std::uint32_t nextId = 0;
  for (const BoneState& b : out.bones) nextId = std::max(nextId, b.id + 1);
  if (chain.size() >= 2) {
    auto f = parseBoneName(chain.front()->name), b = parseBoneName(chain.back()->name);
    if (f && b && f->index >= 0 && b->index >= 0) ins.ascending = f->index < b->index;
  }
  const BoneState templCopy = templ;  // `templ` may move with the part's bones below
  if (count <= 0) return ins;
  std::vector<BoneState> templRibs;
  for (const BoneState* rib : ribsOf(out, templ.name)) templRibs.push_back(*rib);
  for (int i = 0; i < count; ++i) {
    BoneState copy = templCopy;
    copy.id = nextId++;
    copy.inserted = true;
    copy.name = nextFreeName(out, ins.prefix);
    chainIds.push_back(copy.id);
    len.push_back(templLen);
    const std::string name = copy.name;
    const std::uint32_t id = copy.id;
    out.bones.push_back(std::move(copy));
    if (!templRibs.empty()) ins.ribs.push_back({id, copyRibs(out, templRibs, name, nextId)});
  }
  refreshChain(out, chainIds, chain, len);
  return ins;
}

// Places the chain along the curve: the rest gaps and junction scaled by `m`, each vertebra
// keeping its rest tilt to the curve (inserted ones tangent to it), an inserted vertebra's ribs
// moved with it. Returns the last vertebra's arc length; `moved` gets every name.
float placeOnCurve(PartState& out, const std::vector<BoneState*>& chain, const std::vector<float>& len,
                   const RestChain& rest, float spacing, const SpineCurve& curve, float m,
                   const std::vector<std::pair<std::uint32_t, std::vector<std::uint32_t>>>& insertedRibs,
                   std::vector<std::string>& moved) {
  float s = 0;
  glm::vec3 chainDir = curve.tangentAt(0);
  for (size_t i = 0; i < chain.size(); ++i) {
    if (i > 0) s += gapBetween(*chain[i - 1], *chain[i], len[i - 1], len[i], rest, spacing) * m;
    BoneState& b = *chain[i];
    const glm::vec3 target = curve.pointAt(s), from = vertebraPoint(b);
    glm::vec3 tangent = curve.tangentAt(s);
    const glm::vec3 axis = vertebraAxis(b, chainDir);
    if (auto it = rest.byId.find(b.id); it != rest.byId.end()) tangent = it->second.tilt * tangent;
    const glm::quat q = rotationBetween(axis, tangent, glm::vec3(0, 1, 0));
    std::vector<BoneState*> pieces{&b};
    // An inserted vertebra's ribs go with it (the others follow theirs afterwards, type 5).
    for (const auto& [vertebra, ribs] : insertedRibs)
      if (vertebra == b.id)
        for (std::uint32_t id : ribs)
          if (BoneState* rib = boneById(out, id)) pieces.push_back(rib);
    for (BoneState* piece : pieces) {
      for (glm::vec3& p : piece->mesh.positions) p = target + q * (p - from);
      ++piece->mesh.version;
    }
    chainDir = curve.tangentAt(s);
    moved.push_back(b.name);
  }
  return s;
}

// Whether every vertebra of the chain is an indexed member of the series `prefix`.
bool wholeSeries(const std::vector<BoneState*>& chain, const std::string& prefix) {
  for (const BoneState* b : chain) {
    auto n = parseBoneName(b->name);
    if (!n || formatBoneName({n->side, n->base, -1, -1}) != prefix || n->index < 0) return false;
  }
  return true;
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
  ChainMeasures measures = chainMeasures(chain, in);
  std::vector<float>& len = measures.len;
  const float spacingRest = measures.spacing, median = measures.median;
  const RestChain rest =
      restChain(chain, in, 0.5f * (len.back() + in.inFirstLength) * spacingRest, opt.samplesPerSegment);

  // The curve: the out mids that take part, then the in points.
  std::vector<glm::vec3> mids;
  for (const BoneState* b : chain) mids.push_back(vertebraPoint(*b));
  const CurveTake take = curveTake(mids, in.inPoints.front());
  std::vector<std::string> pushedInNames;
  for (size_t i = 0; i < chain.size(); ++i)
    if (take.pushed[i]) pushedInNames.push_back(chain[i]->name);
  const CurveOfChain cc = curveOfChain(mids, take.take, in.inPoints, opt.samplesPerSegment);
  const SpineCurve& curve = *cc.curve;
  const float total = curve.lengthAtPoint(cc.outPoints);  // first out mid -> first in point

  // How many to add or remove: the curve against the chain's rest length and junction.
  const BoneState* templ = out.findBone(in.templateBone);
  if (!templ) templ = chain[chain.size() / 2];
  float templLen = vertebraLength(*templ);
  if (!(templLen > 0.25f * median)) templLen = median;
  float extra = total - chainLength(chain, len, rest, spacingRest);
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
  // A copy: removal erases from the part's bones, which may free or move the template.
  const BoneState templCopy = *templ;
  r.removed = removeNearJunction(out, chain, len, in, opt, toRemove);
  const Insertion ins = insertCopies(out, chain, len, templCopy, templLen, toAdd);
  r.added = toAdd;
  const float m = total / std::max(chainLength(chain, len, rest, spacingRest), 1e-9f);
  r.spacing = m;
  const float s = placeOnCurve(out, chain, len, rest, spacingRest, curve, m, ins.ribs, r.moved);
  // Renumber the series in spine order so that later connections expand it in the right order.
  if (!ins.prefix.empty() && (r.added > 0 || r.removed > 0) && wholeSeries(chain, ins.prefix)) {
    renumberSeries(out, chain, ins.ascending);
    r.moved.clear();
    for (BoneState* bone : chain) r.moved.push_back(bone->name);
  }
  if (r.added > 0) {
    const size_t firstInserted = chain.size() - size_t(r.added);
    if (firstInserted > 0) r.insertedPath.push_back(vertebraPoint(*chain[firstInserted - 1]));
    for (size_t i = firstInserted; i < chain.size(); ++i) r.insertedPath.push_back(vertebraPoint(*chain[i]));
    r.insertedPath.push_back(in.inPoints.front());
  }
  const float junction = rest.junction * m;
  const float lastToIn = total - s;
  r.gap = std::fabs(lastToIn - junction);
  r.ok = true;
  return r;
}

}  // namespace bm
