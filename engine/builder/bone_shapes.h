// Low-resolution bone meshes that read as bones (issue 3, item 3), each with the deform joints
// and rigid binding of its bone class (docs/formats.md, "Standard joints by bone class").
// Every shape is a closed triangle surface, counter-clockwise seen from outside, a few hundred
// triangles at most. Pure geometry: names, targets and locators are added by the caller.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/builder/specimen.h"
#include "engine/part.h"

namespace bm::builder {

// One cross-section of a loft: an ellipse (halfWidth along side, halfHeight along up) about
// centre. lobe > 0 pinches the ellipse along up into two condyle lobes.
struct LoftSection {
  glm::vec3 centre{0};
  glm::vec3 side{1, 0, 0};
  glm::vec3 up{0, 1, 0};
  float halfWidth = 0.01f, halfHeight = 0.01f;
  float lobe = 0;
};

struct Loft {
  TriMesh mesh;
  std::vector<std::vector<std::uint32_t>> rings;  // ring r: `sides` consecutive vertices
  std::uint32_t firstPole = 0, lastPole = 0;      // the end caps' apex vertices
};

// Rings through the sections (>= 2), bridged, each end closed by a fan to a pole just beyond the
// end section. The winding is chosen so the surface faces outward. Ring vertex k sits at angle
// 2 pi k / sides from side towards up.
Loft loft(const std::vector<LoftSection>& sections, int sides);

// A unit vector perpendicular to `axis`, as close as possible to `preferred` (falls back to a
// fixed axis when they are parallel). The one up-vector rule that keeps chains from twisting.
glm::vec3 perpendicularTowards(const glm::vec3& axis, const glm::vec3& preferred);

// Appends b's vertices and triangles to a.
void appendMesh(TriMesh& a, const TriMesh& b);

enum class LongBoneEnd : unsigned char { Knob, Claw, Hoof, Nail };

// A limb bone from `proximal` to `distal`: lathe profile with a narrow shaft and flared
// epiphyses, the distal end two condyle lobes (or a claw, hoof or nail for a last phalanx).
// Joints proximal, shaft, distal, proximalAlign1/2, distalAlign1/2; binding by epiphysis/shaft.
// `lateral` orients the rings (vertex 0 faces it; the condyles sit side by side along it).
Bone longBone(const std::string& name, const glm::vec3& proximal, const glm::vec3& distal,
              float proximalDiameter, float shaftDiameter, float distalDiameter,
              const glm::vec3& lateral, LongBoneEnd end = LongBoneEnd::Knob);

// A vertebra centred at `centre`, its body along `cranial` (front = cranial end), with a neural
// spine of height `spineHeight` along `dorsal` and transverse processes of reach `transverse`.
// The spine's tip lies `lean` x its height behind its base (negative: ahead). Joints front, mid,
// back.
Bone vertebra(const std::string& name, const glm::vec3& centre, const glm::vec3& cranial,
              const glm::vec3& dorsal, float length, float diameter, float spineHeight,
              float transverse, float lean = 0.25f);

// A curved rib: a tube along `path` (head at the vertebra first), tapering. Joints head, mid, tip.
Bone rib(const std::string& name, const std::vector<glm::vec3>& path, float diameter,
         const glm::vec3& sideHint);

// The sternum: a segmented rod from front to back, with a keel of depth `keel` along `ventral`
// (birds). Joints front, back.
Bone sternum(const std::string& name, const glm::vec3& front, const glm::vec3& back,
             float diameter, const glm::vec3& ventral, float keel);

// A scapula: a thin blade from the glenoid (narrow neck) to the dorsal border of the given width,
// spread along `across`, with a spine ridge on its `outward` face. Joints dorsal, shaft,
// glenoid, glenoidAlign1, glenoidAlign2.
Bone scapula(const std::string& name, const glm::vec3& glenoid, const glm::vec3& dorsal,
             const glm::vec3& across, const glm::vec3& outward, float width, float thickness);

// The pelvis, both halves: for the left half an ilium blade from the acetabulum to `iliumCrest`,
// ischium and pubis bars back to `ischium` and in to the symphysis at `pubis` (x = 0), and the
// acetabular cup facing out at `acetabulum`; the right half is the mirror. Joints centre,
// sacral, LtAcetabulum, RtAcetabulum.
Bone pelvis(const std::string& name, const glm::vec3& acetabulum, const glm::vec3& iliumCrest,
            const glm::vec3& ischium, const glm::vec3& pubis, float blade, float cup);

// A skull along `axis` from its rear (`rear`) to the snout or beak tip: a rounded cranium, a
// tapering snout, orbit hollows and (birds) a hooked beak. Joints base (at `base`: the tip of the
// occipital condyles, which reach from inside the cranium towards the atlas against
// `baseInward`, the head cut's normal pointing into the head), tip.
struct SkullShape {
  float length = 0.2f, cranium = 0.5f;
  float craniumWidth = 0.1f, craniumHeight = 0.08f, snoutWidth = 0.05f, snoutHeight = 0.05f;
  float hook = 0, stop = 0;
  bool upright = false;  // carried on top of the neck (a human's): a narrow jaw under a wide skull
};
// Condyles this far along the skull (a fraction of its length) lie fully under the cranium: the
// head is carried on top of the neck once they are past half of it (skeleton.cpp layoutHead).
inline constexpr float kHeadOnTopBaseAt = 0.4f;
// The skull's shape from a specimen's head.
SkullShape skullShapeOf(const HeadSpec& h);
// A beak's bone (hook > 0) is this share of the cranium's width where it leaves the skull (a
// mammal's snout 0.7: its maxillae spread under the orbits; a bird's beak is narrow from its base).
inline constexpr float kBeakBaseOfCranium = 0.45f;
// The mandible's rami spread at its angles to this share of the skull's width there (a human's,
// kUprightRamusSpread: a bigonial breadth of about 10 cm under a 15.5 cm wide head).
inline constexpr float kRamusSpread = 0.8f, kUprightRamusSpread = 0.62f;
Bone skull(const std::string& name, const glm::vec3& rear, const glm::vec3& axis,
           const glm::vec3& up, const SkullShape& shape, const glm::vec3& base, const glm::vec3& baseInward);

// The mandible: two rami from the jaw joints under the cranium to the chin. Joints base, tip.
Bone mandible(const std::string& name, const glm::vec3& rear, const glm::vec3& axis,
              const glm::vec3& up, const SkullShape& shape);

}  // namespace bm::builder
