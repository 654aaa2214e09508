// A specimen: the anatomical measurements one built-in animal is built from (issue 3).
// Everything is in metres and degrees, in the animal's frame (+Y up, facing +Z, left = +X).
// The builder (engine/builder/build_animal.h) turns a Specimen into an Animal; specimen.json
// (io/specimen_io.h) is this struct field for field.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/part.h"

namespace bm::builder {

// Quadruped: trunk pitch follows from the fore and hind leg heights. Biped: an erect trunk
// (human: spine vertical, arms hanging). Bird: a biped whose forelimbs are wings.
enum class BodyPlan : unsigned char { Quadruped, Biped, Bird };

struct BoneSize {
  float length = 0;
  float diameter = 0;  // midshaft
};

// One digit of a manus or pes: its metapodial (metacarpal / metatarsal; length 0 when fused into
// a carpometacarpus or tarsometatarsus) and its phalanges, proximal first.
struct DigitSpec {
  int digit = 3;                 // I..V as 1..5
  float metapodial = 0;          // length
  float diameter = 0;            // midshaft of the metapodial; phalanges taper from it
  std::vector<float> phalanges;  // lengths
  float offset = 0;              // across the autopod, metres, + lateral
  float yaw = 0;                 // degrees about the vertical, + lateral (bird hallux 180)
  float raise = 0;               // metres the digit's knuckle sits above the others (dewclaw)
};

// The last phalanx shape: a claw, a hoof or a flat nail/pad.
enum class Tip : unsigned char { Claw, Hoof, Nail };

// A limb's skin diameters (metres, across and front to back) along it.
struct LimbGirth {
  float proximal = 0;    // at the proximal joint (shoulder, hip)
  float midUpper = 0;    // halfway along the upper segment
  float middle = 0;      // at the middle joint (elbow, knee)
  float midLower = 0;    // halfway along the lower segment
  float distal = 0;      // at the distal joint (wrist, ankle)
  float midAutopod = 0;  // halfway along the hand or foot
};

struct LimbSpec {
  BoneSize girdle;   // scapula: length and blade width at the dorsal border (forelimb only)
  BoneSize upper;    // humerus / femur
  BoneSize lower;    // radius / tibia (tibiotarsus)
  BoneSize second;   // ulna / fibula; length 0: none
  float carpal = 0;  // carpal / tarsal row length; 0 for birds (fused metapodial instead)
  BoneSize fused;    // carpometacarpus / tarsometatarsus (birds); length 0: none
  std::vector<DigitSpec> digits;
  Tip tip = Tip::Claw;
  // The skin of the autopod: false, a paw, hand or hoof around all the digits; true, a pad at the
  // digits' bases with each toe lifted out of it along its bones (birds' feet, a crocodile's).
  bool separateToes = false;
  // Visible claws on a paw (without separate toes): their length in metres; 0, none (a cat's
  // are retracted).
  float claw = 0;
  // Forelimb: the clavicle's shaft diameter, from the manubrium to the acromion (a bird's are
  // fused into a furcula); 0, none (dogs, cats, horses). Hind limb: the patella's length; 0, none
  // (crocodiles, theropods).
  float clavicle = 0, patella = 0;
  // Directions of the girdle (glenoid -> dorsal border), upper, lower, metapodial and phalanx
  // segments at rest; normalised by the builder. Left limb; the right is its mirror.
  glm::vec3 girdleDir{0, 1, -0.5f};
  glm::vec3 girdleAcross{0, 0, 1};  // the scapular blade's second direction
  glm::vec3 upperDir{0, -1, 0};
  glm::vec3 lowerDir{0, -1, 0};
  glm::vec3 metapodialDir{0, -1, 0};
  glm::vec3 phalanxDir{0, 0, 1};
  float lateral = 0.1f;  // x of the shoulder / hip joint
  LimbGirth girth;  // wings use `chord` instead of the front-to-back size
  float chord = 0;      // birds: wing chord at the wrist (trailing flap behind the bones)
  float span = 0;       // birds: how far the wing's skin reaches past the last phalanx
  // A bat's wing (forelimb only): the thickness of a membrane stretched between digits II-V and
  // back along the forearm and upper arm to the body side; 0, none. With it `chord` is the
  // membrane's reach behind the wrist and `membraneRoot` its length along the flank.
  float membrane = 0;
  float membraneRoot = 0;
  // A hoof on two digits (III and IV) split into two claws at the sole (a bull's cloven hoof).
  bool cloven = false;
};

struct SpineSpec {
  int cervical = 7, thoracic = 13, lumbar = 7, sacral = 3, caudal = 20;
  float neckLength = 0.2f, thoracicLength = 0.3f, lumbarLength = 0.2f, sacrumLength = 0.05f,
        tailLength = 0.4f;
  float centrum = 0.02f;     // centrum diameter at the thorax
  float neckPitch = 45;      // degrees above horizontal (quadrupeds), of the neck
  float trunkPitch = 0;      // degrees; used for bipeds and birds (90 = erect)
  float tailPitch = -30;     // degrees, the tail's first direction below the trunk line
  float tailCurl = 20;       // degrees the tail bends down further by its tip
  float neuralSpine = 0.5f;  // neural spine height / centrum diameter in the lumbar region
  float withers = 1.5f;      // neural spine height / centrum diameter at the withers
  float pelvisRise = 0.05f;  // the lumbosacral spine above the hip joints
  float shoulderDrop = 0.1f; // the shoulder joints below the cervicothoracic spine
  float shoulderBack = 0.02f;// and behind it
};

// The trunk's cross-section at fraction `at` from the front of the chest (0) to the rump (1).
struct GirthStation {
  float at = 0;
  float width = 0.2f;  // full width
  float depth = 0.2f;  // full height
  float above = 0.03f; // skin top above the centrum line
};

struct HeadSpec {
  float length = 0.2f;       // skull, base to tip
  float cranium = 0.5f;      // fraction of the length that is cranium
  float craniumWidth = 0.1f, craniumHeight = 0.08f;
  float snoutWidth = 0.05f, snoutHeight = 0.05f;
  float pitch = 10;          // degrees the skull axis points below horizontal
  float baseAt = 0.02f;      // where along the skull the condyles sit (human: under the cranium)
  float baseDrop = 0.3f;     // how far below the skull axis they sit, in cranium heights
  float hook = 0;            // beak hook: how far the tip bends down, metres
  float stop = 0;            // dish / stop: forehead rise above the snout line, metres
  float earLength = 0, earWidth = 0, earPitch = 30;  // ears: 0 length = none
  float earRound = 0;        // ear tips: 0 pointed (dog, cat, horse) .. 1 round (bear)
  float hornLength = 0;      // ossicones / horns
  float hornCurve = 0;       // degrees a horn turns from sideways to forwards along its length
                             // (a bull's); 0: a short straight horn upwards (ossicones)
  float hornBase = 0;        // a curved horn's diameter at its root, metres
  float mane = 0;            // a mane's thickness over the neck and the back of the head; 0: none
  float nose = 0;            // a nose standing out of a flat face (human), metres; 0: none
  // The face's masses (engine/builder/skin_head.cpp); each 0 takes the value derived from the
  // skull's sizes above.
  float zygomatic = 0;       // bizygomatic breadth: the width across the cheekbones, metres
  float jawDepth = 0;        // the lower jaw's depth below the skull axis at its angle, metres
  float mouthCorner = 0;     // where the lips meet, a fraction of the length from the skull's rear
  float orbit = 0;           // the eye socket's diameter, metres
  float orbitAt = 0;         // the eye's centre along the skull, a fraction of its length
  float orbitAngle = 0;      // degrees round from the top of the head to the eye (90: on the side)
  float brow = 0;            // the brow ridge standing over the eye, metres (a crocodile's eye bump)
  float nosePad = 0;         // a nose pad's (rhinarium's) width with its two nostrils, metres; 0: none
  float margin = 0.01f;      // soft tissue over the skull
};

struct NeckTailSpec {
  float neckBase = 0.15f, neckTop = 0.1f;  // skin diameters at the chest and at the head
  float tailBase = 0.05f, tailTip = 0.01f;
  float tailFan = 0;  // birds: width of the tail feathers' fan at its end
  float tailTuft = 0; // a tuft (a lion's) or switch (a bull's) at the tail's end: its diameter; 0: none
  float dewlap = 0;   // a fold of skin hanging under the neck (cattle): its depth, metres; 0: none
};

struct Specimen {
  std::string id, name, taxon;
  Stance stance = Stance::Digitigrade;
  BodyPlan plan = BodyPlan::Quadruped;
  SpineSpec spine;
  int ribPairs = 13;
  int sternalRibs = 9;  // ribs that reach the sternum; the rest float
  LimbSpec fore, hind;
  HeadSpec head;
  NeckTailSpec neckTail;
  std::vector<GirthStation> trunk;  // sorted by `at`
  bool hasTailPart = true;          // false: the abdomen keeps its tail border anyway (human)
  std::string measurementsJson;     // free-form notes copied into animal.json verbatim
};

}  // namespace bm::builder
