// The one-click poses read as their names say, measured on the posed skeleton and skin of the
// example creatures (engine/rig/pose_presets.h): a folded wing is folded at the elbow and the
// wrist, its hand beside the body, and its skin keeps its girth there (the helper joints of
// joints.h, checked against the same pose without them); a centaur's human chest stays upright
// while its horse body rears, and its arms swing in the gaits; a run's stride is longer than a
// walk's. And, on every example that has the chain: a walk's feet planted on one ground (a
// quadruped's three, one forefoot lifted low), a rear up's hind feet planted, a biped's hands
// outside its hips and thighs, a folded wing's skin outside the trunk and above the ground, the
// insides counted by ray winding on the trunk closed by our own fans (tests/common/parity_inside.h).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <set>

#include <glm/gtc/quaternion.hpp>

#include "engine/creature/evaluate.h"
#include "engine/creature/stand.h"
#include "engine/rig/pose.h"
#include "engine/rig/pose_presets.h"
#include "engine/skin/skin_stage.h"
#include "io/document_io.h"
#include "io/library.h"
#include "tests/common/parity_inside.h"

using namespace bm;

namespace {

const Library& presetLib() {
  static io::LoadedLibrary l = io::loadLibrary({BM_ASSETS_DIR});
  return l.library;
}

struct Posed {
  std::shared_ptr<const CreatureState> state;
  PoseRig rig;
  BodyPlan plan;
};

const Posed& creature(const std::string& name) {
  static std::map<std::string, Posed> cache;
  if (auto it = cache.find(name); it != cache.end()) return it->second;
  io::LoadedDocument ld = io::loadDocument(std::string(BM_EXAMPLES_DIR) + "/" + name + ".beast.json");
  REQUIRE(ld.problems.empty());
  Evaluation ev = evaluate(presetLib(), ld.document, {}, &skinStage);
  REQUIRE(ev.state);
  Posed p{ev.state, makePoseRig(*ev.state), {}};
  REQUIRE(p.rig.ok());
  p.plan = bodyPlan(p.rig.rig, *p.state, creatureFeet(presetLib(), ld.document));
  return cache.emplace(name, std::move(p)).first->second;
}

// Every example creature (assets/examples), by name.
std::vector<std::string> exampleNames() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(BM_EXAMPLES_DIR)) {
    const std::string f = e.path().filename().string();
    const std::string ext = ".beast.json";
    if (f.size() > ext.size() && f.compare(f.size() - ext.size(), ext.size(), ext) == 0) out.push_back(f.substr(0, f.size() - ext.size()));
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The posed welded skin's quads of `slots` as one surface, every hole (where a neck, a limb, a
// wing or a tail leaves it) closed by a fan to the hole's centroid: our own closing (union-find
// over the open edges), not the engine's caps, so the inside count below is independent.
QuadMesh closedGroups(const PoseRig& r, const MergedSurface& posed, const std::vector<Slot>& slots) {
  QuadMesh m;
  m.positions = posed.mesh.positions;
  for (std::size_t g = 0; g < r.slots.size(); ++g)
    if (std::find(slots.begin(), slots.end(), r.slots[g]) != slots.end())
      for (std::uint32_t q = 0; q < posed.groups[g].quadCount; ++q) m.quads.push_back(posed.mesh.quads[posed.groups[g].firstQuad + q]);
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (const auto& q : m.quads)
    for (int i = 0; i < 4; ++i)
      if (q[i] != q[(i + 1) % 4]) edges.insert({q[i], q[(i + 1) % 4]});
  std::vector<std::pair<std::uint32_t, std::uint32_t>> open;
  for (const auto& e : edges)
    if (!edges.count({e.second, e.first})) open.push_back(e);
  std::map<std::uint32_t, std::uint32_t> root;
  std::function<std::uint32_t(std::uint32_t)> find = [&](std::uint32_t v) {
    if (!root.count(v)) root[v] = v;
    return root[v] == v ? v : root[v] = find(root[v]);
  };
  for (const auto& [a, b] : open) root[find(a)] = find(b);
  std::map<std::uint32_t, std::pair<glm::dvec3, int>> centre;
  for (const auto& [a, b] : open) centre[find(a)].first += glm::dvec3(m.positions[a]), ++centre[find(a)].second;
  std::map<std::uint32_t, std::uint32_t> centreVertex;
  for (const auto& [k, c] : centre) {
    centreVertex[k] = std::uint32_t(m.positions.size());
    m.positions.push_back(glm::vec3(c.first / double(c.second)));
  }
  for (const auto& [a, b] : open) {
    const std::uint32_t c = centreVertex[find(a)];
    m.quads.push_back({b, a, c, c});  // the open edge walked the other way: the fan faces out as the skin does
  }
  return m;
}

// How many of `points` lie inside `surface` (ray winding, tests/common/parity_inside.h).
int insideCount(const QuadMesh& surface, const std::vector<glm::vec3>& points) {
  return int(points.size()) - parity::outsideByWinding(surface, points);
}

// The merged vertices of the posed skin's `slot` group that no quad of `others` uses (a part's own
// skin without its seam to them, which lies on their surface).
std::vector<glm::vec3> ownVertices(const PoseRig& r, const MergedSurface& posed, Slot slot, const std::vector<Slot>& others) {
  std::set<std::uint32_t> theirs, mine;
  for (std::size_t g = 0; g < r.slots.size(); ++g) {
    const bool other = std::find(others.begin(), others.end(), r.slots[g]) != others.end();
    if (!other && r.slots[g] != slot) continue;
    for (std::uint32_t q = 0; q < posed.groups[g].quadCount; ++q)
      for (std::uint32_t v : posed.mesh.quads[posed.groups[g].firstQuad + q]) (other ? theirs : mine).insert(v);
  }
  std::vector<glm::vec3> out;
  for (std::uint32_t v : mine)
    if (!theirs.count(v)) out.push_back(posed.mesh.positions[v]);
  return out;
}

int jointOf(const Rig& rig, Slot s) {
  for (std::size_t j = 0; j < rig.joints.size(); ++j)
    if (rig.joints[j].slot == s) return int(j);
  return -1;
}

struct Frames {
  std::vector<glm::mat4> global;
  glm::vec3 head(int j) const { return glm::vec3(global[std::size_t(j)][3]); }
  glm::vec3 axis(int j, int k = 1) const { return glm::normalize(glm::vec3(global[std::size_t(j)][k])); }
};

Frames posedFrames(const Rig& rig, const Pose& pose) { return {globalTransforms(rig, posedLocals(rig, pose))}; }

float degreesBetween(glm::vec3 a, glm::vec3 b) {
  return glm::degrees(std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f)));
}

// The weights with every helper joint's weight given back to its joint and its parent, half each:
// the blend the heat gave, skinned with no helper.
SkinWeights withoutHelpers(const Rig& rig, const SkinWeights& w) {
  SkinWeights out = w;
  for (VertexWeights& v : out.vertices) {
    std::map<int, float> sum;
    for (int k = 0; k < v.count; ++k) {
      const RigJoint& j = rig.joints[v.joint[std::size_t(k)]];
      if (!j.helper()) sum[v.joint[std::size_t(k)]] += v.weight[std::size_t(k)];
      else sum[j.halfOf] += 0.5f * v.weight[std::size_t(k)], sum[j.parent] += 0.5f * v.weight[std::size_t(k)];
    }
    REQUIRE(sum.size() <= std::size_t(kMaxInfluences + 1));
    v = VertexWeights{};
    for (const auto& [j, x] : sum)
      if (v.count < kMaxInfluences) v.joint[std::size_t(v.count)] = std::uint16_t(j), v.weight[std::size_t(v.count++)] = x;
  }
  return out;
}

float lineDistance(const glm::vec3& p, const glm::vec3& origin, const glm::vec3& dir) {
  const glm::vec3 d = p - origin;
  return glm::length(d - glm::dot(d, dir) * dir);
}

// Of the skin within `radius` of joint j's head at rest and at least kOffAxis of it from its hinge
// (the axis its pose turns it about), the smallest ratio of its posed distance from the posed
// hinge to its rest distance: 1 where the skin keeps its girth round the joint, near 0 where it
// collapses onto the hinge (linear blend skinning's candy wrapper).
float girthKept(const PoseRig& r, const Pose& pose, const std::vector<glm::vec3>& posed, int j, float radius) {
  constexpr float kOffAxis = 0.15f;  // of the radius: vertices on the hinge itself have no girth to keep
  const Frames rest = posedFrames(r.rig, {}), now = posedFrames(r.rig, pose);
  const int parent = r.rig.joints[std::size_t(j)].parent;
  // The joint's turn relative to its parent, in its rest frame: the axis of the bend.
  const glm::quat bend = glm::inverse(glm::quat_cast(glm::mat3(now.global[std::size_t(parent)])) *
                                      glm::inverse(glm::quat_cast(glm::mat3(rest.global[std::size_t(parent)]))) *
                                      glm::quat_cast(glm::mat3(rest.global[std::size_t(j)]))) *
                         glm::quat_cast(glm::mat3(now.global[std::size_t(j)]));
  const glm::vec3 local = glm::normalize(glm::axis(bend));
  const glm::vec3 restAxis = glm::mat3(rest.global[std::size_t(j)]) * local;
  const glm::vec3 nowAxis = glm::mat3(now.global[std::size_t(j)]) * local;
  float worst = 1e9f;
  for (std::size_t v = 0; v < posed.size(); ++v) {
    const glm::vec3& p0 = r.welded.mesh.positions[v];
    if (glm::length(p0 - rest.head(j)) > radius) continue;
    const float d0 = lineDistance(p0, rest.head(j), restAxis);
    if (d0 < kOffAxis * radius) continue;
    worst = std::min(worst, lineDistance(posed[v], now.head(j), nowAxis) / d0);
  }
  return worst;
}

}  // namespace

TEST_CASE("wings folded: folded at the elbow and the wrist, the hand beside the body near the shoulder", "[rig][pose][presets]") {
  for (const char* name : {"dragon", "griffin", "pegasus"}) {
    INFO(name);
    const Posed& c = creature(name);
    const Rig& rig = c.rig.rig;
    const Pose pose = applyPosePreset(PosePreset::WingsFolded, rig, c.plan, {});
    const Frames f = posedFrames(rig, pose);
    for (Side side : {Side::Left, Side::Right}) {
      const int upper = jointOf(rig, *instanceSlot(slotOf(Region::UpperArm, side), 2));
      const int fore = jointOf(rig, *instanceSlot(slotOf(Region::Forearm, side), 2));
      const Slot manus = *instanceSlot(slotOf(Region::Manus, side), 2);
      const int hand = jointOf(rig, manus);
      REQUIRE((upper >= 0 && fore >= 0 && hand >= 0));
      // A fold, not a sweep: each segment doubles back along the one before.
      constexpr float kFoldedJoint = 125;  // degrees between a segment and the next (0: straight on)
      CHECK(degreesBetween(f.axis(upper), f.axis(fore)) > kFoldedJoint);
      CHECK(degreesBetween(f.axis(fore), f.axis(hand)) > kFoldedJoint);
      // Every bit of the hand's skin lies within about half the wing's reach (spread: its tip's
      // distance from the shoulder at rest) of the shoulder, and beside the body: out from the
      // midplane no further than the shoulder is, plus 0.4 of the reach (the upper arm holds the
      // elbow off the flank, so the folded wing hangs outside the trunk, and a membrane deeper
      // than the body is high hangs further out, over the ground: the tests below).
      const glm::vec3 shoulder = f.head(upper);
      float reach = 0;
      for (const glm::vec3& v : c.state->part(manus)->skin.positions) reach = std::max(reach, glm::length(v - shoulder));
      const PosedCreature p = poseCreature(c.rig, c.state, pose);
      REQUIRE(p.ok());
      float farthest = 0, outmost = 0;
      for (const glm::vec3& v : p.state->part(manus)->skin.positions) {
        farthest = std::max(farthest, glm::length(v - shoulder));
        outmost = std::max(outmost, std::abs(v.x) - std::abs(shoulder.x));
      }
      CHECK(farthest < 0.6f * reach);
      CHECK(outmost < 0.4f * reach);
    }
  }
}

TEST_CASE("wings folded: the skin keeps its girth round the folded elbow and wrist, which it would not without helper joints",
          "[rig][pose][presets]") {
  const Posed& c = creature("dragon");
  const Rig& rig = c.rig.rig;
  const Pose pose = applyPosePreset(PosePreset::WingsFolded, rig, c.plan, {});
  const PosedCreature p = poseCreature(c.rig, c.state, pose);
  REQUIRE(p.ok());
  const std::vector<glm::mat4> globals = globalTransforms(rig, posedLocals(rig, pose));
  const std::vector<glm::vec3> plain =
      skinPositions(c.rig.welded.mesh.positions, withoutHelpers(rig, c.rig.weights), globals, c.rig.inverseBind);
  // Linear blend skinning shrinks the skin half way round a bend of A degrees to cos(A/2) of its
  // distance from the hinge; a helper joint halves each blend's angle. At this wing's folds (the
  // elbow bent to 152 degrees between the segments, the wrist to 172) the skin keeps, measured,
  // 0.38 and 0.17 of its girth without helpers, 0.77 and 0.74 with them.
  constexpr float kKept = 0.7f;
  for (Slot s : {Slot::LtForearm2, Slot::LtManus2, Slot::RtForearm2, Slot::RtManus2}) {
    INFO(slotName(s));
    const int j = jointOf(rig, s);
    REQUIRE(j >= 0);
    const float radius = 0.35f * rig.joints[std::size_t(rig.joints[std::size_t(j)].parent)].length;
    CHECK(girthKept(c.rig, pose, p.welded.mesh.positions, j, radius) > kKept);
    CHECK(girthKept(c.rig, pose, plain, j, radius) < kKept);
  }
}

TEST_CASE("centaur rear up: the horse body pitches up from the hips, the human chest stays upright", "[rig][pose][presets]") {
  const Posed& c = creature("centaur");
  const Rig& rig = c.rig.rig;
  const Frames rest = posedFrames(rig, {});
  const Frames rear = posedFrames(rig, applyPosePreset(PosePreset::RearUp, rig, c.plan, {}));
  // The horse's chest: its first joint (the last thoracic) runs forward along the spine.
  const int horse = jointOf(rig, Slot::Chest);
  CHECK(degreesBetween(rear.axis(horse), rest.axis(horse)) > 30);
  // The human chest's up: from its waist (the first joint of Chest#2) to its top (its last
  // joint's tail), within 20 degrees of the world's up, and not leaning back.
  std::vector<int> chest2;
  for (std::size_t j = 0; j < rig.joints.size(); ++j)
    if (rig.joints[j].slot == Slot::Chest2) chest2.push_back(int(j));
  REQUIRE(chest2.size() > 3);
  auto up = [&](const Frames& f) {
    const int top = chest2.back();
    return f.head(top) + f.axis(top) * rig.joints[std::size_t(top)].length - f.head(chest2.front());
  };
  constexpr float kUpright = 20;  // degrees from the world's up
  CHECK(degreesBetween(up(rest), {0, 1, 0}) < kUpright);
  CHECK(degreesBetween(up(rear), {0, 1, 0}) < kUpright);
  CHECK(glm::normalize(up(rear)).z > -0.05f);  // +Z is forward: no lean back
}

TEST_CASE("centaur gaits: the human half swings its arms and turns its torso", "[rig][pose][presets]") {
  const Posed& c = creature("centaur");
  const Rig& rig = c.rig.rig;
  const Frames rest = posedFrames(rig, {});
  const int top = [&] {
    int t = -1;
    for (std::size_t j = 0; j < rig.joints.size(); ++j)
      if (rig.joints[j].slot == Slot::Chest2) t = int(j);
    return t;
  }();
  for (PosePreset p : {PosePreset::Walk, PosePreset::Run}) {
    INFO(posePresetName(p));
    const Frames f = posedFrames(rig, applyPosePreset(p, rig, c.plan, {}));
    for (Slot hand : {Slot::LtManus3, Slot::RtManus3}) {
      const int j = jointOf(rig, hand);
      REQUIRE(j >= 0);
      CHECK(glm::length(f.head(j) - rest.head(j)) > 0.08f);  // metres: a swing, not a shiver
    }
    // The right hand forward, the left back (the left foreleg leads).
    CHECK(f.head(jointOf(rig, Slot::RtManus3)).z > f.head(jointOf(rig, Slot::LtManus3)).z + 0.1f);
    // The torso turned about the vertical: its top's sideways axis is no longer square across.
    CHECK(degreesBetween(f.axis(top, 0), rest.axis(top, 0)) > 5);
  }
}

TEST_CASE("run and walk differ: a run's stride is longer", "[rig][pose][presets]") {
  // The stride: how far apart, fore and aft, the foremost and hindmost feet are (a biped's: its pedes).
  auto stride = [](const Posed& c, const Pose& pose) {
    const PosedCreature p = poseCreature(c.rig, c.state, pose);
    REQUIRE(p.ok());
    float lo = 1e9f, hi = -1e9f;
    for (Slot s : {Slot::LtManus, Slot::RtManus, Slot::LtPes, Slot::RtPes})
      if (const PartState* part = p.state->part(s); part && (c.plan.quadruped || slotRegion(s) == Region::Pes))
        for (const glm::vec3& v : part->skin.positions) lo = std::min(lo, v.z), hi = std::max(hi, v.z);
    return hi - lo;
  };
  constexpr float kLonger = 1.15f;  // a run's feet reach at least this much further apart than a walk's
  for (const char* name : {"dragon", "griffin", "centaur", "horse_on_cat_legs", "long_necked_dog", "werewolf"}) {
    INFO(name);
    const Posed& c = creature(name);
    const float walk = stride(c, applyPosePreset(PosePreset::Walk, c.rig.rig, c.plan, {}));
    const float run = stride(c, applyPosePreset(PosePreset::Run, c.rig.rig, c.plan, {}));
    CHECK(run > kLonger * walk);
  }
}

namespace {

// A foot's lowest point in the posed state, and the posed skin's (the ground a picture stands on).
float lowestOf(const std::vector<glm::vec3>& points) {
  float lo = 1e9f;
  for (const glm::vec3& p : points) lo = std::min(lo, p.y);
  return lo;
}

constexpr float kPlanted = 0.004f;  // metres: a foot this near the ground stands on it (a sole's skin is a few mm coarse)

}  // namespace

TEST_CASE("walk: the feet are planted on one ground, a quadruped's diagonal with one foot lifted, not a prance",
          "[rig][pose][presets][ground]") {
  int legged = 0;
  for (const std::string& name : exampleNames()) {
    INFO(name);
    const Posed& c = creature(name);
    if (!c.plan.legs) continue;
    ++legged;
    const Pose walk = applyPosePreset(PosePreset::Walk, c.rig.rig, c.plan, {});
    const PosedCreature p = poseCreature(c.rig, c.state, walk);
    REQUIRE(p.ok());
    const float ground = lowestOf(p.welded.mesh.positions);
    int planted = 0;
    for (const PartSkin& f : c.plan.soles) {
      const float bottom = lowestOf(p.state->part(f.slot)->skin.positions);
      INFO(slotName(f.slot) << " " << bottom - ground << " m above the ground");
      planted += bottom - ground < kPlanted ? 1 : 0;
    }
    // A biped's contact: both feet down; a quadruped's walk: three, the fourth swinging.
    CHECK(planted >= (c.plan.quadruped ? 3 : 2));
    // The ground stays where the creature stood within a few centimetres (of its leg's length):
    // the hips come down a little in a step, as they do, but it is no crouch.
    const float restGround = lowestOf(c.rig.welded.mesh.positions);
    const float leg = c.rig.rig.joints[std::size_t(jointOf(c.rig.rig, Slot::LtThigh))].head.y - restGround;
    CHECK(ground - restGround > -kPlanted);
    CHECK(ground - restGround < 0.08f * leg);
    if (!c.plan.quadruped) continue;
    // The swinging foot (the left fore) is clear of the ground but below the planted foreleg's
    // wrist: a walk's low swing, not a prance's raised knee.
    const float lifted = lowestOf(p.state->part(Slot::LtManus)->skin.positions) - ground;
    const float wrist = posedFrames(c.rig.rig, walk).head(jointOf(c.rig.rig, Slot::RtManus)).y - ground;
    INFO("lifted " << lifted << " m, the planted wrist at " << wrist << " m");
    CHECK(lifted > 0.15f * wrist);
    CHECK(lifted < wrist);
  }
  CHECK(legged >= 6);
}

TEST_CASE("rear up: the hind feet stay planted on one ground", "[rig][pose][presets][ground]") {
  for (const std::string& name : exampleNames()) {
    INFO(name);
    const Posed& c = creature(name);
    if (!c.plan.quadruped) continue;
    const PosedCreature p = poseCreature(c.rig, c.state, applyPosePreset(PosePreset::RearUp, c.rig.rig, c.plan, {}));
    REQUIRE(p.ok());
    const float ground = lowestOf(p.welded.mesh.positions);
    for (Slot s : {Slot::LtPes, Slot::RtPes}) {
      INFO(slotName(s));
      CHECK(lowestOf(p.state->part(s)->skin.positions) - ground < kPlanted);
    }
  }
}

TEST_CASE("biped walk and run: the hands swing clear of the hips and thighs", "[rig][pose][presets][clear]") {
  int bipeds = 0;
  for (const std::string& name : exampleNames()) {
    INFO(name);
    const Posed& c = creature(name);
    if (!c.plan.legs || c.plan.quadruped || c.plan.wings.size() > 0) continue;
    ++bipeds;
    const std::vector<Slot> hips{Slot::Chest, Slot::Abdomen, Slot::LtThigh, Slot::RtThigh};
    for (PosePreset pose : {PosePreset::Walk, PosePreset::Run}) {
      INFO(posePresetName(pose));
      const PosedCreature p = poseCreature(c.rig, c.state, applyPosePreset(pose, c.rig.rig, c.plan, {}));
      REQUIRE(p.ok());
      const QuadMesh body = closedGroups(c.rig, p.welded, hips);
      for (Slot hand : {Slot::LtManus, Slot::RtManus}) {
        INFO(slotName(hand));
        CHECK(insideCount(body, p.state->part(hand)->skin.positions) == 0);
      }
    }
  }
  CHECK(bipeds >= 2);
}

TEST_CASE("wings folded: no wing skin inside the trunk, counted by ray winding", "[rig][pose][presets][clear]") {
  int winged = 0;
  for (const std::string& name : exampleNames()) {
    INFO(name);
    const Posed& c = creature(name);
    if (c.plan.wings.empty()) continue;
    ++winged;
    const PosedCreature p = poseCreature(c.rig, c.state, applyPosePreset(PosePreset::WingsFolded, c.rig.rig, c.plan, {}));
    REQUIRE(p.ok());
    const std::vector<Slot> trunk{Slot::Chest, Slot::Abdomen};
    const QuadMesh body = closedGroups(c.rig, p.welded, trunk);
    // The trunk closed is a closed surface: our fans leave no open edge.
    REQUIRE(parity::boundaryEdgeCount(body) == 0);
    // The socket, where the wing's skin blends into the trunk's by the skin weights (a ring about
    // the shoulder, inside the trunk for a vertex or two even spread, and the dragon's five at
    // rest by how its part was built), is the weights' concern; everything of the wing further out
    // is the pose's, and outside.
    constexpr float kSocket = 0.55f;  // of the upper arm's length, from its head at rest
    const Frames rest = posedFrames(c.rig.rig, {});
    float lowestWing = 1e9f;
    for (Slot s : c.plan.wings) {
      INFO(slotName(s));
      const Slot upper = *instanceSlot(slotOf(Region::UpperArm, slotSide(s)), 2);
      const int shoulder = jointOf(c.rig.rig, upper);
      const float socket = kSocket * c.rig.rig.joints[std::size_t(shoulder)].length;
      const std::vector<glm::vec3> atRest = ownVertices(c.rig, c.rig.welded, s, trunk);
      const std::vector<glm::vec3> folded = ownVertices(c.rig, p.welded, s, trunk);
      REQUIRE(atRest.size() == folded.size());
      std::vector<glm::vec3> wing;
      for (std::size_t v = 0; v < folded.size(); ++v)
        if (glm::length(atRest[v] - rest.head(shoulder)) > socket) wing.push_back(folded[v]);
      REQUIRE(wing.size() * 2 > atRest.size());
      CHECK(insideCount(body, wing) == 0);
      lowestWing = std::min(lowestWing, lowestOf(folded));
    }
    // Laid along the flank, clear of the ground the feet stand on.
    float feet = 1e9f;
    for (const PartSkin& f : c.plan.soles) feet = std::min(feet, lowestOf(p.state->part(f.slot)->skin.positions));
    CHECK(lowestWing > feet);
  }
  CHECK(winged >= 3);
}

TEST_CASE("the folded wings' trunk volume agrees with the ray winding count", "[rig][pose][presets][clear]") {
  // The pose's own inside test (engine/rig/pose_clearance.h: one vertical ray per part, over a
  // grid) against this file's (ray winding on the trunk closed by our own fans), at rest, on
  // every bone vertex of the creature and every vertex of the wings' skin a little way out along
  // the wing from where it is and a little way in: points on both sides of the trunk's wall.
  for (const char* name : {"dragon", "griffin"}) {
    INFO(name);
    const Posed& c = creature(name);
    REQUIRE(!c.plan.trunk.empty());
    const std::vector<Slot> trunk{Slot::Chest, Slot::Abdomen};
    const QuadMesh body = closedGroups(c.rig, c.rig.welded, trunk);
    std::vector<glm::vec3> points;
    for (const auto& part : c.state->parts)
      if (part)
        for (const BoneState& b : part->bones) points.insert(points.end(), b.mesh.positions.begin(), b.mesh.positions.end());
    for (const PartSkin& w : c.plan.wingSkins)
      for (const glm::vec3& v : w.points) points.push_back(v), points.push_back(glm::vec3(0.8f * v.x, v.y, v.z));
    int inside = 0, agree = 0;
    for (const glm::vec3& p : points) {
      const bool ours = c.plan.trunk.inside(p), theirs = insideCount(body, {p}) == 1;
      inside += ours ? 1 : 0;
      agree += ours == theirs ? 1 : 0;
    }
    INFO(points.size() << " points, " << inside << " inside by the pose's test, " << agree << " agree");
    CHECK(inside > int(points.size()) / 10);
    // The two closings differ where the holes are fanned (the welded trunk's seams against each
    // part's own border, measured: 20 of the dragon's 19,530 points, all at its wing sockets, 15
    // of the griffin's 16,698), so a point there may go either way; on the midline (a vertical
    // ray along the skin's midline edges) 270 went wrong before the ray leaned.
    CHECK(points.size() - std::size_t(agree) <= points.size() / 500);
  }
}

TEST_CASE("the inside count sees what is inside the trunk", "[rig][pose][presets][clear]") {
  // The checks above can fail: the trunk's own thoracic vertebrae are inside its closed skin, every
  // vertex (but the first's, which reaches into the neck past the fan across the neck's hole), and
  // the griffin's left forearm moved into the chest is mostly inside too.
  const Posed& c = creature("griffin");
  const std::vector<Slot> trunk{Slot::Chest, Slot::Abdomen};
  const QuadMesh body = closedGroups(c.rig, c.rig.welded, trunk);
  std::vector<glm::vec3> bones, sunk;
  for (const BoneState& b : c.state->part(Slot::Chest)->bones)
    if (b.name.rfind("Thoracic", 0) == 0 && b.name != "Thoracic01") bones.insert(bones.end(), b.mesh.positions.begin(), b.mesh.positions.end());
  REQUIRE(bones.size() > 100);
  CHECK(insideCount(body, bones) == int(bones.size()));
  // The left forearm's skin moved (no turn) so that its middle is where the middle of the thoracics is.
  glm::vec3 middle(0), forearm(0);
  for (const glm::vec3& v : bones) middle += v / float(bones.size());
  const std::vector<glm::vec3>& skin = c.state->part(Slot::LtForearm)->skin.positions;
  for (const glm::vec3& v : skin) forearm += v / float(skin.size());
  for (const glm::vec3& v : skin) sunk.push_back(v - forearm + middle);
  CHECK(insideCount(body, sunk) > int(sunk.size()) * 3 / 4);
}
