#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <glm/geometric.hpp>

#include "engine/creature/evaluate.h"
#include "engine/rules/allometry.h"
#include "engine/rules/limb_stretch.h"
#include "synthetic.h"

using namespace bm;

namespace {
Document armDoc(glm::vec3 t, glm::vec3 r, float s) {
  Document d;
  d.parts.push_back({Slot::LtUpperArm, "synth"});
  PartPlacement f{Slot::LtForearm, "synth"};
  f.translate = t;
  f.rotateDegrees = r;
  f.scale = s;
  d.parts.push_back(f);
  d.connections.push_back({Slot::LtForearm, Slot::LtUpperArm});
  return d;
}

float shaftRadius(const BoneState& b) {
  // Mean distance of the shaft-bound vertices from the proximal -> distal axis.
  glm::vec3 p = b.joint("proximal"), q = b.joint("distal"), ax = glm::normalize(q - p);
  float sum = 0;
  int n = 0;
  for (size_t i = 0; i < b.mesh.positions.size(); ++i)
    if (b.asset->binding[i] == 1) {
      glm::vec3 d = b.mesh.positions[i] - p;
      sum += glm::length(d - ax * glm::dot(d, ax));
      ++n;
    }
  return sum / float(n);
}
}  // namespace

TEST_CASE("type A: the radius stretches to the humerus and thickens allometrically", "[rules][typeA]") {
  Library lib = test::synthLibrary();
  Document doc = armDoc({0.05f, -0.15f, 0.02f}, {0, 0, 0}, 1.0f);
  Evaluation ev = evaluate(lib, doc);
  REQUIRE(ev.problems.empty());
  REQUIRE(ev.state);
  const PartState& fore = *ev.state->part(Slot::LtForearm);
  const PartState& upper = *ev.state->part(Slot::LtUpperArm);
  const BoneState& rad = fore.bones[0];
  const Locator* connect = upper.findLocator("LtHumerus/LtRadius/connect");
  REQUIRE(connect);
  // The end meets the connection point.
  CHECK(glm::length(rad.joint("proximal") - connect->position) < 1e-4f);
  REQUIRE(ev.state->connections.size() == 1);
  const ConnectionStats& st = ev.state->connections[0];
  CHECK(st.largestJointGap < 1e-4f);
  REQUIRE_FALSE(st.bones.empty());
  // The base stayed where the artist put it.
  const Bone& asset = *rad.asset;
  glm::vec3 restDistal = asset.jointPosition(*asset.findJoint("distal")) + glm::vec3(0.05f, -0.15f, 0.02f);
  CHECK(glm::length(rad.joint("distal") - restDistal) < 1e-5f);
  // Length and diameter ratios follow d = d0 (l / l0)^(1 / 0.89).
  float l0 = glm::length(asset.jointPosition(*asset.findJoint("distal")) - asset.jointPosition(*asset.findJoint("proximal")));
  float l1 = glm::length(rad.joint("distal") - rad.joint("proximal"));
  CHECK(st.bones[0].lengthRatio == Approx(l1 / l0).epsilon(1e-3));
  CHECK(st.bones[0].diameterRatio == Approx(allometricDiameterRatio(l1 / l0)).epsilon(1e-4));
  BoneState restCopy{0, "r", &asset, asset.mesh, false};
  CHECK(shaftRadius(rad) == Approx(shaftRadius(restCopy) * st.bones[0].diameterRatio).epsilon(0.02));
}

TEST_CASE("type A: the in part stays bit for bit unchanged", "[rules][typeA]") {
  Library lib = test::synthLibrary();
  Evaluation ev = evaluate(lib, armDoc({0.1f, -0.2f, 0.1f}, {10, 20, 30}, 1.3f));
  REQUIRE(ev.state);
  const PartState& upper = *ev.state->part(Slot::LtUpperArm);
  const Bone& hum = lib.animals[0].part(Slot::LtUpperArm)->bones[0];
  REQUIRE(upper.bones[0].mesh.positions.size() == hum.mesh.positions.size());
  for (size_t i = 0; i < hum.mesh.positions.size(); ++i) CHECK(upper.bones[0].mesh.positions[i] == hum.mesh.positions[i]);
}

TEST_CASE("type A: a shortened bone thins; the end is oriented by the alignment locators", "[rules][typeA]") {
  Library lib = test::synthLibrary();
  Evaluation ev = evaluate(lib, armDoc({0, 0.15f, 0}, {0, 0, 0}, 1.0f));
  REQUIRE(ev.state);
  const ConnectionStats& st = ev.state->connections[0];
  REQUIRE_FALSE(st.bones.empty());
  CHECK(st.bones[0].lengthRatio < 1.0f);
  CHECK(st.bones[0].diameterRatio < st.bones[0].lengthRatio);
  const PartState& fore = *ev.state->part(Slot::LtForearm);
  const PartState& upper = *ev.state->part(Slot::LtUpperArm);
  glm::vec3 e = fore.bones[0].joint("proximal");
  glm::vec3 a1 = fore.bones[0].joint("proximalAlign1") - e;
  glm::vec3 t1 = upper.findLocator("LtHumerus/LtRadius/align1")->position - upper.findLocator("LtHumerus/LtRadius/connect")->position;
  CHECK(glm::dot(glm::normalize(a1), glm::normalize(t1)) > 0.999f);
}

TEST_CASE("type A: no NaN under random placements, scales and flips", "[rules][typeA][robust]") {
  Library lib = test::synthLibrary();
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> pos(-3, 3), ang(-180, 180), sc(-3, 3);
  for (int k = 0; k < 60; ++k) {
    float s = std::pow(10.0f, sc(rng));
    if (k == 0) s = 1e-3f;
    if (k == 1) s = 999.0f;
    glm::vec3 r(ang(rng), ang(rng), ang(rng));
    if (k == 2) r = {180, 0, 0};
    glm::vec3 t(pos(rng), pos(rng), pos(rng));
    if (k == 3) t = glm::vec3(0);  // overlapping
    if (k == 4) t = {500, 0, 0};   // far apart
    Evaluation ev = evaluate(lib, armDoc(t, r, s));
    REQUIRE(ev.state);
    for (const BoneState& b : ev.state->part(Slot::LtForearm)->bones)
      for (const glm::vec3& p : b.mesh.positions) REQUIRE((std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)));
    CHECK(ev.state->connections[0].largestJointGap < 1e-3f * std::max(1.0f, glm::length(t)));
  }
}

TEST_CASE("type A: a shaft that is one ring of vertices stays one ring, at its place along the stretched bone",
          "[rules][typeA]") {
  // A bone lying obliquely, so that the ring's heights along the axis differ by float noise only.
  const glm::vec3 p0(0.31f, 0.77f, 0.29f), p1(0.52f, 0.41f, 0.18f);
  Bone asset = test::longBone("LtRadius", p0, p1, 0.015f);
  // Rings 2..6 of 9 are the shaft; keep ring 4 only, the others go to the nearer end.
  const int sides = 8;
  std::vector<std::uint32_t> ring;
  for (size_t v = 0; v < asset.binding.size() && v < size_t(9 * sides); ++v) {
    const int r = int(v) / sides;
    if (r == 4) ring.push_back(std::uint32_t(v));
    else if (asset.binding[v] == 1) asset.binding[v] = r < 4 ? 0 : 2;
  }
  for (Joint& j : asset.joints)
    if (j.name == "shaft") j.vertices = ring;
  BoneState bone{0, asset.name, &asset, asset.mesh, false};
  const float fraction0 = glm::dot(bone.joint("shaft") - p1, p0 - p1) / glm::dot(p0 - p1, p0 - p1);

  LimbStretchInput in;
  in.chain = ChainDirection::DistalToProximal;  // the base is the distal end, which stays
  in.connect = p1 + glm::vec3(0.1f, 0.5f, 0.2f);
  LimbStretchResult r = stretchLimbBone(bone, in);
  REQUIRE(r.ok);
  const glm::vec3 axis = glm::normalize(in.connect - p1);
  const float length = glm::length(in.connect - p1);
  float lo = 1e30f, hi = -1e30f;
  for (std::uint32_t v : ring) {
    const float h = glm::dot(bone.mesh.positions[v] - p1, axis);
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  CHECK(hi - lo < 1e-5f * length);  // it was scattered along a quarter of the bone
  CHECK(0.5f * (lo + hi) / length == Approx(fraction0).margin(1e-3));
}

TEST_CASE("type A: a stretch far outside the allometric fit is noted with the bone and its ratio", "[rules][typeA]") {
  Library lib = test::synthLibrary();
  auto notesFor = [&](glm::vec3 t) {
    Evaluation ev = evaluate(lib, armDoc(t, {0, 0, 0}, 1.0f));
    REQUIRE(ev.state);
    const ConnectionStats& st = ev.state->connections[0];
    REQUIRE_FALSE(st.bones.empty());
    return std::make_pair(st.bones[0].lengthRatio, st.notes);
  };
  auto mentions = [](const std::vector<std::string>& notes, const std::string& what) {
    return std::any_of(notes.begin(), notes.end(), [&](const std::string& n) {
      return n.find("LtRadius") != std::string::npos && n.find(what) != std::string::npos &&
             n.find("allometric fit") != std::string::npos;
    });
  };
  // The radius, 0.29 m, pulled 0.7 m down from the elbow: about x3.4.
  auto [longRatio, longNotes] = notesFor({0, -0.7f, 0});
  CHECK(longRatio > 3.0f);
  char ratio[16];
  std::snprintf(ratio, sizeof ratio, "x%.2f", double(longRatio));
  CHECK(mentions(longNotes, ratio));
  // Pushed up to 8 cm from the elbow: under x1/3.
  auto [shortRatio, shortNotes] = notesFor({0, 0.22f, 0});
  CHECK(shortRatio < 1.0f / 3.0f);
  CHECK(mentions(shortNotes, "x0."));
  // A moderate stretch (x1.5) is not noted.
  auto [midRatio, midNotes] = notesFor({0, -0.15f, 0});
  CHECK(midRatio > 1.2f);
  CHECK_FALSE(mentions(midNotes, "x"));
}
