// Skeleton layout: where every bone of a specimen sits at rest, and the bones themselves, sorted
// into the 17 parts so that cuts fall at joints (thesis 3.2.2: no bone lies in two parts).
// The left limbs are built; the right ones are their mirror images (x -> -x).
#pragma once

#include <array>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/anatomy.h"
#include "engine/builder/specimen.h"
#include "engine/part.h"

namespace bm::builder {

// One left limb at rest. joint[0] shoulder / hip, [1] elbow / knee, [2] wrist / ankle,
// [3] the knuckles (metapodial-phalanx joints, centre), tip: the toe tips' centre.
struct LimbLayout {
  glm::vec3 joint[4];
  glm::vec3 tip{0};
  glm::vec3 dir[4];         // unit: upper, lower, metapodial, phalanx segments
  glm::vec3 girdleTop{0};   // forelimb: the scapula's dorsal border
};

struct Layout {
  glm::vec3 cranial{0, 0, 1};  // the trunk's direction towards the head
  glm::vec3 dorsal{0, 1, 0};   // the trunk's dorsal direction
  glm::vec3 cervicothoracic{0}, lumbosacral{0}, sacrumEnd{0}, atlas{0};
  glm::vec3 neckDir{0, 0, 1};
  // Where the neck's skin meets the chest's on the vertebral axis, a little up the neck from
  // the cervicothoracic point (the neck leaves the chest's front there). The column's C/T joint
  // is put there, so no vertebra lies in both parts; thoracolumbar: the chest-abdomen cut.
  glm::vec3 neckCut{0}, thoracolumbar{0};
  // The abdomen-tail cut on the tail's axis: just behind the sacrum-caudal joint, or behind the
  // coccyx of an animal without a tail part (its abdomen keeps the tail border).
  glm::vec3 tailCut{0}, tailCutDir{0, 0, -1};
  glm::vec3 skullRear{0}, skullAxis{0, 0, 1}, skullUp{0, 1, 0}, skullBase{0};
  glm::vec3 headCutDir{0, 0, 1};  // the neck-head cut's normal, into the head
  // The head is carried on top of the neck, its condyles under the middle of the cranium (a
  // human's): the head's skin then rises round the whole skull (engine/builder/skin.cpp).
  bool headOnTop = false;
  std::vector<glm::vec3> tail;  // the tail's centre line from the sacrum end to the last caudal
  glm::vec3 trunkFront{0}, trunkRear{0};  // the trunk skin's ends along the spine line
  LimbLayout fore, hind;
};

Layout layoutSkeleton(const Specimen& s);

// Bones per slot (index = static_cast<int>(Slot)), without targets. A specimen without a tail
// part puts its caudals (a coccyx) into the abdomen.
using SlotBones = std::array<std::vector<Bone>, kSlotCount>;
SlotBones buildBones(const Specimen& s, const Layout& layout);

// The bone with `name` mirrored to the other side: Lt <-> Rt in its name, mesh mirrored, joints
// and binding unchanged (mirroring keeps vertex indices).
Bone mirroredBone(const Bone& b);
std::string mirroredName(const std::string& name);

}  // namespace bm::builder
