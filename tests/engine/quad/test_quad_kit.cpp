#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "engine/quad/quad_kit.h"
#include "engine/mesh_checks.h"

using namespace bm::quad;
using bm::QuadMesh;

namespace {

glm::vec3 mirror(const glm::vec3& p) { return {-p.x, p.y, p.z}; }

// Every face of the part points away from the segment [from, to] (its body axis): no quad of a
// relaxed socket is flipped. Returns the number of offending faces.
int facesPointingInward(const QuadMesh& m, const glm::vec3& from, const glm::vec3& to) {
  int bad = 0;
  const glm::vec3 axis = to - from;
  for (const auto& q : m.quads) {
    const glm::vec3 a = m.positions[q[0]], b = m.positions[q[1]], c = m.positions[q[2]],
                    d = m.positions[q[3]];
    const glm::vec3 n = glm::cross(c - a, d - b);
    const glm::vec3 mid = 0.25f * (a + b + c + d);
    const float t = std::clamp(glm::dot(mid - from, axis) / glm::dot(axis, axis), 0.0f, 1.0f);
    if (glm::dot(n, mid - (from + axis * t)) <= 0.0f) ++bad;
  }
  return bad;
}

// All-quad, manifold, consistently oriented, closed except at exactly `borders`, no degenerate
// quad, positive enclosed volume.
void requireSoundPart(const QuadMesh& m, const bm::BorderLoops& borders) {
  const auto topo = bm::checkQuadTopology(m);
  INFO(topo.firstProblem);
  REQUIRE(topo.ok());
  const auto closed = bm::checkClosedExceptBorders(m, borders);
  INFO(closed.firstProblem);
  REQUIRE(closed.ok());
  CHECK(bm::degenerateQuads(m, 1e-8f).empty());
  CHECK(bm::enclosedVolume(m, borders) > 0.0);
}

std::vector<RingFrame> framesAlongZ(float z0, float z1, int rings, float y = 0) {
  std::vector<RingFrame> f;
  for (int i = 0; i < rings; ++i) {
    const float t = rings == 1 ? 0.0f : float(i) / float(rings - 1);
    f.push_back({{0, y, z0 + (z1 - z0) * t}, {0, 0, 1}, {0, 1, 0}});
  }
  return f;
}

// A chest-like part: a 24-ring trunk tube, the rear ring open (ChestAbdomen), a 6x6 front cap
// with a 4x4 neck hole (NeckChest, 16), and a 3x3 shoulder hole on each side (12).
struct ChestFixture {
  QuadMesh mesh;
  Tube tube;
  VertexLoop rear, neck, leftShoulder, rightShoulder;
  RingFrame neckFrame, shoulderFrame;
  CrossSection neckSection, shoulderSection;
  SocketStats shoulderStats;
};

ChestFixture buildChest() {
  ChestFixture c;
  const auto frames = framesAlongZ(-0.3f, 0.3f, 7);
  std::vector<CrossSection> sections;
  for (int i = 0; i < 7; ++i) sections.push_back({0.15f, 0.2f, 2.5f, 0.0f});
  c.tube = addTube(c.mesh, frames, sections, 24);
  c.rear = c.tube.rings.front();
  CapOptions capOpt;
  capOpt.height = 0.08f;
  const Cap front = addCap(c.mesh, c.tube.rings.back(), capOpt);
  c.neck = cutCapHole(c.mesh, front, 1, 1, 4, 4);
  // Left shoulder: columns 5..7 around ring vertex 6 (the +X side), ring spans 2..4.
  c.leftShoulder = cutTubeHole(c.mesh, c.tube, 2, 3, 5, 3);
  // Right: the mirror columns (column j <-> K - 1 - j).
  c.rightShoulder = cutTubeHole(c.mesh, c.tube, 2, 3, 16, 3);

  c.neckFrame = {{0, 0.04f, 0.34f}, {0, 0.3f, 1}, {0, 1, 0}};
  c.neckSection = {0.08f, 0.08f, 2.0f, 0.0f};
  SocketOptions neckOpt;
  neckOpt.frame = c.neckFrame;
  neckOpt.section = c.neckSection;
  shapeSocket(c.mesh, c.neck, neckOpt);

  c.shoulderFrame = {{0.16f, -0.03f, 0.05f}, {1, -0.3f, 0}, {0, 1, 0}};
  c.shoulderSection = {0.07f, 0.07f, 2.0f, 0.0f};
  SocketOptions left;
  left.frame = c.shoulderFrame;
  left.section = c.shoulderSection;
  c.shoulderStats = shapeSocket(c.mesh, c.leftShoulder, left);
  SocketOptions right = left;
  right.frame = mirrorFrame(c.shoulderFrame);
  shapeSocket(c.mesh, c.rightShoulder, right);

  const auto remap = dropUnusedVertices(c.mesh);
  for (VertexLoop* l : {&c.rear, &c.neck, &c.leftShoulder, &c.rightShoulder}) remapLoop(remap, *l);
  for (auto& r : c.tube.rings) remapLoop(remap, r);
  const MirrorPairing pairing = pairMirrorVertices(c.mesh);
  symmetrize(c.mesh, pairing);
  // The right socket as the mirror of the left, index for index.
  c.rightShoulder = mirrorLoop(pairing, c.leftShoulder);
  return c;
}

// A limb: 12-ring tube starting at `frame`, running `length` along its tangent.
QuadMesh buildLimb(const RingFrame& frame, const CrossSection& section, float length, int rings,
                   VertexLoop& proximal, VertexLoop& distal) {
  QuadMesh m;
  std::vector<RingFrame> frames;
  std::vector<CrossSection> sections;
  const glm::vec3 t = glm::normalize(frame.tangent);
  for (int i = 0; i < rings; ++i) {
    RingFrame f = frame;
    f.centre += t * (length * float(i) / float(rings - 1));
    frames.push_back(f);
    CrossSection s = section;
    s.halfWidth *= 1.0f - 0.3f * float(i) / float(rings - 1);
    s.halfHeight *= 1.0f - 0.3f * float(i) / float(rings - 1);
    sections.push_back(s);
  }
  const Tube tube = addTube(m, frames, sections, 12);
  proximal = tube.rings.front();
  distal = tube.rings.back();
  return m;
}

}  // namespace

TEST_CASE("ring convention: vertex 0 on top, K/4 on the side, mirror-symmetric", "[quad_kit]") {
  const RingFrame f{{0, 1, 2}, {0, 0, 1}, {0, 1, 0}};
  const CrossSection s{0.3f, 0.2f, 3.0f, 0.05f};
  QuadMesh m;
  const VertexLoop ring = addRing(m, f, s, 24);
  REQUIRE(ring.size() == 24);
  CHECK(ring.front() == 0);
  const auto p = [&](int k) { return m.positions[ring[std::size_t(k)]]; };
  CHECK(p(0).x == Approx(0).margin(1e-6));
  CHECK(p(0).y == Approx(1.25));
  CHECK(p(6).x == Approx(0.3));  // +X: s = up x tangent = Y x Z
  CHECK(p(6).y == Approx(1.05));
  CHECK(p(12).y == Approx(0.85));
  CHECK(p(18).x == Approx(-0.3));
  for (int k = 1; k < 12; ++k) {
    CHECK(p(24 - k).x == Approx(-p(k).x).margin(1e-6));
    CHECK(p(24 - k).y == Approx(p(k).y).margin(1e-6));
    CHECK(p(k).z == Approx(2));
  }
  // Equal arc length within a quadrant.
  for (int k = 1; k < 6; ++k)
    CHECK(glm::length(p(k + 1) - p(k)) == Approx(glm::length(p(1) - p(0))).epsilon(0.02));
  // Every point on the superellipse.
  for (int k = 0; k < 24; ++k) {
    const double x = std::abs(p(k).x) / 0.3, y = std::abs(p(k).y - 1.05) / 0.2;
    CHECK(std::pow(x, 3.0) + std::pow(y, 3.0) == Approx(1.0).epsilon(0.01));
  }
  // Two rings built the same way coincide.
  const VertexLoop again = addRing(m, f, s, 24);
  for (int k = 0; k < 24; ++k) CHECK(m.positions[again[std::size_t(k)]] == p(k));
}

TEST_CASE("tube closed by two domed caps is a sound closed surface", "[quad_kit]") {
  for (int K : {4, 8, 12, 16, 24}) {
    INFO("ring size " << K);
    QuadMesh m;
    const auto frames = framesAlongZ(-0.5f, 0.5f, 4);
    std::vector<CrossSection> sections(4, CrossSection{0.3f, 0.25f, 2.0f, 0.0f});
    const Tube tube = addTube(m, frames, sections, K);
    CHECK(m.quads.size() == std::size_t(3 * K));
    CapOptions opt;
    opt.height = 0.2f;
    const Cap back = addCap(m, tube.rings.front(), opt);
    const Cap front = addCap(m, tube.rings.back(), opt);
    CHECK(back.n == K / 4);
    CHECK(m.quads.size() == std::size_t(3 * K + 2 * (K / 4) * (K / 4)));
    requireSoundPart(m, {});
    CHECK(bm::boundaryLoops(m).empty());
    // (The axis stops short of the ends so that a flat one-quad cap has a direction.)
    CHECK(facesPointingInward(m, {0, 0, -0.4f}, {0, 0, 0.4f}) == 0);
    // The domes bulge outwards along the axis.
    if (K >= 8) {
      CHECK(m.positions[front.at(K / 8, K / 8)].z > 0.6f);
      CHECK(m.positions[back.at(K / 8, K / 8)].z < -0.6f);
    }
  }
}

TEST_CASE("domes stay sound on boxy, flat and tall settings", "[quad_kit]") {
  for (float exponent : {1.5f, 2.0f, 4.0f})
    for (float height : {0.0f, 0.1f, 0.3f})
      for (int K : {12, 16, 24}) {
        INFO("exponent " << exponent << " height " << height << " K " << K);
        QuadMesh m;
        const Tube tube = addTube(m, framesAlongZ(-0.2f, 0.2f, 3),
                                  std::vector<CrossSection>(3, {0.3f, 0.18f, exponent, 0.02f}), K);
        CapOptions opt;
        opt.height = height;
        addCap(m, tube.rings.back(), opt);
        requireSoundPart(m, {tube.rings.front()});
        CHECK(facesPointingInward(m, {0, 0.02f, -0.2f}, {0, 0.02f, 0.15f}) == 0);
      }
}

TEST_CASE("a cap on a bare ring faces the given outward direction", "[quad_kit]") {
  QuadMesh m;
  const VertexLoop ring = addRing(m, {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}}, {0.2f, 0.2f, 2, 0}, 16);
  CapOptions opt;
  opt.outward = {0, 0, -1};
  opt.height = 0.1f;
  const Cap cap = addCap(m, ring, opt);
  const auto& q = m.quads.front();
  const glm::vec3 n = glm::cross(m.positions[q[2]] - m.positions[q[0]],
                                 m.positions[q[3]] - m.positions[q[1]]);
  CHECK(n.z < 0);
  CHECK(m.positions[cap.at(2, 2)].z == Approx(-0.1f));
  CHECK(bm::checkQuadTopology(m).ok());
  CHECK(bm::checkClosedExceptBorders(m, {ring}).ok());
}

TEST_CASE("chest: 24 rear ring, 16 neck hole, two 12 shoulder holes, relaxed", "[quad_kit]") {
  const ChestFixture c = buildChest();
  CHECK(c.rear.size() == 24);
  CHECK(c.neck.size() == 16);
  CHECK(c.leftShoulder.size() == 12);
  CHECK(c.rightShoulder.size() == 12);
  requireSoundPart(c.mesh, {c.rear, c.neck, c.leftShoulder, c.rightShoulder});
  CHECK(bm::boundaryLoops(c.mesh).size() == 4);
  CHECK(bm::checkQuadTopology(c.mesh).unusedVertices == 0);
  // No flipped face near the sockets: all point away from the trunk axis.
  CHECK(facesPointingInward(c.mesh, {0, 0, -0.3f}, {0, 0, 0.3f}) == 0);
  CHECK(c.shoulderStats.relaxedVertices > 0);
  CHECK(c.shoulderStats.maxRelaxMove > 0.0f);
  CHECK(c.shoulderStats.maxRelaxMove < c.shoulderStats.maxLoopMove);
  // The sockets sit on their rings, in the ring convention.
  for (int k = 0; k < 16; ++k)
    CHECK(glm::length(c.mesh.positions[c.neck[std::size_t(k)]] -
                      ringPoint(c.neckFrame, c.neckSection, 16, k)) < 1e-5f);
  for (int k = 0; k < 12; ++k) {
    const glm::vec3 l = c.mesh.positions[c.leftShoulder[std::size_t(k)]];
    CHECK(glm::length(l - ringPoint(c.shoulderFrame, c.shoulderSection, 12, k)) < 1e-5f);
    CHECK(glm::length(c.mesh.positions[c.rightShoulder[std::size_t(k)]] - mirror(l)) < 1e-6f);
  }
  // The rear ring is untouched by the socket relaxation and still the ring it was built as.
  const RingFrame rearFrame{{0, 0, -0.3f}, {0, 0, 1}, {0, 1, 0}};
  for (int k = 0; k < 24; ++k)
    CHECK(glm::length(c.mesh.positions[c.rear[std::size_t(k)]] -
                      ringPoint(rearFrame, {0.15f, 0.2f, 2.5f, 0.0f}, 24, k)) < 1e-6f);
}

TEST_CASE("chest borders pair index for index with limbs built on the same frame", "[quad_kit]") {
  const ChestFixture c = buildChest();
  VertexLoop proximal, distal;
  const QuadMesh leftArm = buildLimb(c.shoulderFrame, c.shoulderSection, 0.3f, 4, proximal, distal);
  requireSoundPart(leftArm, {proximal, distal});
  for (std::size_t k = 0; k < 12; ++k)
    CHECK(glm::length(leftArm.positions[proximal[k]] - c.mesh.positions[c.leftShoulder[k]]) < 1e-5f);
  // The right arm is the mirrored left: the same border indices meet the chest's right socket.
  const QuadMesh rightArm = bm::mirrored(leftArm);
  requireSoundPart(rightArm, {proximal, distal});
  CHECK(bm::enclosedVolume(rightArm, {proximal, distal}) ==
        Approx(bm::enclosedVolume(leftArm, {proximal, distal})));
  for (std::size_t k = 0; k < 12; ++k)
    CHECK(glm::length(rightArm.positions[proximal[k]] - c.mesh.positions[c.rightShoulder[k]]) <
          1e-5f);
  // The neck's rear ring, built on the neck frame, meets the neck hole.
  QuadMesh neck;
  const VertexLoop neckRing = addRing(neck, c.neckFrame, c.neckSection, 16);
  for (std::size_t k = 0; k < 16; ++k)
    CHECK(glm::length(neck.positions[neckRing[k]] - c.mesh.positions[c.neck[k]]) < 1e-5f);
}

TEST_CASE("abdomen: 24 front ring, 8 tail hole in a 6x6 cap, 12 hip holes", "[quad_kit]") {
  QuadMesh m;
  const auto frames = framesAlongZ(-0.6f, -0.3f, 5);
  std::vector<CrossSection> sections;
  for (int i = 0; i < 5; ++i) sections.push_back({0.15f - 0.01f * i, 0.2f - 0.015f * i, 2.5f, 0});
  const Tube tube = addTube(m, frames, sections, 24);
  VertexLoop front = tube.rings.back();
  CapOptions opt;
  opt.height = 0.06f;
  const Cap rear = addCap(m, tube.rings.front(), opt);
  VertexLoop tail = cutCapHole(m, rear, 2, 2, 2, 2);
  // Thighs low on the sides: columns 6..8 and the mirrors 15..17, ring spans 0..2.
  VertexLoop leftHip = cutTubeHole(m, tube, 0, 3, 6, 3);
  VertexLoop rightHip = cutTubeHole(m, tube, 0, 3, 15, 3);
  REQUIRE(tail.size() == 8);
  REQUIRE(leftHip.size() == 12);
  REQUIRE(rightHip.size() == 12);
  SocketOptions tailOpt;
  tailOpt.frame = {{0, 0.05f, -0.64f}, {0, 0, -1}, {0, 1, 0}};
  tailOpt.section = {0.04f, 0.04f, 2.0f, 0};
  shapeSocket(m, tail, tailOpt);
  SocketOptions hip;
  hip.frame = {{0.14f, -0.06f, -0.5f}, {1, -0.5f, 0}, {0, 1, 0}};
  hip.section = {0.06f, 0.06f, 2.0f, 0};
  shapeSocket(m, leftHip, hip);
  hip.frame = mirrorFrame(hip.frame);
  shapeSocket(m, rightHip, hip);
  requireSoundPart(m, {front, tail, leftHip, rightHip});
  CHECK(facesPointingInward(m, {0, 0, -0.6f}, {0, 0, -0.3f}) == 0);
  CHECK(bm::checkQuadTopology(m).unusedVertices == 1 + 4 + 4);
  const auto remap = dropUnusedVertices(m);
  for (VertexLoop* l : {&front, &tail, &leftHip, &rightHip}) remapLoop(remap, *l);
  requireSoundPart(m, {front, tail, leftHip, rightHip});
  CHECK(bm::checkQuadTopology(m).unusedVertices == 0);
  // The right hip shaped on the mirrored frame lists the mirror of the left the other way round.
  const VertexLoop rightAsMirror = mirroredRingOrder(rightHip);
  for (std::size_t k = 0; k < 12; ++k)
    CHECK(glm::length(m.positions[rightAsMirror[k]] - mirror(m.positions[leftHip[k]])) < 1e-5f);
}

TEST_CASE("head, limb and manus tubes with caps have one border each", "[quad_kit]") {
  SECTION("head: 16-ring neck border, tube, domed snout cap") {
    QuadMesh m;
    const auto frames = framesAlongZ(0.0f, 0.3f, 5, 0.5f);
    std::vector<CrossSection> s;
    for (int i = 0; i < 5; ++i) s.push_back({0.08f - 0.01f * i, 0.09f - 0.012f * i, 2.2f, 0});
    const Tube tube = addTube(m, frames, s, 16);
    CapOptions opt;
    opt.height = 0.05f;
    addCap(m, tube.rings.back(), opt);
    requireSoundPart(m, {tube.rings.front()});
    CHECK(tube.rings.front().size() == 16);
  }
  SECTION("manus: 12-ring wrist border, tube, 3x3 cap") {
    QuadMesh m;
    const RingFrame f{{0.2f, 0.1f, 0.1f}, {0, -1, 0}, {0, 0, 1}};
    VertexLoop wrist, distal;
    QuadMesh part = buildLimb(f, {0.03f, 0.025f, 2.0f, 0}, 0.08f, 3, wrist, distal);
    CapOptions opt;
    opt.height = 0.02f;
    const Cap toe = addCap(part, distal, opt);
    CHECK(toe.n == 3);
    requireSoundPart(part, {wrist});
    CHECK(facesPointingInward(part, f.centre, f.centre + glm::vec3(0, -0.08f, 0)) == 0);
  }
}

TEST_CASE("extrusions keep the part closed, all quads, and leave old vertices alone", "[quad_kit]") {
  QuadMesh m;
  VertexLoop wrist, distal;
  const RingFrame f{{0, 0, 0}, {0, 0, 1}, {0, 1, 0}};
  m = buildLimb(f, {0.04f, 0.03f, 2.0f, 0}, 0.1f, 3, wrist, distal);
  CapOptions opt;
  opt.height = 0.02f;
  const Cap cap = addCap(m, distal, opt);
  const auto before = m.positions;
  const double volume0 = bm::enclosedVolume(m, {wrist});

  // A 1x1 claw lump on the cap, two tapering segments.
  const auto claw = capFaces(m, cap, 1, 0, 1, 1);
  REQUIRE(claw.size() == 1);
  ExtrudeOptions e;
  e.distance = 0.02f;
  e.scale = 0.7f;
  const ExtrudeResult first = extrudePatch(m, claw, e);
  CHECK(first.sideQuads.size() == 4);
  CHECK(first.newVertices.size() == 4);
  e.shift = {0, -0.01f, 0};
  const ExtrudeResult second = extrudePatch(m, claw, e);
  CHECK(second.sideQuads.size() == 4);
  requireSoundPart(m, {wrist});
  CHECK(bm::enclosedVolume(m, {wrist}) > volume0);

  // Every vertex that existed before keeps its place unless it was inside a patch.
  int moved = 0;
  for (std::size_t i = 0; i < before.size(); ++i)
    if (m.positions[i] != before[i]) ++moved;
  CHECK(moved == 0);  // a 1x1 patch has no interior vertex: only copies move
  for (std::uint32_t v : wrist) CHECK(m.positions[v] == before[v]);
}

TEST_CASE("2x2 extrusion moves its interior vertex and keeps indices", "[quad_kit]") {
  QuadMesh m;
  const Tube tube = addTube(m, framesAlongZ(0, 0.4f, 4),
                            std::vector<CrossSection>(4, {0.1f, 0.1f, 2.0f, 0}), 16);
  const auto patch = tubeFaces(m, tube, 1, 2, 3, 2);
  REQUIRE(patch.size() == 4);
  const std::uint32_t centre = tube.rings[2][4];
  const glm::vec3 before = m.positions[centre];
  const std::size_t verts = m.positions.size();
  ExtrudeOptions e;
  e.distance = 0.05f;
  const ExtrudeResult r = extrudePatch(m, patch, e);
  CHECK(r.sideQuads.size() == 8);
  CHECK(m.positions.size() == verts + 8);
  CHECK(glm::length(m.positions[centre] - before) == Approx(0.05f));
  CHECK(m.positions[centre].x > before.x);  // column 4 sits on +X: it lifts outwards
  requireSoundPart(m, {tube.rings.front(), tube.rings.back()});
}

TEST_CASE("holes refuse patches that are not discs", "[quad_kit]") {
  QuadMesh m;
  const Tube tube = addTube(m, framesAlongZ(0, 0.4f, 4),
                            std::vector<CrossSection>(4, {0.1f, 0.1f, 2.0f, 0}), 12);
  const std::size_t quads = m.quads.size();
  // Two faces that only touch at a corner: two loops.
  const auto a = tubeFaces(m, tube, 1, 1, 0, 1);
  const auto b = tubeFaces(m, tube, 2, 1, 1, 1);
  std::vector<std::uint32_t> both{a[0], b[0]};
  CHECK(cutHole(m, both).empty());
  // A patch on the open end of the tube: it would merge with the border.
  CHECK(cutTubeHole(m, tube, 0, 1, 0, 2).empty());
  // A whole ring of faces: an annulus, not a disc.
  CHECK(cutTubeHole(m, tube, 1, 1, 0, 12).empty());
  CHECK(m.quads.size() == quads);
  // A proper patch works.
  CHECK(cutTubeHole(m, tube, 1, 1, 0, 2).size() == 6);
  CHECK(m.quads.size() == quads - 2);
}

TEST_CASE("mirrored part keeps its border indices and mirror pairing finds partners", "[quad_kit]") {
  VertexLoop proximal, distal;
  const RingFrame f{{0.2f, 0.0f, 0.0f}, {1, -0.2f, 0.1f}, {0, 1, 0}};
  QuadMesh left = buildLimb(f, {0.05f, 0.04f, 2.0f, 0}, 0.3f, 4, proximal, distal);
  addCap(left, distal, {0.03f});
  const QuadMesh right = bm::mirrored(left);
  requireSoundPart(left, {proximal});
  requireSoundPart(right, {proximal});
  for (std::size_t i = 0; i < left.positions.size(); ++i)
    CHECK(right.positions[i] == mirror(left.positions[i]));
  // Pairing on a symmetric centre part: the chest.
  const ChestFixture c = buildChest();
  const MirrorPairing p = pairMirrorVertices(c.mesh);
  CHECK(p.unmatched == 0);
  CHECK(p.maxError < 1e-6f);
  for (std::size_t i = 0; i < p.partner.size(); ++i) CHECK(p.partner[p.partner[i]] == i);
  // Ring vertices k and K - k of a trunk ring are partners; 0 and K/2 are their own.
  const auto& ring = c.rear;
  CHECK(p.partner[ring[0]] == ring[0]);
  CHECK(p.partner[ring[12]] == ring[12]);
  CHECK(p.partner[ring[5]] == ring[19]);
  CHECK(mirrorLoop(p, c.leftShoulder) == c.rightShoulder);
}

TEST_CASE("inside test on a sphere-like domed tube, with an open end capped by a fan",
          "[quad_kit]") {
  QuadMesh m;
  const auto frames = framesAlongZ(-0.25f, 0.25f, 5);
  std::vector<CrossSection> s;
  for (int i = 0; i < 5; ++i) {
    const float z = -0.25f + 0.125f * i;
    const float r = std::sqrt(std::max(0.0f, 0.36f - z * z));  // a sphere of radius 0.6, cut
    s.push_back({r, r, 2.0f, 0});
  }
  const Tube tube = addTube(m, frames, s, 16);
  addCap(m, tube.rings.back(), {0.3f});  // dome on the front; the back stays open (a border)
  const bm::BorderLoops borders{tube.rings.front()};
  requireSoundPart(m, borders);
  const bm::TriMesh closed = bm::capBorders(m, borders);
  CHECK(bm::pointInside(closed, {0, 0, 0}));
  CHECK(bm::pointInside(closed, {0.5f, 0, 0}));
  CHECK(bm::pointInside(closed, {0, 0, 0.45f}));   // inside the dome
  CHECK(bm::pointInside(closed, {0, 0, -0.24f}));  // just inside the fan-capped open end
  CHECK_FALSE(bm::pointInside(closed, {0.7f, 0, 0}));
  CHECK_FALSE(bm::pointInside(closed, {0, 0, 0.7f}));
  CHECK_FALSE(bm::pointInside(closed, {0, 0, -0.26f}));  // just outside the open end
  CHECK_FALSE(bm::pointInside(closed, {0, 0.7f, -0.1f}));
  const auto outside = bm::pointsOutside(closed, {{0, 0, 0}, {0, 0, 1}, {0.3f, 0.3f, 0}});
  CHECK(outside == std::vector<std::uint32_t>{1});
  // More than the polygonal tube alone (pi * integral of r^2 dz times the 16-gon's share, 0.52)
  // and less than that plus a half-ellipsoid dome of height 0.3 on the end ring (0.19).
  const double v = bm::enclosedVolume(closed);
  CHECK(v > 0.52);
  CHECK(v < 0.72);
}

TEST_CASE("orderLikeRing restores the ring convention of a reversed, rotated loop", "[quad_kit]") {
  QuadMesh m;
  const RingFrame f{{0.1f, 0.2f, 0.3f}, {1, 0.5f, 0}, {0, 1, 0.2f}};
  const CrossSection s{0.05f, 0.04f, 2.0f, 0};
  const VertexLoop ring = addRing(m, f, s, 12);
  VertexLoop shuffled(ring.rbegin(), ring.rend());
  std::rotate(shuffled.begin(), shuffled.begin() + 5, shuffled.end());
  orderLikeRing(m, shuffled, f, s);
  CHECK(shuffled == ring);
  // The mirrored frame's ring is the mirror image listed the other way round.
  const RingFrame g = mirrorFrame(f);
  for (int k = 0; k < 12; ++k)
    CHECK(glm::length(ringPoint(g, s, 12, k) - mirror(ringPoint(f, s, 12, (12 - k) % 12))) < 1e-6f);
}

TEST_CASE("relaxation moves only the movable vertices and reports how far", "[quad_kit]") {
  QuadMesh m;
  const Tube tube = addTube(m, framesAlongZ(0, 0.4f, 5),
                            std::vector<CrossSection>(5, {0.1f, 0.1f, 2.0f, 0}), 8);
  m.positions[tube.rings[2][0]].y += 0.05f;  // a bump
  const auto near = vertexNeighbourhood(m, {tube.rings[2][0]}, 1);
  CHECK(near.size() == 4);  // two along its ring, one on each neighbouring ring
  const auto before = m.positions;
  RelaxOptions o;
  o.iterations = 10;
  const RelaxStats st = relaxVertices(m, {tube.rings[2][0]}, o);
  CHECK(st.maxMove > 0.04f);
  for (std::size_t i = 0; i < before.size(); ++i)
    if (i != tube.rings[2][0]) CHECK(m.positions[i] == before[i]);
}

TEST_CASE("alignMirrorDiagonals splits a quad and its mirror image along mirrored diagonals", "[quad_kit]") {
  // Two bent quads, mirror images across x = 0, the right one listed from another corner.
  QuadMesh m;
  m.positions = {{0.1f, 0, 0}, {0.3f, 0, 0}, {0.3f, 0.2f, 0.05f}, {0.1f, 0.2f, 0},
                 {-0.1f, 0, 0}, {-0.3f, 0, 0}, {-0.3f, 0.2f, 0.05f}, {-0.1f, 0.2f, 0}};
  m.quads = {{0, 1, 2, 3}, {5, 4, 7, 6}};
  const MirrorPairing pairing = pairMirrorVertices(m);
  REQUIRE(pairing.unmatched == 0);
  auto diagonal = [](const std::array<std::uint32_t, 4>& q) { return std::minmax(q[0], q[2]); };
  auto mirroredDiagonal = [&](const std::array<std::uint32_t, 4>& q) {
    return std::minmax(pairing.partner[q[0]], pairing.partner[q[2]]);
  };
  CHECK(mirroredDiagonal(m.quads[0]) != diagonal(m.quads[1]));
  const auto before = m.quads;
  alignMirrorDiagonals(m, pairing);
  CHECK(mirroredDiagonal(m.quads[0]) == diagonal(m.quads[1]));
  // The same quads, the same orientation: each is a cyclic shift of what it was.
  for (int f = 0; f < 2; ++f) {
    bool shift = false;
    for (int r = 0; r < 4; ++r)
      shift |= m.quads[f][0] == before[f][r] && m.quads[f][1] == before[f][(r + 1) % 4] && m.quads[f][2] == before[f][(r + 2) % 4];
    CHECK(shift);
  }
}
