#include "engine/builder/bone_shapes.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace bm::builder {
namespace {

constexpr float kPi = 3.14159265358979f;

std::vector<std::uint32_t> ringOf(const Loft& l, std::size_t r) { return l.rings[r]; }

// Binds each vertex to the joint whose anchor (a point along the bone) is nearest in parameter
// t along a -> b: t < lo -> first joint, t > hi -> third, else second.
std::vector<std::uint8_t> bindAlong(const TriMesh& m, const glm::vec3& a, const glm::vec3& b,
                                    float lo, float hi) {
  std::vector<std::uint8_t> out;
  out.reserve(m.positions.size());
  const glm::vec3 d = b - a;
  const float len2 = std::max(glm::dot(d, d), 1e-12f);
  for (const glm::vec3& p : m.positions) {
    const float t = glm::dot(p - a, d) / len2;
    out.push_back(t < lo ? 0 : (t > hi ? 2 : 1));
  }
  return out;
}

}  // namespace

glm::vec3 perpendicularTowards(const glm::vec3& axis, const glm::vec3& preferred) {
  const glm::vec3 a = glm::normalize(axis);
  glm::vec3 p = preferred - a * glm::dot(preferred, a);
  if (glm::dot(p, p) < 1e-8f) {
    const glm::vec3 alt = std::fabs(a.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
    p = alt - a * glm::dot(alt, a);
  }
  return glm::normalize(p);
}

void appendMesh(TriMesh& a, const TriMesh& b) {
  const auto base = static_cast<std::uint32_t>(a.positions.size());
  a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
  for (const auto& t : b.triangles) a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

Loft loft(const std::vector<LoftSection>& sections, int sides) {
  Loft out;
  TriMesh& m = out.mesh;
  for (const LoftSection& s : sections) {
    std::vector<std::uint32_t> ring;
    const glm::vec3 side = glm::normalize(s.side);
    const glm::vec3 up = glm::normalize(s.up);
    for (int k = 0; k < sides; ++k) {
      const float th = 2 * kPi * static_cast<float>(k) / static_cast<float>(sides);
      float c = std::cos(th), sn = std::sin(th);
      // Condyles: pinch the middle of the top and bottom so two lobes stand side by side.
      float r = 1.0f - s.lobe * std::fabs(c) * 0.0f + s.lobe * (c * c - 0.5f);
      ring.push_back(static_cast<std::uint32_t>(m.positions.size()));
      m.positions.push_back(s.centre + side * (c * s.halfWidth * r) + up * (sn * s.halfHeight * r));
    }
    out.rings.push_back(std::move(ring));
  }
  const glm::vec3 t = sections.back().centre - sections.front().centre;
  const glm::vec3 sideUp = glm::cross(glm::normalize(sections.front().side), glm::normalize(sections.front().up));
  const bool flip = glm::dot(sideUp, t) < 0;
  auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (flip) m.triangles.push_back({a, c, b});
    else m.triangles.push_back({a, b, c});
  };
  const auto n = static_cast<std::uint32_t>(sides);
  for (std::size_t r = 0; r + 1 < out.rings.size(); ++r) {
    const auto& A = out.rings[r];
    const auto& B = out.rings[r + 1];
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t k1 = (k + 1) % n;
      tri(A[k], A[k1], B[k1]);
      tri(A[k], B[k1], B[k]);
    }
  }
  const glm::vec3 dir = glm::length(t) > 1e-9f ? glm::normalize(t) : glm::vec3(0, 0, 1);
  const LoftSection& s0 = sections.front();
  const LoftSection& s1 = sections.back();
  out.firstPole = static_cast<std::uint32_t>(m.positions.size());
  m.positions.push_back(s0.centre - dir * (0.4f * std::min(s0.halfWidth, s0.halfHeight)));
  out.lastPole = static_cast<std::uint32_t>(m.positions.size());
  m.positions.push_back(s1.centre + dir * (0.4f * std::min(s1.halfWidth, s1.halfHeight)));
  const auto& F = out.rings.front();
  const auto& L = out.rings.back();
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t k1 = (k + 1) % n;
    tri(out.firstPole, F[k1], F[k]);
    tri(out.lastPole, L[k], L[k1]);
  }
  return out;
}

Bone longBone(const std::string& name, const glm::vec3& a, const glm::vec3& b, float dp, float ds,
              float dd, const glm::vec3& lateral, LongBoneEnd end) {
  const glm::vec3 axis = b - a;
  const float len = glm::length(axis);
  const glm::vec3 dir = axis / std::max(len, 1e-9f);
  const glm::vec3 side = perpendicularTowards(dir, lateral);
  const glm::vec3 up = glm::cross(dir, side);
  struct P { float t, r, lobe; };
  const float rp = dp / 2, rs = ds / 2, rd = dd / 2;
  std::vector<P> prof;
  switch (end) {
    case LongBoneEnd::Knob:
      prof = {{0.0f, 0.55f * rp, 0}, {0.04f, 0.92f * rp, 0}, {0.1f, rp, 0}, {0.22f, 1.1f * rs, 0},
              {0.5f, rs, 0}, {0.78f, 1.1f * rs, 0}, {0.9f, rd, 0.35f}, {0.96f, 0.9f * rd, 0.35f},
              {1.0f, 0.5f * rd, 0.2f}};
      break;
    case LongBoneEnd::Claw:
      prof = {{0.0f, 0.55f * rp, 0}, {0.08f, rp, 0}, {0.35f, 0.8f * rp, 0}, {0.7f, 0.45f * rp, 0},
              {1.0f, 0.12f * rp, 0}};
      break;
    case LongBoneEnd::Hoof:
      prof = {{0.0f, 0.6f * rp, 0}, {0.1f, rp, 0}, {0.55f, 1.35f * rp, 0}, {0.92f, 1.5f * rp, 0},
              {1.0f, 1.2f * rp, 0}};
      break;
    case LongBoneEnd::Nail:
      prof = {{0.0f, 0.55f * rp, 0}, {0.1f, rp, 0}, {0.6f, 0.75f * rp, 0}, {0.92f, 0.7f * rp, 0},
              {1.0f, 0.4f * rp, 0}};
      break;
  }
  std::vector<LoftSection> secs;
  for (const P& p : prof) {
    LoftSection s;
    s.centre = a + axis * p.t;
    if (end == LongBoneEnd::Claw) s.centre -= up * (0.35f * rp * p.t * p.t);  // the claw curls down
    s.side = side;
    s.up = up;
    s.halfWidth = p.r * (1 + p.lobe * 0.3f);
    s.halfHeight = end == LongBoneEnd::Claw ? p.r * 1.25f : p.r;
    if (end == LongBoneEnd::Hoof) s.halfHeight = p.r * 0.8f;
    s.lobe = p.lobe;
    secs.push_back(s);
  }
  const int sides = 8;
  Loft l = loft(secs, sides);
  Bone bone;
  bone.name = name;
  const std::size_t last = l.rings.size() - 1;
  const std::size_t mid = l.rings.size() / 2;
  bone.joints.push_back({"proximal", ringOf(l, 0)});
  bone.joints.push_back({"shaft", ringOf(l, mid)});
  bone.joints.push_back({"distal", ringOf(l, last)});
  bone.joints.push_back({"proximalAlign1", {l.rings[1][0]}});
  bone.joints.push_back({"proximalAlign2", {l.rings[1][sides / 4]}});
  bone.joints.push_back({"distalAlign1", {l.rings[last - 1][0]}});
  bone.joints.push_back({"distalAlign2", {l.rings[last - 1][sides / 4]}});
  bone.binding = bindAlong(l.mesh, a, b, 0.2f, 0.8f);
  bone.jointDiameters = {{"proximal", dp}, {"distal", dd}};
  bone.mesh = std::move(l.mesh);
  return bone;
}

namespace {

// A box-like tapered prism from base to top (4 sides), as a loft of two sections.
TriMesh prism(const glm::vec3& base, const glm::vec3& top, const glm::vec3& side, float w0,
              float h0, float w1, float h1) {
  LoftSection a, b;
  a.centre = base;
  b.centre = top;
  const glm::vec3 dir = glm::normalize(top - base);
  const glm::vec3 s = perpendicularTowards(dir, side);
  const glm::vec3 u = glm::cross(dir, s);
  a.side = b.side = s;
  a.up = b.up = u;
  a.halfWidth = w0;
  a.halfHeight = h0;
  b.halfWidth = w1;
  b.halfHeight = h1;
  return loft({a, b}, 4).mesh;
}

}  // namespace

Bone vertebra(const std::string& name, const glm::vec3& c, const glm::vec3& cranial,
              const glm::vec3& dorsalHint, float length, float diameter, float spineHeight,
              float transverse, float lean) {
  const glm::vec3 t = glm::normalize(cranial);
  const glm::vec3 dorsal = perpendicularTowards(t, dorsalHint);
  const glm::vec3 side = glm::cross(dorsal, t);
  const float r = diameter / 2;
  const float h = length * 0.45f;
  const glm::vec3 front = c + t * h, back = c - t * h;
  std::vector<LoftSection> secs;
  const float prof[4][2] = {{0.0f, 0.85f}, {0.15f, 1.0f}, {0.85f, 1.0f}, {1.0f, 0.85f}};
  for (const auto& p : prof) {
    LoftSection s;
    s.centre = front + (back - front) * p[0];
    s.side = side;
    s.up = dorsal;
    s.halfWidth = r * p[1];
    s.halfHeight = r * p[1] * 0.9f;
    secs.push_back(s);
  }
  Loft l = loft(secs, 8);
  Bone bone;
  bone.name = name;
  bone.joints.push_back({"front", l.rings[0]});
  std::vector<std::uint32_t> mid = l.rings[1];
  mid.insert(mid.end(), l.rings[2].begin(), l.rings[2].end());
  bone.joints.push_back({"mid", mid});
  bone.joints.push_back({"back", l.rings[3]});
  TriMesh m = std::move(l.mesh);
  bone.binding = bindAlong(m, front, back, 0.2f, 0.8f);
  const auto before = m.positions.size();
  if (spineHeight > 0.05f * r) {
    appendMesh(m, prism(c + dorsal * (0.7f * r), c + dorsal * (r + spineHeight) - t * (lean * spineHeight),
                        side, 0.18f * r, 0.35f * length, 0.12f * r, 0.2f * length));
  }
  if (transverse > 0.05f * r) {
    for (float sg : {1.0f, -1.0f})
      appendMesh(m, prism(c + side * (sg * 0.7f * r) + dorsal * (0.2f * r),
                          c + side * (sg * (r + transverse)) + dorsal * (0.1f * r), t, 0.25f * length,
                          0.15f * r, 0.15f * length, 0.1f * r));
  }
  bone.binding.resize(m.positions.size(), 1);
  (void)before;
  bone.mesh = std::move(m);
  bone.jointDiameters = {{"front", diameter}, {"back", diameter}};
  return bone;
}

Bone rib(const std::string& name, const std::vector<glm::vec3>& path, float diameter,
         const glm::vec3& sideHint) {
  std::vector<LoftSection> secs;
  const std::size_t n = path.size();
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec3 tan = glm::normalize(path[std::min(i + 1, n - 1)] - path[i == 0 ? 0 : i - 1]);
    LoftSection s;
    s.centre = path[i];
    s.side = perpendicularTowards(tan, sideHint);
    s.up = glm::cross(tan, s.side);
    const float f = static_cast<float>(i) / static_cast<float>(n - 1);
    const float r = diameter / 2 * (1.0f - 0.35f * f) * (i == 0 || i + 1 == n ? 0.8f : 1.0f);
    s.halfWidth = r * 0.6f;  // ribs are flat bands
    s.halfHeight = r * 1.2f;
    secs.push_back(s);
  }
  Loft l = loft(secs, 6);
  Bone bone;
  bone.name = name;
  bone.joints.push_back({"head", l.rings.front()});
  bone.joints.push_back({"mid", l.rings[l.rings.size() / 2]});
  bone.joints.push_back({"tip", l.rings.back()});
  // Rings in thirds; poles with their end.
  for (std::size_t r = 0; r < l.rings.size(); ++r) (void)r;
  bone.binding.assign(l.mesh.positions.size(), 1);
  const std::size_t third = l.rings.size() / 3;
  for (std::size_t r = 0; r < l.rings.size(); ++r)
    for (std::uint32_t v : l.rings[r]) bone.binding[v] = r < third ? 0 : (r >= l.rings.size() - third ? 2 : 1);
  bone.binding[l.firstPole] = 0;
  bone.binding[l.lastPole] = 2;
  bone.jointDiameters = {{"head", diameter}, {"tip", diameter * 0.65f}};
  bone.mesh = std::move(l.mesh);
  return bone;
}

Bone sternum(const std::string& name, const glm::vec3& front, const glm::vec3& back, float d,
             const glm::vec3& ventral, float keel) {
  const glm::vec3 dir = glm::normalize(back - front);
  const glm::vec3 down = perpendicularTowards(dir, ventral);
  const glm::vec3 side = glm::cross(down, dir);
  std::vector<LoftSection> secs;
  const int segs = 6;
  for (int i = 0; i <= segs * 2; ++i) {
    LoftSection s;
    s.centre = front + (back - front) * (static_cast<float>(i) / (segs * 2));
    s.side = side;
    s.up = down;
    // Sternebrae: alternating thick bodies and thin joints.
    const float r = d / 2 * ((i % 2 == 0) ? 0.75f : 1.0f) * (i == 0 || i == segs * 2 ? 0.7f : 1.0f);
    s.halfWidth = r * 1.3f;
    s.halfHeight = r;
    secs.push_back(s);
  }
  Loft l = loft(secs, 6);
  TriMesh m = std::move(l.mesh);
  Bone bone;
  bone.name = name;
  bone.joints.push_back({"front", l.rings.front()});
  bone.joints.push_back({"back", l.rings.back()});
  bone.binding.clear();
  const float len = glm::length(back - front);
  for (const glm::vec3& p : m.positions)
    bone.binding.push_back(glm::dot(p - front, dir) < len / 2 ? 0 : 1);
  if (keel > 0) {
    // The keel: a thin blade hanging below the body, deepest near the front.
    LoftSection a, b, c;
    a.side = b.side = c.side = side;
    a.up = b.up = c.up = down;
    a.centre = front + dir * (0.05f * len) + down * (0.3f * keel);
    b.centre = front + dir * (0.35f * len) + down * (0.55f * keel);
    c.centre = back - dir * (0.05f * len) + down * (0.2f * keel);
    a.halfWidth = b.halfWidth = c.halfWidth = d * 0.12f;
    a.halfHeight = 0.3f * keel;
    b.halfHeight = 0.5f * keel;
    c.halfHeight = 0.2f * keel;
    TriMesh k = loft({a, b, c}, 4).mesh;
    for (const glm::vec3& p : k.positions) bone.binding.push_back(glm::dot(p - front, dir) < len / 2 ? 0 : 1);
    appendMesh(m, k);
  }
  bone.jointDiameters = {{"front", d}, {"back", d}};
  bone.mesh = std::move(m);
  return bone;
}

Bone scapula(const std::string& name, const glm::vec3& glenoid, const glm::vec3& dorsal,
             const glm::vec3& across, const glm::vec3& outward, float width, float thick) {
  const glm::vec3 axis = dorsal - glenoid;
  const glm::vec3 dir = glm::normalize(axis);
  const glm::vec3 ac = perpendicularTowards(dir, across);
  const glm::vec3 out = glm::normalize(glm::cross(dir, ac)) *
                        (glm::dot(glm::cross(dir, ac), outward) >= 0 ? 1.0f : -1.0f);
  // Blade outline: the glenoid cup, a narrow neck, then a fan to the dorsal border.
  const float prof[6][3] = {{0.0f, 0.22f, 2.2f}, {0.08f, 0.26f, 2.0f}, {0.2f, 0.2f, 1.2f},
                            {0.55f, 0.42f, 1.0f}, {0.9f, 0.5f, 0.9f}, {1.0f, 0.45f, 0.8f}};
  std::vector<LoftSection> secs;
  for (const auto& p : prof) {
    LoftSection s;
    s.centre = glenoid + axis * p[0];
    s.side = ac;
    s.up = out;
    s.halfWidth = width * p[1];
    s.halfHeight = thick * 0.5f * p[2];
    secs.push_back(s);
  }
  Loft l = loft(secs, 8);
  Bone bone;
  bone.name = name;
  bone.joints.push_back({"dorsal", l.rings.back()});
  bone.joints.push_back({"shaft", l.rings[3]});
  bone.joints.push_back({"glenoid", l.rings[0]});
  bone.joints.push_back({"glenoidAlign1", {l.rings[1][0]}});
  bone.joints.push_back({"glenoidAlign2", {l.rings[1][4]}});
  TriMesh m = std::move(l.mesh);
  for (const glm::vec3& p : m.positions) {
    const float t = glm::dot(p - glenoid, dir) / std::max(glm::length(axis), 1e-9f);
    bone.binding.push_back(t > 0.75f ? 0 : (t < 0.25f ? 2 : 1));
  }
  // The spine: a ridge on the outer face, rising from the neck to the dorsal border.
  LoftSection a, b;
  a.centre = glenoid + axis * 0.22f + out * (thick * 0.8f);
  b.centre = glenoid + axis * 0.95f + out * (thick * 0.5f + width * 0.12f);
  a.side = b.side = out;
  a.up = b.up = ac;
  a.halfWidth = thick * 0.9f;
  b.halfWidth = width * 0.12f;
  a.halfHeight = b.halfHeight = thick * 0.35f;
  TriMesh ridge = loft({a, b}, 4).mesh;
  for (std::size_t i = 0; i < ridge.positions.size(); ++i) bone.binding.push_back(1);
  appendMesh(m, ridge);
  bone.jointDiameters = {{"glenoid", width * 0.5f}, {"dorsal", width}};
  bone.mesh = std::move(m);
  return bone;
}

Bone pelvis(const std::string& name, const glm::vec3& acet, const glm::vec3& crest,
            const glm::vec3& ischium, const glm::vec3& pubis, float blade, float cup) {
  TriMesh half;
  std::vector<std::uint8_t> bind;  // 0 centre, 1 sacral, 2 acetabulum (left; right = 3)
  std::vector<std::uint32_t> cupVerts, crestVerts, pubisVerts;
  auto add = [&](const Loft& l, std::uint8_t joint, std::vector<std::uint32_t>* endRing, bool last) {
    const auto base = static_cast<std::uint32_t>(half.positions.size());
    if (endRing)
      for (std::uint32_t v : (last ? l.rings.back() : l.rings.front())) endRing->push_back(v + base);
    appendMesh(half, l.mesh);
    bind.resize(half.positions.size(), joint);
  };
  const glm::vec3 lateral(1, 0, 0);
  {  // ilium: a wide blade, flat across the body's side
    const glm::vec3 dir = glm::normalize(crest - acet);
    LoftSection a, b, c;
    a.side = b.side = c.side = perpendicularTowards(dir, glm::cross(lateral, dir));
    a.up = b.up = c.up = glm::cross(dir, a.side);
    a.centre = acet + (crest - acet) * 0.15f;
    b.centre = acet + (crest - acet) * 0.6f;
    c.centre = crest;
    a.halfWidth = blade * 0.3f;
    b.halfWidth = blade * 0.5f;
    c.halfWidth = blade * 0.55f;
    a.halfHeight = b.halfHeight = c.halfHeight = blade * 0.09f;
    add(loft({a, b, c}, 8), 1, &crestVerts, true);
  }
  for (const glm::vec3& end : {ischium, pubis}) {  // ischium and pubis bars
    LoftSection a, b;
    const glm::vec3 dir = glm::normalize(end - acet);
    a.side = b.side = perpendicularTowards(dir, lateral);
    a.up = b.up = glm::cross(dir, a.side);
    a.centre = acet + (end - acet) * 0.2f;
    b.centre = end;
    a.halfWidth = b.halfWidth = blade * 0.12f;
    a.halfHeight = b.halfHeight = blade * 0.2f;
    add(loft({a, b}, 6), 0, end == pubis ? &pubisVerts : nullptr, true);
  }
  {  // acetabulum: a shallow cup facing out, its rim flaring
    LoftSection a, b, c;
    a.side = b.side = c.side = glm::vec3(0, 1, 0);
    a.up = b.up = c.up = glm::vec3(0, 0, 1);
    a.centre = acet - lateral * (cup * 0.5f);
    b.centre = acet - lateral * (cup * 0.15f);
    c.centre = acet;
    a.halfWidth = a.halfHeight = cup * 0.45f;
    b.halfWidth = b.halfHeight = cup * 0.55f;
    c.halfWidth = c.halfHeight = cup * 0.6f;
    add(loft({a, b, c}, 8), 2, &cupVerts, true);
  }
  Bone bone;
  bone.name = name;
  TriMesh m = half;
  const auto n = static_cast<std::uint32_t>(half.positions.size());
  appendMesh(m, mirrored(half));
  bone.binding = bind;
  for (std::uint8_t b : bind) bone.binding.push_back(b == 2 ? 3 : b);
  auto both = [&](const std::vector<std::uint32_t>& v) {
    std::vector<std::uint32_t> r = v;
    for (std::uint32_t i : v) r.push_back(i + n);
    return r;
  };
  std::vector<std::uint32_t> rightCup;
  for (std::uint32_t i : cupVerts) rightCup.push_back(i + n);
  bone.joints.push_back({"centre", both(pubisVerts)});
  bone.joints.push_back({"sacral", both(crestVerts)});
  bone.joints.push_back({"LtAcetabulum", cupVerts});
  bone.joints.push_back({"RtAcetabulum", rightCup});
  bone.jointDiameters = {{"LtAcetabulum", cup}, {"RtAcetabulum", cup}};
  bone.mesh = std::move(m);
  return bone;
}

namespace {

struct SkullStation { float s, w, h, y; };

std::vector<SkullStation> skullStations(const SkullShape& k) {
  const float f = k.cranium;
  const float cw = k.craniumWidth / 2, ch = k.craniumHeight / 2;
  const float sw = k.snoutWidth / 2, sh = k.snoutHeight / 2;
  const float drop = std::max(0.0f, ch - sh) * 0.6f;  // the snout sits lower than the cranium
  return {
      {0.0f, 0.45f * cw, 0.45f * ch, 0.05f * ch},
      {0.25f * f, 0.9f * cw, 0.9f * ch, 0.05f * ch},
      {0.6f * f, cw, ch, 0.0f},
      {0.92f * f, 0.82f * cw, 0.8f * ch, -0.1f * ch + k.stop * 0.3f},
      {f + (1 - f) * 0.25f, std::max(sw, (k.hook > 0 ? kBeakBaseOfCranium : 0.7f) * cw), sh * 1.05f + k.stop * 0.3f, -drop},
      {f + (1 - f) * 0.7f, 0.85f * sw, 0.85f * sh, -drop - k.hook * 0.3f},
      {1.0f, 0.35f * sw, 0.4f * sh, -drop - k.hook},
  };
}

}  // namespace

SkullShape skullShapeOf(const HeadSpec& h) {
  SkullShape k;
  k.length = h.length;
  k.cranium = h.cranium;
  k.craniumWidth = h.craniumWidth;
  k.craniumHeight = h.craniumHeight;
  k.snoutWidth = h.snoutWidth;
  k.snoutHeight = h.snoutHeight;
  k.hook = h.hook;
  k.stop = h.stop;
  k.upright = h.baseAt / kHeadOnTopBaseAt > 0.5f;  // as the layout decides (skeleton.cpp layoutHead)
  return k;
}

Bone skull(const std::string& name, const glm::vec3& rear, const glm::vec3& axisIn,
           const glm::vec3& upIn, const SkullShape& k, const glm::vec3& base, const glm::vec3& baseInward) {
  const glm::vec3 axis = glm::normalize(axisIn);
  const glm::vec3 up = perpendicularTowards(axis, upIn);
  const glm::vec3 side = glm::cross(up, axis);
  std::vector<LoftSection> secs;
  for (const SkullStation& st : skullStations(k)) {
    LoftSection s;
    s.centre = rear + axis * (st.s * k.length) + up * st.y;
    s.side = side;
    s.up = up;
    s.halfWidth = st.w;
    s.halfHeight = st.h;
    secs.push_back(s);
  }
  const int sides = 12;
  Loft l = loft(secs, sides);
  // Orbits: hollow the upper sides at the back of the face.
  for (int k2 : {1, sides / 2 - 1}) {
    glm::vec3& p = l.mesh.positions[l.rings[3][k2]];
    const glm::vec3 c = secs[3].centre;
    p = c + (p - c) * 0.7f;
  }
  Bone bone;
  bone.name = name;
  // The occipital condyles: a small block from inside the cranium's underside out to `base`,
  // where the atlas meets it; its end pole is the base joint, so the joint sits exactly there
  // and nothing of the skull reaches past it towards the neck.
  std::vector<std::uint32_t> baseVerts;
  {
    const glm::vec3 inward = glm::normalize(baseInward);
    LoftSection c0, c1;
    c0.side = c1.side = perpendicularTowards(inward, side);
    c0.up = c1.up = glm::cross(inward, c0.side);
    c0.halfWidth = c1.halfWidth = k.craniumWidth * 0.12f;
    c0.halfHeight = c1.halfHeight = k.craniumWidth * 0.05f;
    c0.centre = base + inward * (0.4f * c0.halfHeight);
    c1.centre = base + inward * (k.craniumWidth * 0.35f);
    const Loft condyles = loft({c0, c1}, 6);
    baseVerts.push_back(condyles.firstPole + static_cast<std::uint32_t>(l.mesh.positions.size()));
    appendMesh(l.mesh, condyles.mesh);
  }
  bone.joints.push_back({"base", baseVerts});
  bone.joints.push_back({"tip", {l.lastPole}});
  for (const glm::vec3& p : l.mesh.positions)
    bone.binding.push_back(glm::dot(p - rear, axis) < k.length * k.cranium ? 0 : 1);
  bone.jointDiameters = {{"base", k.craniumWidth * 0.4f}};
  bone.mesh = std::move(l.mesh);
  return bone;
}

Bone mandible(const std::string& name, const glm::vec3& rear, const glm::vec3& axisIn,
              const glm::vec3& upIn, const SkullShape& k) {
  const glm::vec3 axis = glm::normalize(axisIn);
  const glm::vec3 up = perpendicularTowards(axis, upIn);
  const glm::vec3 side = glm::cross(up, axis);
  const auto st = skullStations(k);
  const float jawS = k.cranium * 0.75f;
  const float low = -k.craniumHeight * 0.45f;
  TriMesh m;
  Bone bone;
  bone.name = name;
  std::vector<std::uint32_t> baseVerts, tipVerts;
  for (float sg : {1.0f, -1.0f}) {
    std::vector<LoftSection> secs;
    const float ts[4] = {jawS, jawS + (1 - jawS) * 0.35f, jawS + (1 - jawS) * 0.75f, 0.97f};
    for (int i = 0; i < 4; ++i) {
      const float s = ts[i];
      // Follow the skull's underside: lateral spread narrowing to the chin.
      float w = 0, y = 0, h = 0;
      for (std::size_t j = 0; j + 1 < st.size(); ++j)
        if (s >= st[j].s && s <= st[j + 1].s) {
          const float u = (s - st[j].s) / std::max(st[j + 1].s - st[j].s, 1e-6f);
          w = st[j].w + (st[j + 1].w - st[j].w) * u;
          h = st[j].h + (st[j + 1].h - st[j].h) * u;
          y = st[j].y + (st[j + 1].y - st[j].y) * u;
        }
      LoftSection sec;
      const float spread0 = k.upright ? kUprightRamusSpread : kRamusSpread;
      const float spread = w * (spread0 - (spread0 - 0.05f) * static_cast<float>(i) / 3.0f);
      sec.centre = rear + axis * (s * k.length) + up * (y - h * 0.75f + (i == 0 ? low * 0.1f : 0.0f)) +
                   side * (sg * spread);
      sec.side = side;
      sec.up = up;
      sec.halfWidth = k.snoutWidth * 0.09f;
      sec.halfHeight = h * (i == 0 ? 0.55f : 0.3f);
      secs.push_back(sec);
    }
    Loft l = loft(secs, 6);
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (std::uint32_t v : l.rings.front()) baseVerts.push_back(v + base);
    for (std::uint32_t v : l.rings.back()) tipVerts.push_back(v + base);
    TriMesh part = std::move(l.mesh);
    if (sg < 0) {
      // The right ramus is built on the other side; the loft winding follows its own frame.
    }
    appendMesh(m, part);
  }
  bone.joints.push_back({"base", baseVerts});
  bone.joints.push_back({"tip", tipVerts});
  for (const glm::vec3& p : m.positions)
    bone.binding.push_back(glm::dot(p - rear, axis) < k.length * (k.cranium + 1) / 2 ? 0 : 1);
  bone.jointDiameters = {{"base", k.snoutHeight * 0.4f}};
  bone.mesh = std::move(m);
  return bone;
}

}  // namespace bm::builder
