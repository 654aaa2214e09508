#include "tests/data/fixture_box.h"

#include <cmath>
#include <map>
#include <optional>
#include <set>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "engine/bone_names.h"

#include "engine/validate.h"

namespace bm::testdata {
namespace {

// ---- Skin: the surface of a box of cells, with rectangular patches removed as borders ----

enum Face { PX, NX, PY, NY, PZ, NZ };

struct Patch {
  Face face;
  int u0, v0, a, b;  // cells [u0, u0+a) x [v0, v0+b) in the face's (u, v) grid
  Slot neighbour;
};

struct BoxSpec {
  glm::vec3 origin;  // the (0,0,0) lattice corner
  int n[3];          // cells along x, y, z
  glm::vec3 cell;    // metres along x, y, z
  std::vector<Patch> patches;
};

// Each face's (u, v) axes are chosen so that u x v is the outward normal: quads
// (u,v),(u+1,v),(u+1,v+1),(u,v+1) are then counter-clockwise seen from outside.
struct FaceAxes {
  int u, v, fixed;
  bool high;
};
FaceAxes axes(Face f) {
  switch (f) {
    case PX: return {1, 2, 0, true};
    case NX: return {2, 1, 0, false};
    case PY: return {2, 0, 1, true};
    case NY: return {0, 2, 1, false};
    case PZ: return {0, 1, 2, true};
    case NZ: return {1, 0, 2, false};
  }
  return {0, 1, 2, true};
}

struct SkinBuild {
  QuadMesh mesh;
  std::vector<Border> borders;
};

SkinBuild makeBoxSkin(const BoxSpec& s) {
  std::map<std::array<int, 3>, std::uint32_t> index;
  SkinBuild out;
  auto vertex = [&](std::array<int, 3> l) {
    auto [it, fresh] = index.emplace(l, static_cast<std::uint32_t>(out.mesh.positions.size()));
    if (fresh) out.mesh.positions.push_back(s.origin + s.cell * glm::vec3(l[0], l[1], l[2]));
    return it->second;
  };
  auto lattice = [&](Face f, int u, int v) {
    FaceAxes ax = axes(f);
    std::array<int, 3> l{};
    l[ax.u] = u;
    l[ax.v] = v;
    l[ax.fixed] = ax.high ? s.n[ax.fixed] : 0;
    return l;
  };
  for (Face f : {PX, NX, PY, NY, PZ, NZ}) {
    FaceAxes ax = axes(f);
    for (int v = 0; v < s.n[ax.v]; ++v)
      for (int u = 0; u < s.n[ax.u]; ++u) {
        bool removed = false;
        for (const Patch& p : s.patches)
          removed |= p.face == f && u >= p.u0 && u < p.u0 + p.a && v >= p.v0 && v < p.v0 + p.b;
        if (removed) continue;
        out.mesh.quads.push_back({vertex(lattice(f, u, v)), vertex(lattice(f, u + 1, v)),
                                  vertex(lattice(f, u + 1, v + 1)), vertex(lattice(f, u, v + 1))});
      }
  }
  for (const Patch& p : s.patches) {
    Border b;
    b.neighbour = p.neighbour;
    auto add = [&](int u, int v) { b.loop.push_back(index.at(lattice(p.face, u, v))); };
    for (int u = p.u0; u < p.u0 + p.a; ++u) add(u, p.v0);
    for (int v = p.v0; v < p.v0 + p.b; ++v) add(p.u0 + p.a, v);
    for (int u = p.u0 + p.a; u > p.u0; --u) add(u, p.v0 + p.b);
    for (int v = p.v0 + p.b; v > p.v0; --v) add(p.u0, v);
    out.borders.push_back(std::move(b));
  }
  return out;
}

// ---- Bones: a square-section box from p0 (proximal / cranial end) to p1 ----

enum class Kind { Long, Vertebra, Skull, Rib, Scapula, Pelvis, Sternum };

Bone makeBone(const std::string& name, Kind kind, glm::vec3 p0, glm::vec3 p1, float width) {
  Bone b;
  b.name = name;
  glm::vec3 d = glm::normalize(p1 - p0);
  glm::vec3 a = std::abs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  glm::vec3 e1 = glm::normalize(glm::cross(a, d));
  glm::vec3 e2 = glm::cross(d, e1);
  float h = width / 2;
  for (glm::vec3 p : {p0, p1})
    for (glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)})
      b.mesh.positions.push_back(p + h * c.x * e1 + h * c.y * e2);
  auto& t = b.mesh.triangles;
  t.push_back({0, 3, 2});
  t.push_back({0, 2, 1});
  t.push_back({4, 5, 6});
  t.push_back({4, 6, 7});
  for (std::uint32_t i = 0; i < 4; ++i) {
    std::uint32_t n = (i + 1) % 4;
    t.push_back({i, n, n + 4});
    t.push_back({i, n + 4, i + 4});
  }
  const std::vector<std::uint32_t> end0{0, 1, 2, 3}, end1{4, 5, 6, 7}, all{0, 1, 2, 3, 4, 5, 6, 7};
  int bind0 = 0, bind1 = 0;
  switch (kind) {
    case Kind::Long:
      b.joints = {{"proximal", end0}, {"shaft", all}, {"distal", end1}, {"proximalAlign1", {0, 1}},
                  {"proximalAlign2", {1, 2}}, {"distalAlign1", {4, 5}}, {"distalAlign2", {5, 6}}};
      bind1 = 2;
      b.jointDiameters = {{"proximal", width}, {"distal", width}};
      break;
    case Kind::Vertebra:
      b.joints = {{"front", end0}, {"mid", all}, {"back", end1}};
      bind1 = 2;
      break;
    case Kind::Skull:
      b.joints = {{"base", end0}, {"tip", end1}};
      bind1 = 1;
      break;
    case Kind::Rib:
      b.joints = {{"head", end0}, {"mid", all}, {"tip", end1}};
      bind1 = 2;
      break;
    case Kind::Scapula:
      b.joints = {{"dorsal", end0}, {"shaft", all}, {"glenoid", end1}, {"glenoidAlign1", {4, 5}},
                  {"glenoidAlign2", {5, 6}}};
      bind1 = 2;
      break;
    case Kind::Pelvis:  // p0 at the right acetabulum, p1 at the left
      b.joints = {{"centre", all}, {"sacral", {1, 2, 5, 6}}, {"LtAcetabulum", end1}, {"RtAcetabulum", end0}};
      break;
    case Kind::Sternum:
      b.joints = {{"front", end0}, {"back", end1}};
      bind1 = 1;
      break;
  }
  for (int i = 0; i < 8; ++i) b.binding.push_back(static_cast<std::uint8_t>(i < 4 ? bind0 : bind1));
  return b;
}

// A connection entry and the out bone's targets entry that it needs.
void connect(PartAsset& part, Slot in, const std::string& out, const std::string& inBone, int type,
             const std::string& templ = {}, const std::string& joint = {}) {
  ConnectionList* list = nullptr;
  for (ConnectionList& l : part.connections)
    if (l.in == in) list = &l;
  if (!list) {
    part.connections.push_back({in, {}});
    list = &part.connections.back();
  }
  list->entries.push_back({out, inBone});
  ChainDirection chain = proximalSlot(part.slot) == in ? ChainDirection::DistalToProximal
                                                        : ChainDirection::ProximalToDistal;
  std::vector<std::string> members{out};
  if (auto prefix = seriesPrefix(out)) members = expandSeries(*prefix, part.boneNames());
  for (const std::string& m : members)
    for (Bone& b : part.bones)
      if (b.name == m)
        b.targets.push_back({inBone, *connectionTypeFromNumber(type), chain, templ, joint});
}

PartAsset makePart(Slot slot, const BoxSpec& box, std::vector<Bone> bones) {
  PartAsset p;
  p.animal = "fixture_box";
  p.slot = slot;
  SkinBuild skin = makeBoxSkin(box);
  p.skin = std::move(skin.mesh);
  p.borders = std::move(skin.borders);
  p.bones = std::move(bones);
  return p;
}

BoxSpec box(glm::vec3 origin, int nx, int ny, int nz, glm::vec3 cell, std::vector<Patch> patches) {
  return {origin, {nx, ny, nz}, cell, std::move(patches)};
}

// Where the out bone's joints sit, carried by the in bone (docs/formats.md, "Locators").
void addLocators(std::vector<PartAsset>& parts) {
  auto find = [&](Slot s) -> PartAsset* {
    for (PartAsset& p : parts)
      if (p.slot == s) return &p;
    return nullptr;
  };
  for (const PartAsset& out : parts)
    for (const ConnectionList& list : out.connections)
      for (const BoneConnection& c : list.entries) {
        PartAsset* in = find(list.in);
        if (!in || seriesPrefix(c.out) || seriesPrefix(c.in) || !in->findBone(c.in)) continue;
        const Bone* ob = out.findBone(c.out);
        std::string base = c.in + "/" + c.out + "/";
        if (in->findLocator(base + "connect")) continue;
        bool proximalEnd = proximalSlot(out.slot) == list.in;
        const auto& pos = ob->mesh.positions;
        int e = proximalEnd ? 0 : 4;
        glm::vec3 centre = (pos[e] + pos[e + 1] + pos[e + 2] + pos[e + 3]) * 0.25f;
        in->locators.push_back({base + "connect", centre});
        in->locators.push_back({base + "align1", (pos[e] + pos[e + 1]) * 0.5f});
        in->locators.push_back({base + "align2", (pos[e + 1] + pos[e + 2]) * 0.5f});
      }
  for (PartAsset& p : parts) {
    glm::vec3 pivot(0);
    const Border* b = proximalSlot(p.slot) ? p.findBorder(*proximalSlot(p.slot)) : nullptr;
    if (b) {
      for (std::uint32_t v : b->loop) pivot += p.skin.positions[v];
      pivot /= static_cast<float>(b->loop.size());
    } else {
      for (const glm::vec3& v : p.skin.positions) pivot += v;
      pivot /= static_cast<float>(p.skin.positions.size());
    }
    p.locators.push_back({"frame/pivot", pivot});
    p.locators.push_back({"frame/lateral", pivot + glm::vec3(0.05f, 0, 0)});
    p.locators.push_back({"frame/cranial", pivot + glm::vec3(0, 0, 0.05f)});
  }
}

}  // namespace

PartAsset mirrorPart(const PartAsset& p) {
  PartAsset r;
  r.animal = p.animal;
  r.slot = mirrorSlot(p.slot);
  r.skin = mirrored(p.skin);
  for (const Border& b : p.borders) r.borders.push_back({mirrorSlot(b.neighbour), b.loop});
  for (const Bone& b : p.bones) {
    Bone m = b;
    m.name = swapSide(b.name);
    m.mesh = mirrored(b.mesh);
    for (BoneTarget& t : m.targets) {
      t.bone = swapSide(t.bone);
      t.templateBone = swapSide(t.templateBone);
      if (t.joint == "LtAcetabulum" || t.joint == "RtAcetabulum") t.joint = swapSide(t.joint);
    }
    r.bones.push_back(std::move(m));
  }
  for (const Locator& l : p.locators) {
    std::string name = l.name;
    std::string out;
    size_t start = 0;
    for (size_t i = 0; i <= name.size(); ++i)
      if (i == name.size() || name[i] == '/') {
        out += (start ? "/" : "") + swapSide(name.substr(start, i - start));
        start = i + 1;
      }
    r.locators.push_back({out, {-l.position.x, l.position.y, l.position.z}});
  }
  for (const ConnectionList& c : p.connections) {
    ConnectionList m{mirrorSlot(c.in), {}};
    for (const BoneConnection& e : c.entries) m.entries.push_back({swapSide(e.out), swapSide(e.in)});
    r.connections.push_back(std::move(m));
  }
  return r;
}

Animal makeFixtureBox() {
  using K = Kind;
  // Cells: 3 cm across the head, neck, trunk and tail, so that the head-neck and neck-chest
  // borders (24 vertices: 6 x 6 patches), the chest-abdomen border (40: 10 x 10) and the tail's
  // (16: 4 x 4) fit about the boxes the old counts did; 5 cm along the body; the limbs' 4 x 4
  // tubes 15 cm wide.
  const glm::vec3 c(0.03f, 0.03f, 0.05f), limbCell(0.0375f, 0.05f, 0.0375f);
  std::vector<PartAsset> parts;

  // Centre parts.
  parts.push_back(makePart(Slot::Head, box({-0.09f, 0.54f, 0.45f}, 6, 8, 4, c, {{NZ, 0, 0, 6, 6, Slot::Neck}}),
                           {makeBone("Skull", K::Skull, {0, 0.7f, 0.47f}, {0, 0.72f, 0.63f}, 0.03f),
                            makeBone("Mandible", K::Skull, {0, 0.64f, 0.5f}, {0, 0.63f, 0.62f}, 0.015f)}));
  parts.push_back(makePart(Slot::Neck,
                           box({-0.09f, 0.54f, 0.3f}, 6, 6, 3, c, {{NZ, 0, 0, 6, 6, Slot::Chest}, {PZ, 0, 0, 6, 6, Slot::Head}}),
                           {makeBone("Cervical01", K::Vertebra, {0, 0.7f, 0.44f}, {0, 0.7f, 0.40f}, 0.02f),
                            makeBone("Cervical02", K::Vertebra, {0, 0.7f, 0.40f}, {0, 0.7f, 0.36f}, 0.02f),
                            makeBone("Cervical03", K::Vertebra, {0, 0.7f, 0.36f}, {0, 0.7f, 0.32f}, 0.02f)}));
  parts.push_back(makePart(
      Slot::Chest,
      box({-0.15f, 0.45f, 0.0f}, 10, 10, 6, c,
          {{PZ, 2, 3, 6, 6, Slot::Neck}, {NZ, 0, 0, 10, 10, Slot::Abdomen}, {NX, 1, 2, 4, 4, Slot::RtUpperArm},
           {PX, 2, 1, 4, 4, Slot::LtUpperArm}}),
      {makeBone("Thoracic01", K::Vertebra, {0, 0.7f, 0.28f}, {0, 0.7f, 0.16f}, 0.03f),
       makeBone("Thoracic02", K::Vertebra, {0, 0.7f, 0.15f}, {0, 0.7f, 0.02f}, 0.03f),
       makeBone("LtRib01", K::Rib, {0.02f, 0.7f, 0.2f}, {0.13f, 0.5f, 0.2f}, 0.01f),
       makeBone("RtRib01", K::Rib, {-0.02f, 0.7f, 0.2f}, {-0.13f, 0.5f, 0.2f}, 0.01f),
       makeBone("Sternum", K::Sternum, {0, 0.48f, 0.28f}, {0, 0.48f, 0.05f}, 0.02f),
       makeBone("LtScapula", K::Scapula, {0.13f, 0.72f, 0.15f}, {0.14f, 0.52f, 0.15f}, 0.02f),
       makeBone("RtScapula", K::Scapula, {-0.13f, 0.72f, 0.15f}, {-0.14f, 0.52f, 0.15f}, 0.02f)}));
  parts.push_back(makePart(
      Slot::Abdomen,
      box({-0.15f, 0.45f, -0.3f}, 10, 10, 6, c,
          {{PZ, 0, 0, 10, 10, Slot::Chest}, {NZ, 5, 3, 4, 4, Slot::Tail}, {PX, 2, 1, 4, 4, Slot::LtThigh},
           {NX, 1, 2, 4, 4, Slot::RtThigh}}),
      {makeBone("Lumbar01", K::Vertebra, {0, 0.7f, -0.02f}, {0, 0.7f, -0.14f}, 0.03f),
       makeBone("Lumbar02", K::Vertebra, {0, 0.7f, -0.15f}, {0, 0.7f, -0.27f}, 0.03f),
       makeBone("Pelvis", K::Pelvis, {-0.12f, 0.62f, -0.25f}, {0.12f, 0.62f, -0.25f}, 0.04f)}));
  parts.push_back(makePart(Slot::Tail, box({-0.06f, 0.6f, -0.6f}, 4, 4, 6, c, {{PZ, 0, 0, 4, 4, Slot::Abdomen}}),
                           {makeBone("Caudal01", K::Vertebra, {0, 0.65f, -0.32f}, {0, 0.65f, -0.45f}, 0.015f),
                            makeBone("Caudal02", K::Vertebra, {0, 0.65f, -0.46f}, {0, 0.65f, -0.58f}, 0.012f)}));

  // Left limbs: vertical tubes open at the top (proximal) and bottom (distal).
  auto limb = [&](Slot s, Slot top, std::optional<Slot> bottom, float y0, int ny, float z0, std::vector<Bone> bones) {
    std::vector<Patch> patches{{PY, 0, 0, 4, 4, top}};
    if (bottom) patches.push_back({NY, 0, 0, 4, 4, *bottom});
    parts.push_back(makePart(s, box({0.15f, y0, z0}, 4, ny, 4, limbCell, patches), std::move(bones)));
  };
  limb(Slot::LtUpperArm, Slot::Chest, Slot::LtForearm, 0.3f, 4, 0.05f,
       {makeBone("LtHumerus", K::Long, {0.225f, 0.49f, 0.125f}, {0.225f, 0.31f, 0.125f}, 0.025f)});
  limb(Slot::LtForearm, Slot::LtUpperArm, Slot::LtManus, 0.1f, 4, 0.05f,
       {makeBone("LtRadius", K::Long, {0.21f, 0.29f, 0.14f}, {0.21f, 0.11f, 0.14f}, 0.015f),
        makeBone("LtUlna", K::Long, {0.24f, 0.29f, 0.11f}, {0.24f, 0.11f, 0.11f}, 0.012f)});
  limb(Slot::LtManus, Slot::LtForearm, std::nullopt, 0.0f, 2, 0.05f,
       {makeBone("LtCarpal2", K::Long, {0.225f, 0.09f, 0.125f}, {0.225f, 0.07f, 0.125f}, 0.015f),
        makeBone("LtMetacarpal3", K::Long, {0.225f, 0.065f, 0.125f}, {0.225f, 0.03f, 0.15f}, 0.01f),
        makeBone("LtPhalanx3_1", K::Long, {0.225f, 0.025f, 0.15f}, {0.225f, 0.01f, 0.18f}, 0.008f)});
  limb(Slot::LtThigh, Slot::Abdomen, Slot::LtLowerLeg, 0.3f, 4, -0.25f,
       {makeBone("LtFemur", K::Long, {0.225f, 0.49f, -0.175f}, {0.225f, 0.31f, -0.175f}, 0.028f)});
  limb(Slot::LtLowerLeg, Slot::LtThigh, Slot::LtPes, 0.1f, 4, -0.25f,
       {makeBone("LtTibia", K::Long, {0.21f, 0.29f, -0.16f}, {0.21f, 0.11f, -0.16f}, 0.018f),
        makeBone("LtFibula", K::Long, {0.24f, 0.29f, -0.19f}, {0.24f, 0.11f, -0.19f}, 0.01f)});
  limb(Slot::LtPes, Slot::LtLowerLeg, std::nullopt, 0.0f, 2, -0.25f,
       {makeBone("LtTarsal2", K::Long, {0.225f, 0.09f, -0.175f}, {0.225f, 0.07f, -0.175f}, 0.015f),
        makeBone("LtMetatarsal3", K::Long, {0.225f, 0.065f, -0.175f}, {0.225f, 0.03f, -0.15f}, 0.01f),
        makeBone("LtPhalanx3_1", K::Long, {0.225f, 0.025f, -0.15f}, {0.225f, 0.01f, -0.12f}, 0.008f)});

  auto part = [&](Slot s) -> PartAsset& {
    for (PartAsset& p : parts)
      if (p.slot == s) return p;
    return parts.front();
  };
  // Connection lists, both directions across every border (types from Table A-2).
  connect(part(Slot::Head), Slot::Neck, "Skull", "Cervical01", 4);
  connect(part(Slot::Neck), Slot::Head, "Cervical*", "Skull", 3, "Cervical02");
  connect(part(Slot::Neck), Slot::Chest, "Cervical03", "Thoracic01", 3, "Cervical02");
  connect(part(Slot::Chest), Slot::Neck, "Thoracic01", "Cervical03", 3, "Thoracic02");
  connect(part(Slot::Chest), Slot::Abdomen, "Thoracic02", "Lumbar01", 3, "Thoracic01");
  connect(part(Slot::Chest), Slot::Abdomen, "Sternum", "Lumbar01", 9);
  connect(part(Slot::Chest), Slot::LtUpperArm, "LtScapula", "LtHumerus", 2);
  connect(part(Slot::Chest), Slot::RtUpperArm, "RtScapula", "RtHumerus", 2);
  connect(part(Slot::Abdomen), Slot::Chest, "Lumbar01", "Thoracic02", 3, "Lumbar02");
  connect(part(Slot::Abdomen), Slot::Tail, "Lumbar02", "Caudal01", 3, "Lumbar01");
  connect(part(Slot::Abdomen), Slot::LtThigh, "Pelvis", "LtFemur", 8, "", "LtAcetabulum");
  connect(part(Slot::Abdomen), Slot::RtThigh, "Pelvis", "RtFemur", 8, "", "RtAcetabulum");
  connect(part(Slot::Tail), Slot::Abdomen, "Caudal01", "Lumbar02", 3, "Caudal02");
  connect(part(Slot::LtUpperArm), Slot::Chest, "LtHumerus", "LtScapula", 1);
  connect(part(Slot::LtUpperArm), Slot::LtForearm, "LtHumerus", "LtRadius", 1);
  connect(part(Slot::LtForearm), Slot::LtUpperArm, "LtRadius", "LtHumerus", 1);
  connect(part(Slot::LtForearm), Slot::LtUpperArm, "LtUlna", "LtHumerus", 1);
  connect(part(Slot::LtForearm), Slot::LtManus, "LtRadius", "LtCarpal2", 1);
  connect(part(Slot::LtManus), Slot::LtForearm, "LtCarpal2", "LtRadius", 1);
  connect(part(Slot::LtThigh), Slot::Abdomen, "LtFemur", "Pelvis", 1);
  connect(part(Slot::LtThigh), Slot::LtLowerLeg, "LtFemur", "LtTibia", 1);
  connect(part(Slot::LtLowerLeg), Slot::LtThigh, "LtTibia", "LtFemur", 1);
  connect(part(Slot::LtLowerLeg), Slot::LtThigh, "LtFibula", "LtFemur", 1);
  connect(part(Slot::LtLowerLeg), Slot::LtPes, "LtTibia", "LtTarsal2", 1);
  connect(part(Slot::LtPes), Slot::LtLowerLeg, "LtTarsal2", "LtTibia", 1);

  for (Slot s : {Slot::LtUpperArm, Slot::LtForearm, Slot::LtManus, Slot::LtThigh, Slot::LtLowerLeg, Slot::LtPes})
    parts.push_back(mirrorPart(part(s)));
  addLocators(parts);
  // Rt locators must mirror the Lt ones exactly; addLocators gives both sides the same
  // construction, so they do.

  Animal a;
  a.info.id = "fixture_box";
  a.info.name = "Fixture box";
  a.info.taxon = "";
  a.info.stance = Stance::Digitigrade;
  for (Slot s : allSlots()) a.parts.push_back(std::make_shared<PartAsset>(part(s)));
  return a;
}

}  // namespace bm::testdata
