#include "engine/text.h"
#include "engine/validate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "engine/bone_names.h"

namespace bm {
namespace {

// Enough to see the pattern, few enough to read: a broken mesh would otherwise yield thousands.
constexpr int kMaxPerCheck = 8;

struct Sink {
  std::vector<PartProblem>& out;
  void mesh(std::string field, std::string message) { out.push_back({PartFile::Mesh, std::move(field), std::move(message)}); }
  void side(std::string field, std::string message) {
    out.push_back({PartFile::Sidecar, std::move(field), std::move(message)});
  }
};

std::string q(std::string_view s) { return "'" + std::string(s) + "'"; }
std::string num(size_t v) { return std::to_string(v); }

std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b) { return (std::uint64_t(a) << 32) | b; }
std::uint64_t undirectedKey(std::uint32_t a, std::uint32_t b) { return a < b ? edgeKey(a, b) : edgeKey(b, a); }

bool withinPartLimit(const glm::vec3& p) {
  return std::fabs(p.x) <= kMaxPartCoordinateMetres && std::fabs(p.y) <= kMaxPartCoordinateMetres &&
         std::fabs(p.z) <= kMaxPartCoordinateMetres;  // false for NaN too
}

std::string coordinateMessage(const glm::vec3& p) {
  return formatPoint(p.x, p.y, p.z) + " is not finite or beyond " + std::to_string(int(kMaxPartCoordinateMetres)) +
         " m from the animal's origin; expected metres";
}

// The first vertex of each mesh past the limit (one problem per mesh is enough to see it).
void checkCoordinates(const PartAsset& part, Sink& s) {
  const std::string slot(slotName(part.slot));
  auto mesh = [&](const std::vector<glm::vec3>& positions, const std::string& field) {
    for (size_t i = 0; i < positions.size(); ++i)
      if (!withinPartLimit(positions[i])) {
        s.mesh(field + ".POSITION[" + num(i) + "]", coordinateMessage(positions[i]));
        return;
      }
  };
  mesh(part.skin.positions, slot + "/skin");
  for (const Bone& b : part.bones) mesh(b.mesh.positions, slot + "/bone/" + b.name);
  for (const Locator& l : part.locators)
    if (!withinPartLimit(l.position)) s.mesh(slot + "/locator/" + l.name + ".translation", coordinateMessage(l.position));
}

// Undirected edge -> number of quads using it (1: open boundary, 2: interior).
std::unordered_map<std::uint64_t, int> checkSkin(const PartAsset& part, Sink& s) {
  const std::string f = std::string(slotName(part.slot)) + "/skin";
  const QuadMesh& m = part.skin;
  std::unordered_map<std::uint64_t, int> undirected;
  if (m.positions.empty()) s.mesh(f + ".POSITION", "the skin has no vertices");
  if (m.quads.empty()) s.mesh(f + ".quads", "the skin has no quads");
  std::unordered_map<std::uint64_t, size_t> directed;
  int bad = 0, orient = 0;
  for (size_t k = 0; k < m.quads.size(); ++k) {
    const auto& qd = m.quads[k];
    std::string qf = f + ".quads[" + num(k) + "]";
    bool inRange = true;
    for (std::uint32_t v : qd) inRange &= v < m.positions.size();
    if (!inRange) {
      if (bad++ < kMaxPerCheck)
        s.mesh(qf, "vertex index out of range; expected < " + num(m.positions.size()) + " (skin vertex count)");
      continue;
    }
    bool distinct = qd[0] != qd[1] && qd[0] != qd[2] && qd[0] != qd[3] && qd[1] != qd[2] && qd[1] != qd[3] &&
                    qd[2] != qd[3];
    if (!distinct) {
      if (bad++ < kMaxPerCheck) s.mesh(qf, "repeats a vertex; a quad needs four distinct vertices");
      continue;
    }
    for (int e = 0; e < 4; ++e) {
      std::uint32_t a = qd[e], b = qd[(e + 1) % 4];
      auto [it, fresh] = directed.emplace(edgeKey(a, b), k);
      if (!fresh && orient++ < kMaxPerCheck)
        s.mesh(qf, "edge " + num(a) + "->" + num(b) + " also runs the same way in quad " + num(it->second) +
                       "; expected consistently oriented faces (counter-clockwise from outside)");
      if (++undirected[undirectedKey(a, b)] == 3 && orient++ < kMaxPerCheck)
        s.mesh(qf, "edge " + num(a) + "-" + num(b) + " is shared by more than two quads; expected a manifold skin");
    }
  }
  return undirected;
}

void checkBorders(const PartAsset& part, const std::unordered_map<std::uint64_t, int>& edges, Sink& s) {
  const std::vector<Slot>& nbrs = neighbours(part.slot);
  std::string expected;
  for (Slot n : nbrs) expected += (expected.empty() ? "" : ", ") + std::string(slotName(n));
  std::set<Slot> seen;
  for (const Border& b : part.borders) {
    std::string f = "borders." + std::string(slotName(b.neighbour));
    if (!seen.insert(b.neighbour).second) {
      s.side(f, "a second border for this neighbour; expected one");
      continue;
    }
    auto kind = borderKind(part.slot, b.neighbour);
    if (!kind) {
      s.side(f, std::string(slotName(b.neighbour)) + " is not a neighbour of " + std::string(slotName(part.slot)) +
                    "; expected borders for exactly: " + expected);
      continue;
    }
    size_t want = static_cast<size_t>(borderVertexCount(*kind));
    if (b.loop.size() != want) {
      s.side(f, num(b.loop.size()) + " vertices; a " + std::string(borderKindName(*kind)) + " border has " +
                    num(want));
      continue;
    }
    bool ok = true;
    std::set<std::uint32_t> used;
    for (size_t i = 0; i < b.loop.size(); ++i) {
      std::uint32_t v = b.loop[i];
      if (v >= part.skin.positions.size()) {
        s.side(f + "[" + num(i) + "]", "vertex " + num(v) + " out of range; expected < " +
                                           num(part.skin.positions.size()) + " (skin vertex count)");
        ok = false;
      } else if (!used.insert(v).second) {
        s.side(f + "[" + num(i) + "]", "vertex " + num(v) + " appears twice; a border loop visits each vertex once");
        ok = false;
      }
    }
    if (!ok) continue;
    for (size_t i = 0; i < b.loop.size(); ++i) {
      std::uint32_t a = b.loop[i], c = b.loop[(i + 1) % b.loop.size()];
      auto it = edges.find(undirectedKey(a, c));
      int count = it == edges.end() ? 0 : it->second;
      std::string ef = f + "[" + num(i) + "]";
      if (count == 0) {
        s.side(ef, "vertices " + num(a) + " and " + num(c) + " are not joined by a skin edge; expected a closed loop of edges");
        break;
      }
      if (count != 1) {
        s.side(ef, "edge " + num(a) + "-" + num(c) + " is inside the skin; expected a loop on its open boundary");
        break;
      }
    }
  }
  for (Slot n : nbrs)
    if (!seen.count(n)) {
      BorderKind k = *borderKind(part.slot, n);
      s.side("borders." + std::string(slotName(n)), "missing; " + std::string(slotName(part.slot)) +
                                                        " borders " + std::string(slotName(n)) + " (a " +
                                                        std::string(borderKindName(k)) + " border of " +
                                                        num(borderVertexCount(k)) + " vertices)");
    }
}

bool isValidTargetName(const std::string& name) {
  if (auto prefix = seriesPrefix(name)) return parseBoneName(std::string(*prefix) + "1").has_value();
  auto n = parseBoneName(name);
  return n && formatBoneName(*n) == name;
}

void checkBone(const PartAsset& part, const Bone& b, Sink& s) {
  const std::string f = "bones." + b.name;
  const std::string mf = std::string(slotName(part.slot)) + "/bone/" + b.name;
  std::string why = checkBoneName(b.name, part.slot);
  if (!why.empty()) s.side(f, why);
  size_t nv = b.mesh.positions.size();
  if (nv == 0) s.mesh(mf + ".POSITION", "the bone mesh has no vertices");
  if (b.mesh.triangles.empty()) s.mesh(mf + ".indices", "the bone mesh has no triangles");
  for (size_t k = 0; k < b.mesh.triangles.size(); ++k) {
    const auto& t = b.mesh.triangles[k];
    if (t[0] >= nv || t[1] >= nv || t[2] >= nv) {
      s.mesh(mf + ".triangles[" + num(k) + "]", "vertex index out of range; expected < " + num(nv));
      break;
    }
  }
  if (b.joints.empty()) s.side(f + ".joints", "no joints; a bone needs at least one deform joint");
  std::set<std::string> names;
  for (size_t i = 0; i < b.joints.size(); ++i) {
    const Joint& j = b.joints[i];
    std::string jf = f + ".joints[" + num(i) + "]";
    if (j.name.empty()) s.side(jf + ".name", "empty joint name");
    if (!names.insert(j.name).second) s.side(jf + ".name", "joint " + q(j.name) + " appears twice");
    if (j.vertices.empty()) s.side(jf + ".vertices", "no vertices; a joint sits at the mean of at least one vertex");
    for (size_t k = 0; k < j.vertices.size(); ++k)
      if (j.vertices[k] >= nv) {
        s.side(jf + ".vertices[" + num(k) + "]", "vertex " + num(j.vertices[k]) + " out of range; expected < " +
                                                     num(nv) + " (the bone mesh's vertex count)");
        break;
      }
  }
  if (b.binding.size() != nv)
    s.side(f + ".binding", num(b.binding.size()) + " entries; expected one per bone mesh vertex (" + num(nv) + ")");
  for (size_t k = 0; k < b.binding.size(); ++k)
    if (b.binding[k] >= b.joints.size()) {
      s.side(f + ".binding[" + num(k) + "]", "joint index " + num(b.binding[k]) + " out of range; expected < " +
                                                 num(b.joints.size()) + " (joint count)");
      break;
    }
  for (const JointDiameter& d : b.jointDiameters) {
    std::string df = f + ".jointDiameters." + d.joint;
    if (!b.findJoint(d.joint)) s.side(df, "no joint named " + q(d.joint) + " on this bone");
    if (!(d.diameter > 0) || !std::isfinite(d.diameter)) s.side(df, "diameter must be > 0 metres");
  }
  for (const BoneTarget& t : b.targets) {
    std::string tf = f + ".targets." + t.bone;
    if (!isValidTargetName(t.bone))
      s.side(tf, q(t.bone) + " is neither a bone name by convention nor a series such as 'Cervical*'");
    int type = static_cast<int>(t.type);
    if (!connectionTypeFromNumber(type)) s.side(tf + ".type", "type " + num(type) + "; expected 1..9");
    if (!t.templateBone.empty()) {
      const Bone* tb = part.findBone(t.templateBone);
      auto tn = parseBoneName(t.templateBone);
      if (!tb)
        s.side(tf + ".template", "template vertebra " + q(t.templateBone) + " is not a bone of this part");
      else if (!tn || boneClass(tn->base) != BoneClass::Vertebra)
        s.side(tf + ".template", q(t.templateBone) + " is not a vertebra; expected a vertebra of this part");
    }
    if (!t.joint.empty() && !b.findJoint(t.joint))
      s.side(tf + ".joint", "no joint named " + q(t.joint) + " on " + q(b.name));
  }
}

void checkLocators(const PartAsset& part, Sink& s) {
  std::set<std::string> seen;
  const std::string prefix = std::string(slotName(part.slot)) + "/locator/";
  for (const Locator& l : part.locators) {
    std::string f = prefix + l.name;
    if (!seen.insert(l.name).second) {
      s.mesh(f, "a second locator of this name");
      continue;
    }
    std::vector<std::string> parts;
    size_t start = 0;
    for (size_t i = 0; i <= l.name.size(); ++i)
      if (i == l.name.size() || l.name[i] == '/') {
        parts.push_back(l.name.substr(start, i - start));
        start = i + 1;
      }
    if (parts.size() == 2 && parts[0] == "frame") {
      if (parts[1] != "pivot" && parts[1] != "lateral" && parts[1] != "cranial")
        s.mesh(f, "frame locator role " + q(parts[1]) + "; expected pivot, lateral or cranial");
    } else if (parts.size() == 3) {
      if (!part.findBone(parts[0]))
        s.mesh(f, "owner " + q(parts[0]) + " is not a bone of this part; expected <Owner>/<ForBone>/<role>");
      if (!isValidTargetName(parts[1]) || seriesPrefix(parts[1]))
        s.mesh(f, q(parts[1]) + " is not a bone name by convention");
      if (parts[2] != "connect" && parts[2] != "align1" && parts[2] != "align2")
        s.mesh(f, "role " + q(parts[2]) + "; expected connect, align1 or align2");
    } else {
      s.mesh(f, "expected 'frame/<role>' or '<Owner>/<ForBone>/<role>'");
    }
  }
}

// The bones an entry side stands for in a part: one bone, or every member of a series.
std::vector<std::string> members(const PartAsset& part, const std::string& entry) {
  if (auto prefix = seriesPrefix(entry)) return expandSeries(*prefix, part.boneNames());
  if (part.findBone(entry)) return {entry};
  return {};
}

void checkConnections(const PartAsset& part, Sink& s) {
  std::set<Slot> seen;
  for (const ConnectionList& list : part.connections) {
    std::string f = "connections." + std::string(slotName(list.in));
    if (!seen.insert(list.in).second) s.side(f, "a second list for this slot; expected one");
    if (!areNeighbours(part.slot, list.in)) {
      s.side(f, std::string(slotName(list.in)) + " is not a neighbour of " + std::string(slotName(part.slot)) +
                    "; connection lists are keyed by neighbour slots");
      continue;
    }
    for (size_t i = 0; i < list.entries.size(); ++i) {
      const BoneConnection& c = list.entries[i];
      std::string ef = f + "[" + num(i) + "]";
      if (!isValidTargetName(c.in)) s.side(ef + ".in", q(c.in) + " is neither a bone name nor a series");
      std::vector<std::string> outs = members(part, c.out);
      if (outs.empty()) {
        s.side(ef + ".out", seriesPrefix(c.out) ? "series " + q(c.out) + " matches no bone of this part"
                                                : q(c.out) + " is not a bone of this part");
        continue;
      }
      for (const std::string& o : outs) {
        const Bone* b = part.findBone(o);
        if (!b->findTarget(c.in))
          s.side("bones." + o + ".targets", "no entry for " + q(c.in) + ", needed by " + ef +
                                                "; expected its connection type");
      }
    }
  }
}

}  // namespace

std::string swapSide(const std::string& name) {
  if (name.compare(0, 2, "Lt") == 0) return "Rt" + name.substr(2);
  if (name.compare(0, 2, "Rt") == 0) return "Lt" + name.substr(2);
  return name;
}

std::vector<PartProblem> validatePart(const PartAsset& part) {
  std::vector<PartProblem> out;
  Sink s{out};
  checkCoordinates(part, s);
  auto edges = checkSkin(part, s);
  checkBorders(part, edges, s);
  std::set<std::string> names;
  for (const Bone& b : part.bones) {
    if (!names.insert(b.name).second) s.side("bones." + b.name, "bone " + q(b.name) + " appears twice");
    checkBone(part, b, s);
  }
  checkLocators(part, s);
  checkConnections(part, s);
  return out;
}

std::vector<PartProblem> validateConnectionTargets(const PartAsset& part, const Animal& animal) {
  std::vector<PartProblem> out;
  Sink s{out};
  for (const ConnectionList& list : part.connections) {
    const PartAsset* in = animal.part(list.in);
    if (!in) continue;
    for (size_t i = 0; i < list.entries.size(); ++i) {
      const BoneConnection& c = list.entries[i];
      if (!members(*in, c.in).empty()) continue;
      std::string ef = "connections." + std::string(slotName(list.in)) + "[" + num(i) + "].in";
      s.side(ef, (seriesPrefix(c.in) ? "series " + q(c.in) + " matches no bone" : q(c.in) + " is not a bone") +
                     " of this animal's " + std::string(slotName(list.in)) + " part");
    }
  }
  return out;
}

std::vector<PartProblem> validateMirror(const PartAsset& left, const PartAsset& right) {
  std::vector<PartProblem> out;
  Sink s{out};
  const std::string lname(slotName(left.slot));
  const std::string f = std::string(slotName(right.slot)) + "/skin";
  const QuadMesh& l = left.skin;
  const QuadMesh& r = right.skin;
  if (l.positions.size() != r.positions.size() || l.quads.size() != r.quads.size()) {
    s.mesh(f, num(r.positions.size()) + " vertices and " + num(r.quads.size()) + " quads; expected the mirror of " +
                  lname + ": " + num(l.positions.size()) + " vertices and " + num(l.quads.size()) + " quads");
  } else {
    for (size_t k = 0; k < l.quads.size(); ++k) {
      const auto& a = l.quads[k];
      std::array<std::uint32_t, 4> want{a[0], a[3], a[2], a[1]};
      if (r.quads[k] != want) {
        s.mesh(f + ".quads[" + num(k) + "]", "expected (" + num(want[0]) + "," + num(want[1]) + "," + num(want[2]) +
                                                 "," + num(want[3]) + "), the mirror of " + lname + "'s quad " + num(k));
        break;
      }
    }
    for (size_t i = 0; i < l.positions.size(); ++i) {
      glm::vec3 a = l.positions[i], b = r.positions[i];
      if (std::fabs(a.x + b.x) > 1e-5f || std::fabs(a.y - b.y) > 1e-5f || std::fabs(a.z - b.z) > 1e-5f) {
        s.mesh(f + ".POSITION[" + num(i) + "]", "expected (" + std::to_string(-a.x) + ", " + std::to_string(a.y) +
                                                    ", " + std::to_string(a.z) + "), the mirror of " + lname +
                                                    "'s vertex within 1e-5 m");
        break;
      }
    }
  }
  for (const Border& lb : left.borders) {
    Slot n = mirrorSlot(lb.neighbour);
    std::string bf = "borders." + std::string(slotName(n));
    const Border* rb = right.findBorder(n);
    if (!rb)
      s.side(bf, "missing; " + lname + " has the mirrored border " + std::string(slotName(lb.neighbour)));
    else if (rb->loop != lb.loop)
      s.side(bf, "expected the same vertex indices as " + lname + "'s border " + std::string(slotName(lb.neighbour)));
  }
  std::set<std::string> want, have;
  for (const Bone& b : left.bones) want.insert(swapSide(b.name));
  for (const Bone& b : right.bones) have.insert(b.name);
  for (const std::string& n : want)
    if (!have.count(n)) s.side("bones." + n, "missing; " + lname + " has " + q(swapSide(n)));
  for (const std::string& n : have)
    if (!want.count(n)) s.side("bones." + n, "has no counterpart " + q(swapSide(n)) + " in " + lname);
  return out;
}

namespace {

struct CellKey {
  long long x, y, z;
  bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    return std::hash<long long>()(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL);
  }
};
CellKey cellOf(const glm::vec3& p, float cell) {
  return {static_cast<long long>(std::floor(p.x / cell)), static_cast<long long>(std::floor(p.y / cell)),
          static_cast<long long>(std::floor(p.z / cell))};
}

}  // namespace

std::vector<PartProblem> validateCentreSymmetry(const PartAsset& part) {
  if (slotSide(part.slot) != Side::Center) return {};
  const std::vector<glm::vec3>& v = part.skin.positions;
  const float cell = kCentreSymmetryMetres;
  std::unordered_map<CellKey, std::vector<std::uint32_t>, CellHash> grid;
  for (std::uint32_t i = 0; i < v.size(); ++i) grid[cellOf(v[i], cell)].push_back(i);
  int without = 0;
  std::uint32_t worst = 0;
  float worstDistance = 0;
  for (std::uint32_t i = 0; i < v.size(); ++i) {
    const glm::vec3 image(-v[i].x, v[i].y, v[i].z);
    const CellKey c = cellOf(image, cell);
    float nearest = std::numeric_limits<float>::infinity();
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz)
          if (auto it = grid.find({c.x + dx, c.y + dy, c.z + dz}); it != grid.end())
            for (std::uint32_t j : it->second) nearest = std::min(nearest, glm::length(v[j] - image));
    if (nearest <= kCentreSymmetryMetres) continue;
    ++without;
    // Beyond the grid's reach the distance is not known: the nearest vertex overall.
    if (!std::isfinite(nearest))
      for (const glm::vec3& p : v) nearest = std::min(nearest, glm::length(p - image));
    if (nearest > worstDistance) worstDistance = nearest, worst = i;
  }
  if (without == 0) return {};
  // Millimetres to a tenth.
  auto mm = [](float metres) {
    const long tenths = std::lround(double(metres) * 1e4);
    return std::to_string(tenths / 10) + "." + std::to_string(tenths % 10) + " mm";
  };
  const std::string text = "a centre part should be its own mirror image: " + std::to_string(without) + " of " +
                           std::to_string(v.size()) + " vertices have no mirror image within " +
                           mm(kCentreSymmetryMetres) + " (the worst, vertex " + std::to_string(worst) + ", " +
                           mm(worstDistance) + ")";
  return {{PartFile::Mesh, std::string(slotName(part.slot)) + "/skin", text, true}};
}

std::vector<AnimalProblem> validateAnimal(const Animal& animal) {
  std::vector<AnimalProblem> out;
  for (const auto& p : animal.parts) {
    if (!p) continue;
    for (PartProblem& pp : validatePart(*p)) out.push_back({p->slot, std::move(pp)});
    for (PartProblem& pp : validateConnectionTargets(*p, animal)) out.push_back({p->slot, std::move(pp)});
    if (slotSide(p->slot) == Side::Right)
      if (const PartAsset* left = animal.part(mirrorSlot(p->slot)))
        for (PartProblem& pp : validateMirror(*left, *p)) out.push_back({p->slot, std::move(pp)});
    for (PartProblem& pp : validateCentreSymmetry(*p)) out.push_back({p->slot, std::move(pp)});
  }
  return out;
}

}  // namespace bm
