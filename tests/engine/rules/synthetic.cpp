#include "synthetic.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace bm::test {
namespace {
void perpendiculars(glm::vec3 axis, glm::vec3& u, glm::vec3& v) {
  glm::vec3 a = std::fabs(axis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  u = glm::normalize(glm::cross(axis, a));
  v = glm::cross(axis, u);
}
}  // namespace

Bone longBone(const std::string& name, glm::vec3 p0, glm::vec3 p1, float radius) {
  Bone b;
  b.name = name;
  glm::vec3 axis = glm::normalize(p1 - p0), u, v;
  perpendiculars(axis, u, v);
  const int rings = 9, sides = 8;
  std::vector<std::uint32_t> ringStart;
  for (int r = 0; r < rings; ++r) {
    float t = float(r) / float(rings - 1);
    float flare = (r == 0 || r == rings - 1) ? 1.6f : (r == 1 || r == rings - 2) ? 1.3f : 1.0f;
    ringStart.push_back(std::uint32_t(b.mesh.positions.size()));
    for (int s = 0; s < sides; ++s) {
      float a = 6.2831853f * float(s) / float(sides);
      b.mesh.positions.push_back(p0 + (p1 - p0) * t + (u * std::cos(a) + v * std::sin(a)) * radius * flare);
      b.binding.push_back(r <= 1 ? 0 : r >= rings - 2 ? 2 : 1);
    }
  }
  std::uint32_t cap0 = std::uint32_t(b.mesh.positions.size());
  b.mesh.positions.push_back(p0 - axis * radius);
  b.binding.push_back(0);
  std::uint32_t cap1 = std::uint32_t(b.mesh.positions.size());
  b.mesh.positions.push_back(p1 + axis * radius);
  b.binding.push_back(2);
  auto id = [&](int r, int s) { return ringStart[size_t(r)] + std::uint32_t(s % sides); };
  for (int r = 0; r + 1 < rings; ++r)
    for (int s = 0; s < sides; ++s) {
      b.mesh.triangles.push_back({id(r, s), id(r, s + 1), id(r + 1, s + 1)});
      b.mesh.triangles.push_back({id(r, s), id(r + 1, s + 1), id(r + 1, s)});
    }
  for (int s = 0; s < sides; ++s) {
    b.mesh.triangles.push_back({cap0, id(0, s + 1), id(0, s)});
    b.mesh.triangles.push_back({cap1, id(rings - 1, s), id(rings - 1, s + 1)});
  }
  auto ringVerts = [&](int r) {
    std::vector<std::uint32_t> out;
    for (int s = 0; s < sides; ++s) out.push_back(id(r, s));
    return out;
  };
  std::vector<std::uint32_t> shaft;
  for (int r = 2; r <= rings - 3; ++r)
    for (std::uint32_t i : ringVerts(r)) shaft.push_back(i);
  b.joints = {{"proximal", ringVerts(0)},
              {"shaft", shaft},
              {"distal", ringVerts(rings - 1)},
              {"proximalAlign1", {id(0, 0)}},
              {"proximalAlign2", {id(0, sides / 4)}},
              {"distalAlign1", {id(rings - 1, 0)}},
              {"distalAlign2", {id(rings - 1, sides / 4)}}};
  b.jointDiameters = {{"proximal", 3.2f * radius}, {"distal", 3.2f * radius}};
  return b;
}

Bone vertebra(const std::string& name, glm::vec3 mid, glm::vec3 axis, float length, float size) {
  Bone b;
  b.name = name;
  axis = glm::normalize(axis);
  glm::vec3 u, v;
  perpendiculars(axis, u, v);
  for (int i = 0; i < 8; ++i) {
    glm::vec3 p = mid + axis * (((i & 1) ? 0.5f : -0.5f) * length) + u * (((i & 2) ? 0.5f : -0.5f) * size) +
                  v * (((i & 4) ? 0.5f : -0.5f) * size);
    b.mesh.positions.push_back(p);
    b.binding.push_back(1);
  }
  const std::uint32_t q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (auto& f : q) {
    b.mesh.triangles.push_back({f[0], f[1], f[2]});
    b.mesh.triangles.push_back({f[0], f[2], f[3]});
  }
  b.joints = {{"front", {1, 3, 5, 7}}, {"mid", {0, 1, 2, 3, 4, 5, 6, 7}}, {"back", {0, 2, 4, 6}}};
  return b;
}

Bone skull(glm::vec3 base, glm::vec3 tip, float size) {
  Bone b = vertebra("Skull", 0.5f * (base + tip), tip - base, glm::length(tip - base), size);
  b.joints = {{"base", {0, 2, 4, 6}}, {"tip", {1, 3, 5, 7}}};
  b.binding.assign(8, 0);
  return b;
}

Library synthLibrary() {
  Library lib;
  Animal a;
  a.info = {"synth", "Synth", "", Stance::Digitigrade};
  auto add = [&](PartAsset p) { a.parts.push_back(std::make_shared<PartAsset>(std::move(p))); };

  // Arm: humerus from the shoulder down to the elbow, radius from the elbow to the wrist.
  PartAsset upper;
  upper.animal = "synth";
  upper.slot = Slot::LtUpperArm;
  upper.bones.push_back(longBone("LtHumerus", {0.2f, 1.0f, 0.3f}, {0.2f, 0.7f, 0.32f}, 0.02f));
  PartAsset fore;
  fore.animal = "synth";
  fore.slot = Slot::LtForearm;
  fore.bones.push_back(longBone("LtRadius", {0.2f, 0.69f, 0.32f}, {0.2f, 0.4f, 0.31f}, 0.015f));
  {
    BoneTarget t;
    t.bone = "LtHumerus";
    t.type = ConnectionType::LimbBone;
    t.chain = ChainDirection::DistalToProximal;
    fore.bones[0].targets.push_back(t);
    fore.connections.push_back({Slot::LtUpperArm, {{"LtRadius", "LtHumerus"}}});
    BoneTarget h;
    h.bone = "LtRadius";
    h.type = ConnectionType::LimbBone;
    h.chain = ChainDirection::ProximalToDistal;
    upper.bones[0].targets.push_back(h);
    upper.connections.push_back({Slot::LtForearm, {{"LtHumerus", "LtRadius"}}});
    // Locators where each bone's meeting joints sit at rest.
    const Bone& rad = fore.bones[0];
    const Bone& hum = upper.bones[0];
    upper.locators.push_back({"LtHumerus/LtRadius/connect", rad.jointPosition(*rad.findJoint("proximal"))});
    upper.locators.push_back({"LtHumerus/LtRadius/align1", rad.jointPosition(*rad.findJoint("proximalAlign1"))});
    upper.locators.push_back({"LtHumerus/LtRadius/align2", rad.jointPosition(*rad.findJoint("proximalAlign2"))});
    fore.locators.push_back({"LtRadius/LtHumerus/connect", hum.jointPosition(*hum.findJoint("distal"))});
    fore.locators.push_back({"LtRadius/LtHumerus/align1", hum.jointPosition(*hum.findJoint("distalAlign1"))});
    fore.locators.push_back({"LtRadius/LtHumerus/align2", hum.jointPosition(*hum.findJoint("distalAlign2"))});
  }
  add(upper);
  add(fore);

  // Spine: the neck runs from z = 0.42 (C1) to z = 0.06 (C7); the chest from z = 0 backwards.
  PartAsset neck;
  neck.animal = "synth";
  neck.slot = Slot::Neck;
  for (int i = 0; i < 7; ++i) {
    char n[16];
    std::snprintf(n, sizeof n, "Cervical%02d", i + 1);
    neck.bones.push_back(vertebra(n, {0, 1.2f, 0.42f - 0.06f * float(i)}, {0, 0, 1}, 0.05f, 0.03f));
  }
  PartAsset chest;
  chest.animal = "synth";
  chest.slot = Slot::Chest;
  for (int i = 0; i < 10; ++i) {
    char n[16];
    std::snprintf(n, sizeof n, "Thoracic%02d", i + 1);
    chest.bones.push_back(vertebra(n, {0, 1.2f, -0.06f * float(i)}, {0, 0, 1}, 0.05f, 0.035f));
  }
  PartAsset head;
  head.animal = "synth";
  head.slot = Slot::Head;
  head.bones.push_back(skull({0, 1.2f, 0.47f}, {0, 1.15f, 0.7f}, 0.1f));
  for (Bone& b : neck.bones) {
    BoneTarget t;
    t.bone = "Thoracic*";
    t.type = ConnectionType::VertebraToVertebraOrHead;
    t.chain = ChainDirection::DistalToProximal;
    t.templateBone = "Cervical04";
    b.targets.push_back(t);
    t.bone = "Skull";
    b.targets.push_back(t);
  }
  neck.connections.push_back({Slot::Chest, {{"Cervical*", "Thoracic*"}}});
  neck.connections.push_back({Slot::Head, {{"Cervical*", "Skull"}}});
  {
    BoneTarget t;
    t.bone = "Cervical*";
    t.type = ConnectionType::HeadToNeckVertebra;
    head.bones[0].targets.push_back(t);
    head.connections.push_back({Slot::Neck, {{"Skull", "Cervical*"}}});
  }
  add(neck);
  add(chest);
  add(head);
  lib.animals.push_back(std::move(a));
  return lib;
}

}  // namespace bm::test
