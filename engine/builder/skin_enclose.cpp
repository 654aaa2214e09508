// The skin builder's fitting step (contract in skin_detail.h).
#include "engine/builder/skin_detail.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "engine/mesh_checks.h"

namespace bm::builder::skin_detail {

namespace {

// Vertex pairs matched this close (metres) in the symmetric part count as mirror images.
constexpr float kMirrorTolerance = 1e-4f;

// Makes each mirror pair of `pairing` (taken on `start`, when the part was symmetric) mirror
// images again: both take the mean of the one and the other's mirror image (the bones are
// symmetric too, so a push made on one side only is a rounding tie, and the next round of the
// fitting makes up what the mean gave back); vertices on the sagittal plane keep x = 0.
void keepMirrored(QuadMesh& m, const std::vector<glm::vec3>& start, const MirrorPairing& pairing) {
  for (std::uint32_t i = 0; i < m.positions.size(); ++i) {
    const std::uint32_t j = pairing.partner[i];
    if (j == i) {
      if (std::fabs(start[i].x) <= kMirrorTolerance) m.positions[i].x = 0;
      continue;
    }
    if (j < i) continue;
    const glm::vec3 a = m.positions[i], b = m.positions[j];
    glm::vec3 mean = 0.5f * (a + glm::vec3(-b.x, b.y, b.z));
    // Kept on i's own side: a pair that swapped sides would fold the quads between them.
    if (mean.x * start[i].x < 0) mean.x = -mean.x;
    m.positions[i] = mean;
    m.positions[j] = {-mean.x, mean.y, mean.z};
  }
}

}  // namespace

namespace {

// A ring widened over a joint's bone head fades into its neighbours along the tube, so the
// bulge reads as the joint's mass rather than a bead on a pole (with rings as close as the edges
// around them, one widened ring was a bead): each vertex keeps at least this share of its
// neighbouring rings' widening, over kFadeRings rings each way.
constexpr float kAlongTubeFade = 0.75f;
constexpr int kFadeRings = 3;

// Each ring vertex's change of radius (`startRadius` to now) spread along its tube: a widening
// (narrow false) is kept at kAlongTubeFade by the rings next to it, a narrowing (narrow true)
// likewise, so neither leaves a bead nor a groove one ring wide.
template <class RadiusAt>
void fadeAlongTubes(Builder& b, const std::vector<std::vector<float>>& startRadius, RadiusAt radiusAt,
                    const std::vector<bool>& fixed, const std::vector<bool>& shaped, bool narrow = false) {
  const std::size_t n = b.fit.size();
  // Each vertex's change as a factor, and the factor `from` a neighbour's carries over to it.
  auto change = [&](float now, float start) {
    if (start <= 1e-6f) return 1.0f;
    return narrow ? std::min(1.0f, now / start) : std::max(1.0f, now / start);
  };
  auto carry = [&](float mine, float from) {
    const float faded = 1.0f + kAlongTubeFade * (from - 1.0f);
    return narrow ? std::min(mine, faded) : std::max(mine, faded);
  };
  std::vector<std::vector<float>> widen(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < b.fit[i].loop.size(); ++k) widen[i].push_back(change(radiusAt(b.fit[i], k), startRadius[i][k]));
  for (int sweep = 0; sweep < kFadeRings; ++sweep) {
    std::vector<std::vector<float>> next = widen;
    for (std::size_t i = 0; i < n; ++i)
      for (int other : {b.fit[i].prev, b.fit[i].next}) {
        if (other < 0 || b.fit[std::size_t(other)].loop.size() != b.fit[i].loop.size()) continue;
        for (std::size_t k = 0; k < widen[i].size(); ++k) next[i][k] = carry(next[i][k], widen[std::size_t(other)][k]);
      }
    widen = std::move(next);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const FitRing& f = b.fit[i];
    const RingBasis basis = ringBasis(f.frame);
    for (std::size_t k = 0; k < f.loop.size(); ++k) {
      const float now = radiusAt(f, k), want = startRadius[i][k] * widen[i][k];
      if (fixed[f.loop[k]] || shaped[f.loop[k]] || now < 1e-6f || (narrow ? want >= now : want <= now)) continue;
      glm::vec3& v = b.mesh.positions[f.loop[k]];
      const glm::vec3 q = v - f.frame.centre;
      const float ax = glm::dot(q, basis.tangent);
      v = f.frame.centre + basis.tangent * ax + (q - basis.tangent * ax) * (want / now);
    }
  }
}

}  // namespace

namespace {

// One part's fitting, step by step (enclose below): what it reads and the state it keeps.
struct Fitting {
  Builder& b;
  QuadMesh& m;
  Slot slot;
  std::vector<Bone>& bones;
  SkinStats& stats;
  // A centre part is built mirror-symmetric; the fitting moves vertices one by one, so each
  // mirror pair is made whole again after every step (issue 12: central parts symmetric to 0.5 mm).
  bool centre;
  MirrorPairing pairing;
  std::vector<glm::vec3> start;
  std::vector<bool> fixed, shaped;  // border vertices, vertices placed one by one (toes, claws)
  std::vector<std::vector<glm::vec3>> before;  // bones as they were, for the report
  BorderLoops loops;
  glm::vec3 centroid{0};

  Fitting(Builder& builder, Slot s, std::vector<Bone>& bs, SkinStats& st)
      : b(builder), m(builder.mesh), slot(s), bones(bs), stats(st), centre(slotSide(s) == Side::Center) {
    if (centre) {
      pairing = pairMirrorVertices(m, kMirrorTolerance);
      alignMirrorDiagonals(m, pairing);
    }
    start = m.positions;
    fixed.assign(m.positions.size(), false);
    for (const Cut& c : b.cuts)
      for (std::uint32_t v : c.loop) fixed[v] = true;
    shaped.assign(m.positions.size(), false);
    for (std::uint32_t v : b.shaped) shaped[v] = true;
    for (const Bone& bone : bones) before.push_back(bone.mesh.positions);
    for (const Cut& c : b.cuts) loops.push_back(c.loop);
  }

  void mirrored() {
    if (centre) keepMirrored(m, start, pairing);
  }

  float radiusAt(const FitRing& f, std::size_t k) const {
    const RingBasis basis = ringBasis(f.frame);
    const glm::vec3 q = m.positions[f.loop[k]] - f.frame.centre;
    return glm::length(q - basis.tangent * glm::dot(q, basis.tangent));
  }

  // Names every bone moved by more than a tenth of its size since the last report: it lay across
  // a cut or outside the skin's reach.
  void report(const char* where) {
    for (std::size_t i = 0; i < bones.size(); ++i) {
      const auto& now = bones[i].mesh.positions;
      glm::vec3 lo(1e30f), hi(-1e30f);
      float moved = 0;
      for (std::size_t k = 0; k < now.size(); ++k) {
        lo = glm::min(lo, before[i][k]);
        hi = glm::max(hi, before[i][k]);
        moved = std::max(moved, glm::length(now[k] - before[i][k]));
      }
      const float size = glm::length(hi - lo);
      if (size > 0 && moved > 0.1f * size)
        stats.clampedBones.push_back(std::string(slotName(slot)) + "/" + bones[i].name + " by " +
                                     std::to_string(static_cast<int>(std::lround(100 * moved / size))) + "% " + where);
      before[i] = now;
    }
  }

  // 1. Bones stay on their own side of every cut (moved back along its normal only: a bone beside
  // the ring, like a rib under a limb socket, keeps its shape).
  void keepBonesBehindCuts() {
    for (const Cut& c : b.cuts) {
      for (Bone& bone : bones)
        for (glm::vec3& p : bone.mesh.positions) {
          const glm::vec3 n = c.towardsNeighbour;
          const glm::vec3 q = p - c.centre;
          const float d = glm::dot(q, n);
          const glm::vec3 radial = q - n * d;
          const float r = glm::length(radial);
          if (r > c.radius * 1.6f || d <= -c.radius * 0.005f) continue;
          p -= n * (d + c.radius * 0.005f);
          ++stats.bonePointsClamped;
        }
      report(("across the " + std::string(slotName(c.neighbour)) + " cut").c_str());
    }
  }

  // A bone vertex asks the ring vertices within this many of the ring's angular steps (2 pi / K)
  // of its direction to reach it; on a flat ring (Builder::flatRings) only the two either side of
  // it, as a flat ring's vertices bunch in angle: a crocodile's toes at the paw's edges asked the
  // vertices over the paw's top to reach out to them, and the spread round the ring blew the paw's
  // sides out three times its width.
  static constexpr float kRingWindow = 2.2f, kFlatRingWindow = 1.0f;

  // How far ring `f`'s vertex k must reach for bone vertex p (0: p is not this ring's).
  void needFor(const FitRing& f, const RingBasis& basis, const glm::vec3& p, const std::vector<float>& angle,
               std::vector<float>& need) const {
    const std::size_t K = f.loop.size();
    const glm::vec3 q = p - f.frame.centre;
    const float ax = glm::dot(q, basis.tangent);
    const int other = ax >= 0 ? f.next : f.prev;
    float t = 0, spacing = f.reach;
    if (other >= 0) {
      spacing = std::fabs(glm::dot(b.fit[static_cast<std::size_t>(other)].frame.centre - f.frame.centre, basis.tangent));
      t = spacing > 1e-6f ? std::fabs(ax) / spacing : 1.0f;
      if (t >= 0.999f) return;
    } else if (std::fabs(ax) > f.reach) {
      return;
    }
    const glm::vec3 rq = q - basis.tangent * ax;
    const float rp = glm::length(rq);
    const float ap = std::atan2(glm::dot(rq, basis.side), glm::dot(rq, basis.up));
    for (std::size_t k = 0; k < K; ++k) {
      float da = std::fabs(ap - angle[k]);
      if (da > 3.14159265f) da = 2 * 3.14159265f - da;
      if (da > (b.flatRings ? kFlatRingWindow : kRingWindow) * 3.14159265f / static_cast<float>(K)) continue;
      const float want = (rp * 1.06f + 0.0015f) / std::max(std::cos(da), 0.5f);
      // Against a free neighbour both rings take the bone; against a fixed border ring
      // this ring takes more, so the blend between them still clears the bone.
      float w = want;
      if (other >= 0) {
        const FitRing& o = b.fit[static_cast<std::size_t>(other)];
        if (o.loop.size() == K && fixed[o.loop[k]]) {
          const float ro = radiusAt(o, k);
          const float tt = std::min(t, 0.5f);
          w = std::min((want - tt * ro) / (1 - tt), want * 1.6f);
        }
      }
      need[k] = std::max(need[k], w);
    }
  }

  // Ring `f` widened to what its bones need, each widening spread to the ring neighbours so no
  // single vertex spikes out (and twists).
  void widenRing(const FitRing& f) {
    const RingBasis basis = ringBasis(f.frame);
    const auto K = f.loop.size();
    if (K < 3) return;
    std::vector<float> angle(K), radius(K);
    for (std::size_t k = 0; k < K; ++k) {
      const glm::vec3 q = m.positions[f.loop[k]] - f.frame.centre;
      angle[k] = std::atan2(glm::dot(q, basis.side), glm::dot(q, basis.up));
      radius[k] = radiusAt(f, k);
    }
    std::vector<float> need(radius);
    for (const Bone& bone : bones)
      for (const glm::vec3& p : bone.mesh.positions) needFor(f, basis, p, angle, need);
    // The widening spread round the ring: as a scale, or on a flat ring (whose radii differ
    // several times over) as metres, so a vertex over the paw's top widened for a toe does not
    // scale the paw's edge beside it.
    std::vector<float> scale(K, 1.0f);
    for (std::size_t k = 0; k < K; ++k)
      if (radius[k] > 1e-6f) scale[k] = b.flatRings ? std::max(0.0f, need[k] - radius[k]) : std::max(1.0f, need[k] / radius[k]);
    const float none = b.flatRings ? 0.0f : 1.0f;
    for (int sweep = 0; sweep < 3; ++sweep) {
      std::vector<float> next = scale;
      for (std::size_t k = 0; k < K; ++k) {
        const float nb = std::max(scale[(k + 1) % K], scale[(k + K - 1) % K]);
        next[k] = std::max(scale[k], none + 0.7f * (nb - none));
      }
      scale = next;
    }
    for (std::size_t k = 0; k < K; ++k) need[k] = b.flatRings ? radius[k] + scale[k] : radius[k] * scale[k];
    for (std::size_t k = 0; k < K; ++k) {
      // A claw's base on the ring stays: widened under its lump, it folded the lump's wall.
      if (fixed[f.loop[k]] || shaped[f.loop[k]] || need[k] <= radius[k] || radius[k] < 1e-6f) continue;
      glm::vec3& v = m.positions[f.loop[k]];
      const glm::vec3 q = v - f.frame.centre;
      const float ax = glm::dot(q, basis.tangent);
      const glm::vec3 rq = q - basis.tangent * ax;
      v = f.frame.centre + basis.tangent * ax + rq * (need[k] / radius[k]);
    }
  }

  // 2. Rings widen wherever a bone vertex between them and their neighbours reaches past the
  // skin there (the skin between two rings is taken as their linear blend), then fade along
  // their tubes.
  void widenRings() {
    std::vector<std::vector<float>> startRadius(b.fit.size());
    for (std::size_t i = 0; i < b.fit.size(); ++i)
      for (std::size_t k = 0; k < b.fit[i].loop.size(); ++k) startRadius[i].push_back(radiusAt(b.fit[i], k));
    for (int pass = 0; pass < 2; ++pass)
      for (const FitRing& f : b.fit) widenRing(f);
    fadeAlongTubes(b, startRadius, [&](const FitRing& f, std::size_t k) { return radiusAt(f, k); }, fixed, shaped);
    mirrored();
  }

  // A trunk part's wall passes inside the bones of the limbs on its sockets (keepOut): a knee
  // tucked into the flank (a bull's stifle, an eagle's knee) or a humerus's head beside the
  // shoulder's socket would otherwise lie inside both the limb's skin and the trunk's, and the
  // welded surface would cover it twice (outside, by a ray's parity). Each ring stays this share
  // of such a bone vertex's distance from its axis, less kKeepOutGap metres of skin.
  static constexpr float kKeepOutInset = 0.94f;
  static constexpr float kKeepOutGap = 0.002f;
  // Rounds of narrowing (each ring takes what the bone vertices still inside ask for).
  static constexpr int kKeepOutRounds = 6;
  std::vector<glm::vec3> keepOut;

  // How far in ring `f`'s vertex k must stay for a limb's bone vertex p (limit lowered; p not
  // between this ring and a neighbour: unchanged).
  void limitFor(const FitRing& f, const RingBasis& basis, const glm::vec3& p, const std::vector<float>& angle,
                std::vector<float>& limit) const {
    const std::size_t K = f.loop.size();
    const glm::vec3 q = p - f.frame.centre;
    const float ax = glm::dot(q, basis.tangent);
    const int other = ax >= 0 ? f.next : f.prev;
    float t = 0;
    if (other >= 0) {
      const float spacing = std::fabs(glm::dot(b.fit[static_cast<std::size_t>(other)].frame.centre - f.frame.centre, basis.tangent));
      t = spacing > 1e-6f ? std::fabs(ax) / spacing : 1.0f;
      if (t >= 0.999f) return;
    } else if (std::fabs(ax) > f.reach) {
      return;
    }
    const glm::vec3 rq = q - basis.tangent * ax;
    const float rp = glm::length(rq);
    const float ap = std::atan2(glm::dot(rq, basis.side), glm::dot(rq, basis.up));
    const float want = std::max(rp * kKeepOutInset - kKeepOutGap, 0.0f);
    for (std::size_t k = 0; k < K; ++k) {
      float da = std::fabs(ap - angle[k]);
      if (da > 3.14159265f) da = 2 * 3.14159265f - da;
      if (da > 2.2f * 3.14159265f / static_cast<float>(K)) continue;
      // Against a fixed border ring this ring goes further in, so the blend between them passes
      // inside the bone too (down to half the bone's distance).
      float w = want;
      if (other >= 0) {
        const FitRing& o = b.fit[static_cast<std::size_t>(other)];
        if (o.loop.size() == K && fixed[o.loop[k]]) {
          const float tt = std::min(t, 0.5f);
          w = std::max((want - tt * radiusAt(o, k)) / (1 - tt), 0.5f * want);
        }
      }
      limit[k] = std::min(limit[k], w);
    }
  }

  // Ring `f` narrowed to what the limb's bone vertices `pts` ask for, each narrowing spread to
  // the ring neighbours so no single vertex dents in.
  void narrowRing(const FitRing& f, const std::vector<glm::vec3>& pts) {
    const RingBasis basis = ringBasis(f.frame);
    const auto K = f.loop.size();
    if (K < 3) return;
    std::vector<float> angle(K), radius(K);
    for (std::size_t k = 0; k < K; ++k) {
      const glm::vec3 q = m.positions[f.loop[k]] - f.frame.centre;
      angle[k] = std::atan2(glm::dot(q, basis.side), glm::dot(q, basis.up));
      radius[k] = radiusAt(f, k);
    }
    std::vector<float> limit(radius);
    for (const glm::vec3& p : pts) limitFor(f, basis, p, angle, limit);
    std::vector<float> scale(K, 1.0f);
    for (std::size_t k = 0; k < K; ++k)
      if (radius[k] > 1e-6f) scale[k] = std::min(1.0f, limit[k] / radius[k]);
    for (int sweep = 0; sweep < 3; ++sweep) {
      std::vector<float> next = scale;
      for (std::size_t k = 0; k < K; ++k) {
        const float nb = std::min(scale[(k + 1) % K], scale[(k + K - 1) % K]);
        next[k] = std::min(scale[k], 1.0f - 0.7f * (1.0f - nb));
      }
      scale = next;
    }
    for (std::size_t k = 0; k < K; ++k) {
      if (fixed[f.loop[k]] || shaped[f.loop[k]] || scale[k] >= 1.0f) continue;
      glm::vec3& v = m.positions[f.loop[k]];
      const glm::vec3 q = v - f.frame.centre;
      const float ax = glm::dot(q, basis.tangent);
      v = f.frame.centre + basis.tangent * ax + (q - basis.tangent * ax) * scale[k];
    }
  }

  // 2b. The wall drawn in, ring by ring, until no limb bone vertex is inside it.
  void keepOutOfLimbs() {
    for (int round = 0; round < kKeepOutRounds && !keepOut.empty(); ++round) {
      const TriMesh closed = capBorders(m, loops);
      const auto outside = pointsOutside(closed, keepOut);
      std::vector<bool> out(keepOut.size(), false);
      for (std::uint32_t i : outside) out[i] = true;
      std::vector<glm::vec3> in;
      for (std::size_t i = 0; i < keepOut.size(); ++i)
        if (!out[i]) in.push_back(keepOut[i]);
      if (in.empty()) break;
      std::vector<std::vector<float>> startRadius(b.fit.size());
      for (std::size_t i = 0; i < b.fit.size(); ++i)
        for (std::size_t k = 0; k < b.fit[i].loop.size(); ++k) startRadius[i].push_back(radiusAt(b.fit[i], k));
      for (const FitRing& f : b.fit) narrowRing(f, in);
      fadeAlongTubes(b, startRadius, [&](const FitRing& f, std::size_t k) { return radiusAt(f, k); }, fixed, shaped, true);
      mirrored();
      untangle();
    }
  }

  // Folded quads (from sockets or pushes) are untangled within the surface.
  static constexpr int kUntangleFreeFirst = 4;
  void untangle() {
    for (int u = 0; u < 8; ++u) {
      const auto folded = degenerateQuads(m);
      if (folded.empty()) break;
      std::vector<std::uint32_t> movable;
      // A fold among vertices placed one by one (an eagle's lifted toe rims, a bat's thumb; no
      // claw lump since paws hold their digits) is relaxed too once the free vertices around it
      // have had kUntangleFreeFirst rounds.
      const bool evenShaped = u >= kUntangleFreeFirst;
      for (std::uint32_t q : folded)
        for (std::uint32_t v : m.quads[q])
          if (!fixed[v] && (evenShaped || !shaped[v])) movable.push_back(v);
      const auto ring = vertexNeighbourhood(m, movable, 1 + u / 2);
      for (std::uint32_t v : ring)
        if (!fixed[v] && !shaped[v]) movable.push_back(v);
      std::sort(movable.begin(), movable.end());
      movable.erase(std::unique(movable.begin(), movable.end()), movable.end());
      RelaxOptions ro;
      ro.iterations = 4 + 2 * u;
      ro.weight = 0.5f;
      relaxVertices(m, movable, ro);
      mirrored();
    }
  }

  // The three nearest free vertices move out along their direction from the centroid past p.
  void pushOutPast(const glm::vec3& p) {
    std::vector<std::pair<float, std::uint32_t>> near;
    for (std::uint32_t v = 0; v < m.positions.size(); ++v)
      if (!fixed[v] && !shaped[v]) near.push_back({glm::length(m.positions[v] - p), v});
    std::partial_sort(near.begin(), near.begin() + std::min<std::size_t>(3, near.size()), near.end());
    for (std::size_t j = 0; j < std::min<std::size_t>(3, near.size()); ++j) {
      glm::vec3& v = m.positions[near[j].second];
      const glm::vec3 dir = glm::normalize(v - centroid);
      const float need = glm::dot(p - centroid, dir) * 1.05f + 0.002f;
      const float have = glm::dot(v - centroid, dir);
      if (need > have) v += dir * (need - have);
    }
    ++stats.bonePointsPushed;
  }

  // 3. Whatever is still outside: push the nearest free skin vertices out past it.
  void pushOutRemaining() {
    std::vector<glm::vec3> pts;
    for (const Bone& bone : bones) pts.insert(pts.end(), bone.mesh.positions.begin(), bone.mesh.positions.end());
    centroid = glm::vec3(0);
    for (const glm::vec3& p : m.positions) centroid += p;
    centroid /= static_cast<float>(std::max<std::size_t>(m.positions.size(), 1));
    for (int iter = 0; iter < 12; ++iter) {
      untangle();
      const TriMesh closed = capBorders(m, loops);
      const auto outside = pointsOutside(closed, pts);
      if (outside.empty()) break;
      // A centre part's bones are symmetric: each push is made on both sides, so that keeping
      // the part mirrored does not halve it.
      for (std::uint32_t i : outside) {
        pushOutPast(pts[i]);
        if (centre) pushOutPast({-pts[i].x, pts[i].y, pts[i].z});
      }
      mirrored();
    }
    untangle();  // the last round's pushes may have folded a quad
  }

  // A strongly bent quad is split along its other diagonal (its first vertex moves on by one):
  // the same quad, the triangle pair that does not fold.
  void splitBentQuads() {
    for (std::uint32_t q : degenerateQuads(m)) {
      auto& f = m.quads[q];
      const std::array<std::uint32_t, 4> old = f;
      f = {old[1], old[2], old[3], old[0]};
      QuadMesh one;
      one.positions = m.positions;
      one.quads = {f};
      if (!degenerateQuads(one).empty()) f = old;
    }
  }

  // 4. A bone vertex the skin could not reach (right at a border ring) moves towards the axis of
  // its nearest ring instead.
  void pullStrayBones() {
    const TriMesh closed = capBorders(m, loops);
    for (Bone& bone : bones)
      for (glm::vec3& p : bone.mesh.positions) {
        if (pointInside(closed, p)) continue;
        const FitRing* best = nullptr;
        float bestD = 1e30f;
        for (const FitRing& f : b.fit) {
          const float d = glm::length(p - f.frame.centre);
          if (d < bestD) {
            bestD = d;
            best = &f;
          }
        }
        if (best) {  // a part without rings (a bat's hand) goes straight to its centroid
          const RingBasis basis = ringBasis(best->frame);
          const glm::vec3 axisPoint = best->frame.centre + basis.tangent * glm::dot(p - best->frame.centre, basis.tangent);
          for (int k = 0; k < 8 && !pointInside(closed, p); ++k) p = axisPoint + (p - axisPoint) * 0.85f;
        }
        for (int k = 0; k < 12 && !pointInside(closed, p); ++k) p = centroid + (p - centroid) * 0.92f;
        ++stats.bonePointsClamped;
      }
    report("outside the skin");
  }
};

}  // namespace

void enclose(Builder& b, Slot slot, std::vector<Bone>& bones, SkinStats& stats, const std::vector<glm::vec3>& keepOut) {
  Fitting fit(b, slot, bones, stats);
  fit.keepOut = keepOut;
  fit.keepBonesBehindCuts();
  fit.widenRings();
  fit.keepOutOfLimbs();
  fit.pushOutRemaining();
  fit.splitBentQuads();
  fit.pullStrayBones();
}

}  // namespace bm::builder::skin_detail
