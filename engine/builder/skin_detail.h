// Internal to the skin builder (engine/builder/skin.cpp, skin_digits.cpp and skin_enclose.cpp): a
// part's skin while it is being built, the digits lifted out of an autopod, and the step that fits
// the skin around the part's bones.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "engine/anatomy.h"
#include "engine/quad/quad_kit.h"
#include "engine/builder/skeleton.h"
#include "engine/builder/skin.h"
#include "engine/part.h"

namespace bm::builder {
// The builder is written in the quad kit's moves (engine/quad/quad_kit.h), used unqualified.
using namespace bm::quad;
}  // namespace bm::builder

namespace bm::builder::skin_detail {

inline float lerp(float a, float b, float t) { return a + (b - a) * t; }

// The cross-section a share `t` of the way from `a` to `b`, every field interpolated.
inline CrossSection lerpSection(const CrossSection& a, const CrossSection& b, float t) {
  CrossSection c;
  c.halfWidth = lerp(a.halfWidth, b.halfWidth, t);
  c.halfHeight = lerp(a.halfHeight, b.halfHeight, t);
  c.exponent = lerp(a.exponent, b.exponent, t);
  c.offset = lerp(a.offset, b.offset, t);
  return c;
}

struct Station {
  RingFrame frame;
  CrossSection section;
};

// A ring of a part's skin with the frame it was built on, for fitting the skin around bones.
struct FitRing {
  VertexLoop loop;
  RingFrame frame;
  float reach = 0;  // bone vertices within this axial distance belong to this ring
  int prev = -1, next = -1;  // neighbouring rings of the same tube (indices into Builder::fit)
};

// One border being built: the loop, the plane of the cut and which side the neighbour is on.
struct Cut {
  Slot neighbour;
  VertexLoop loop;
  glm::vec3 centre{0}, towardsNeighbour{0};
  float radius = 0;
};

struct Builder {
  QuadMesh mesh;
  std::vector<FitRing> fit;
  std::vector<Cut> cuts;
  std::vector<std::uint32_t> shaped;  // vertices placed one by one (toes, claws): never relaxed
  // A flat paw's rings (much wider than deep, their vertices bunched in angle along the flat
  // sides): the fitting widens only the ring vertices either side of a bone vertex's direction.
  bool flatRings = false;
};

// ----- rings along a tube: their spacing and their count (skin_density.cpp) -----------------

// Rings along a tube are spaced like the edges around it, so its quads come out about square
// (a sculptor's base mesh; a limb with one ring between its joints gave quads 5x longer than wide).
constexpr float kRingSpacingOfEdge = 1.0f;
// A thin tube (a lower leg, a toe, a tail's tip, a T. rex's arm) has edges around it much shorter
// than the body's; its rings may lie up to this many of its edges apart, towards the body's edge
// length, so its quads are no longer many times smaller than the trunk's (area spread) while
// staying within the aspect an artist accepts along a limb.
constexpr float kMaxRingSpacingOfEdge = 2.0f;

// A thick tube (a T. rex's or a bear's thigh, a tail's root) has edges around it longer than the
// body's; its rings may lie as close as this many of its edges, towards the body's edge length,
// so its quads are no longer many times larger than the trunk's (area spread) while staying
// within the aspect an artist accepts (the long side round the tube).
constexpr float kMinRingSpacingOfEdge = 0.7f;

// Perimeter of a cross-section, by Ramanujan's ellipse formula (a superellipse of exponent up to
// ~2.5 is within a few per cent of it, enough to space rings).
float perimeter(const CrossSection& c);

// How a tube's rings are spaced: `spacing` of the edges around it, or further apart, up to
// kMaxRingSpacingOfEdge edges, where the body's edge (`bodyEdge`, 0: none) is longer, or
// closer, down to `closest` edges (0: `spacing`), where it is shorter.
struct RingSpacing {
  float spacing = kRingSpacingOfEdge;
  float bodyEdge = 0;
  float closest = 0;
  float step(float edge) const;
};

// The stations with rings inserted in spans [0, spans) (all when negative) wherever two stations
// lie further apart than the `spacing` step for the edges of a `count` ring: centres on the
// straight line between the two, tangent and section blended, up carried along (no twist). The
// given stations are kept as they are; `keptAt`, when given, gets each given station's index in
// the result.
std::vector<Station> refined(const std::vector<Station>& st, int count, const RingSpacing& spacing, int spans = -1,
                             std::vector<int>* keptAt = nullptr);

// Adds a tube through the stations; records every ring for fitting. Returns the tube.
Tube tube(Builder& b, const std::vector<Station>& st, int count);

// A tube through the `given` stations (refined by `spacing`) whose count round follows its
// girth, stepping through single rows of an all-quad transition band (engine/skin/
// transition_band.h) away from both its ends: it starts with `count` vertices round; up by half
// a few rings in where its edges are much longer than the body's (spacing.bodyEdge: a T. rex's
// tail root); down by half wherever half as many would still give edges no longer than the
// body's (a tail's tip, no longer quads a tenth of the trunk's). The tube's rings run on past
// each step with the new count (the bands' own rows are not among them); a tube whose girth
// never asks for a step is tube() on the refined stations.
Tube taperingTube(Builder& b, const std::vector<Station>& given, int count, const RingSpacing& spacing);

// Separate toes (LimbSpec::separateToes) out of an autopod tube `t` closed by `cap` (its pad),
// following the toes' bones in `autopodBones`. Each digit takes a patch of the pad (one or two
// quads of its end cap or of its last two tube segments) that faces the toe's way, is as wide as
// the root of the toe's bone and lies nearest where the toe leaves; patches are all chosen before
// any is lifted and never share a quad. The patch is then lifted joint by joint along the digit's
// phalanges, each top set round to a size that holds the bone, and ends in a talon over the claw.
// The lifted vertices go into b.shaped.
void liftToes(Builder& b, const Tube& t, const Cap& cap, const LimbSpec& l, const std::vector<Bone>& autopodBones);

// Claws as small lumps (LimbSpec::claw) on a paw's tube `t` closed by `cap`, one per digit but a
// raised one (a dewclaw); the lumps' vertices go into b.shaped.
void clawLumps(Builder& b, const Tube& t, const Cap& cap, const LimbSpec& l, const std::vector<Bone>& autopodBones);

// ----- the limbs' form (skin_limb_form.cpp) -------------------------------------------------

// A limb segment's muscle profile along u (0 at its proximal joint, 1 at its distal one): the
// rings swell by `belly` of their radius about `bellyAt` (a raised cosine `bellyHalfWidth` wide
// either side), most on the side behind the bone (`behindBias`: 0 all round, 1 twice behind and
// none in front), and narrow by `slim` about `slimAt` over the tendons.
struct SegmentForm {
  float belly = 0, bellyAt = 0.3f, bellyHalfWidth = 0.3f;
  float slim = 0, slimAt = 0.8f, slimHalfWidth = 0.2f;
  float behindBias = 0;
};
// Reshapes the rings of the segment's tube `t` between its two borders (which stay as they are)
// by the profile, u measured along the joints `a` to `b`; `back` is the direction the belly's
// bias points (projected across the segment).
void shapeSegment(QuadMesh& m, const Tube& t, const glm::vec3& a, const glm::vec3& b, const SegmentForm& f,
                  const glm::vec3& back);

// ----- the features of the chimeras' animals (skin_features.cpp) -----------------------------

// A mane (HeadSpec::mane) on a neck or head ring: the section thickened by `mane` metres times
// `share` (0 none .. 1 full), over the top and sides more than under the throat.
CrossSection withMane(const CrossSection& c, float mane, float share);
// The mane's share along the neck, at u from the chest's border (0) to the head's (1).
float maneShareAlongNeck(float u);
// A dewlap (NeckTailSpec::dewlap): the neck's section at u (as above) deepened downwards only.
CrossSection withDewlap(const CrossSection& c, float dewlap, float u);
// A tail tuft (NeckTailSpec::tailTuft): the tail's stations `st` (base first) swell into a
// spindle over the tip and past it along `tipDir`; returns the new stations.
std::vector<Station> withTailTuft(const std::vector<Station>& st, float tuft, const glm::vec3& tipDir);
// Curved horns (HeadSpec::hornCurve > 0): from the head tube's quad (ring span `ring`, column
// `column`) and its mirror image, a horn of h.hornLength grows sideways and turns forwards by
// h.hornCurve degrees and up, tapering to a point; its vertices go into b.shaped.
void curvedHorns(Builder& b, const Tube& head, int ring, int column, const HeadSpec& h, const glm::vec3& forward,
                 const glm::vec3& up);

// A cloven hoof: the sole cap `cap` of a hoof's tube split into two claws (digits III and IV)
// with the cleft between them; true when the limb asks for it (LimbSpec::cloven) and its hoof
// stands on two digits (a bull's).
bool isCloven(const LimbSpec& l);
void clovenClaws(Builder& b, const Cap& cap, const LimbSpec& l, float hoofHeight);

// ----- the head (skin_head.cpp) ------------------------------------------------------------

// A head carried in front of the neck: its stations after the neck's ring `headRing`, along the
// skull from mid-cranium to the tip, with a ring at the jaw joint and one at the mouth's corner
// (the edge loops the jaw opens by); their sections are the bounds of the form's sections.
std::vector<Station> longHeadStations(const HeadSpec& h, const Layout& L, const RingFrame& headRing);
// Every ring of the head tube `t` (stations `st`) but its first, the neck's border, laid on the
// skull's masses: a cranium dome, the cheekbones' width (HeadSpec::zygomatic), a narrower,
// boxier muzzle, the lower jaw's line from its angle (HeadSpec::jawDepth) to the chin; each
// station's centre (and its fitting ring's) moves onto its section's centre line. Rings
// before station `firstGiven` blend from the tube's own sections; a mane (HeadSpec::mane) covers
// them at `maneShare` of its thickness and ends before the orbits.
void shapeLongHead(Builder& b, const Tube& t, std::vector<Station>& st, const HeadSpec& h, const Layout& L,
                   int firstGiven, float maneShare);
// The face's features on the shaped head, its tip closed by `face`: eye sockets, the brow over
// them (HeadSpec::orbit, orbitAt, orbitAngle, brow), the lips' line from the mouth's corner round
// the front (mouthCorner), a nose pad with two nostrils (nosePad).
void longHeadFeatures(QuadMesh& m, const Tube& t, const Cap& face, const std::vector<Station>& st, const HeadSpec& h,
                      const Layout& L);
// How far the long head's underside reaches below the centre of the neck's ring `headRing`
// (metres in the ring's plane, positive down; measured along the skull's up): its deepest point
// from the occiput to the jaw's angle, where the throat must meet it (a ring any shallower left
// a notch or a flap under the jaw).
float throatBelow(const HeadSpec& h, const Layout& L, const RingFrame& headRing);
// The head tube's ring (index into st, not the border's) whose centre lies nearest fraction u
// along the skull.
int headRingNear(const std::vector<Station>& st, const Layout& L, const HeadSpec& h, float u);

// A head carried upright (a human's): the rings of its chin, mouth and eyes (indices into the
// tube's stations) and the skull's middle.
struct UprightFace {
  int chin = 1, mouth = 2, eyes = 3;
  glm::vec3 mid{0};
};
// Its face's features: eye sockets under a brow (HeadSpec::orbit, brow), cheekbones
// (zygomatic), a chin, the lips' line; the tube `t` is closed by `crown`.
void uprightHeadFeatures(Builder& b, const Tube& t, const Cap& crown, const std::vector<Station>& st, const HeadSpec& h,
                         const Layout& L, const UprightFace& face);
// Its ears, flat against the head's sides between the eyes' and the mouth's levels, their cups
// facing out (HeadSpec::earLength is the ear's height, earWidth its breadth).
void uprightEars(Builder& b, const Tube& t, const std::vector<Station>& st, const HeadSpec& h, const Layout& L,
                 const UprightFace& face);

// An ear: a blade growing `length` along `dir` from its root, `width` wide across (`across`,
// made perpendicular to dir), thin through, with a cup (a hollow) on its `front` side, its tip
// pointed (round 0) or round (1), bent by `sweep` (metres) at its tip.
struct EarBlade {
  glm::vec3 dir{0, 1, 0}, across{1, 0, 0}, front{0, 0, 1}, sweep{0};
  float length = 0, width = 0, round = 0;
};
// The ear lifted out of the patch `faces` (one ring span deep: its rim two rows across), segment
// by segment; its vertices go into b.shaped.
void cuppedEar(Builder& b, const std::vector<std::uint32_t>& faces, const EarBlade& e);

// ----- a bat's wing (skin_membrane.cpp; LimbSpec::membrane) ----------------------------------

// An arm ring of the wing: `thickness` over the bone at the leading edge, the membrane reaching
// `behind` metres back from the bone (the frame's up is forwards in the wing's plane).
CrossSection membraneSection(float thickness, float behind);
// The hand's stations from the wrist ring `wrist` out to the tip of digit III: each section
// spans from the leading digits to the trailing edge between the tips of V, IV and III, and is
// as thick as the membrane or the finger bones in it (manusBones, the part's bones).
std::vector<Station> membraneHand(const LimbSpec& l, const Station& wrist, const std::vector<Bone>& manusBones);
// A digit's joints from its metapodial's base to its tip, and its widest bone radius.
struct MembraneDigit {
  std::vector<glm::vec3> points;
  float radius = 0;
};
MembraneDigit membraneDigit(const DigitSpec& dg, const std::vector<Bone>& manusBones);
// A point in the wing's frame: x out along the wrist's tangent, y forwards (the ring's up), z
// across the membrane (the ring's side).
struct WingPoint {
  float x = 0, y = 0, z = 0;
};
// The polyline's point at x (between its first and last point's x), if it reaches x.
bool pointAt(const std::vector<WingPoint>& line, float x, WingPoint& out);
// The hand tube `hand` (built on membraneHand's stations from `wrist`) shaped as a membrane
// (skin_membrane_form.cpp): its columns drawn onto digits II-V where each crosses a ring, a ridge
// over each finger, a thinner sheet between that sags ventrally between two fingers; the wrist
// ring kept and the palm blended in.
void shapeMembraneHand(QuadMesh& m, const Tube& hand, const LimbSpec& l, const Station& wrist,
                       const std::vector<Bone>& manusBones);
// An arm tube of the wing (its rings on `stations`, membraneSection's) thinned behind the bone to
// the sheet's half thickness `sheet` from ring `first` on (the shoulder's ring, the chest's
// socket, stays round): round over the bone at the leading edge, a membrane behind. The hand's
// wrist ring takes the same (its first station), so the two parts' wrist rings stay one.
// The membrane's half thickness between the fingers (and behind the arm's bones).
float membraneSheet(const LimbSpec& l, const std::vector<Bone>& manusBones);
void shapeMembraneArm(QuadMesh& m, const Tube& arm, const std::vector<Station>& stations, float sheet, std::size_t first);
// The thumb (digit I) lifted out of the hand tube's leading edge at the wrist along its bones,
// ending in a claw; its vertices go into b.shaped.
void thumbClaw(Builder& b, const Tube& hand, const LimbSpec& l, const std::vector<Bone>& manusBones);

// ----- a bird's wing and tail (skin_wing.cpp) -------------------------------------------------

// A wing part's stations, and how far each ring's chord behind the bone is drawn in (1: not).
struct WingRings {
  std::vector<Station> stations;
  std::vector<float> lobe;
};
// Feather lobes along a wing part's trailing edge: each about `width` of the part's mean chord
// wide, the notch between two `depth` of the chord behind the bone deep (0: none).
struct FeatherLobes {
  float width = 0.25f, depth = 0;
};
// A wing part's stations (a forearm's or a hand's, refined) resampled evenly along it to a whole
// number of feather lobes, each an even number of ring spans, the trailing edge notched between
// them: the lobes' tips on the part's first and last rings, so the borders are unchanged.
WingRings featherLobes(const std::vector<Station>& st, const FeatherLobes& f);
// The wing's rings (tube `t` built on w.stations, from ring `firstRing` on) thinned behind the
// bone from their thickness over it to kTrailingThickness of that at the trailing edge, and drawn
// in by w.lobe: an aerofoil, round and thick over the arm, thin at the feathers' scalloped edge.
// A `capped` part's last ring (the wing's tip) keeps its section's round: the cap's grid has its
// corners at ring vertices a quarter round apart, and on the taper's straight rear faces each
// would be a straight angle, a corner quad with three corners in a line.
void taperWing(QuadMesh& mesh, const Tube& t, const WingRings& w, std::size_t firstRing, bool capped);

// A bird's tail at u along it (0: its base, 1: its end): a flat fan of rectrices, its sides
// splaying from the base to t.tailFan wide (a wedge seen from above), thick over the coverts at its base and thinning to the
// feathers' vanes, t.tailTip thick (seen from the side a tapering blade, not a stick).
CrossSection tailFanSection(const NeckTailSpec& t, float u);
// The fan's end (its last station `last`, closed by `end`) rounded and scalloped into rectrix
// tips across its width `fan`: the cap's and its ring's vertices drawn back towards the corners
// and between the tips.
void rectrixTips(QuadMesh& mesh, const Cap& end, const Station& last, float fan);

// Fits a part's skin around its bones: bones kept on their own side of every cut (any bone moved
// by over a tenth of its size is named in stats.clampedBones), rings widened where a bone reaches
// past the skin, then checked (engine/mesh_checks.h). A trunk part's rings are then drawn in
// wherever a vertex of `keepOut` (the bones of the limbs on its sockets, both sides) lies inside
// its wall, so the welded surface covers those bones once, by the limb's skin.
void enclose(Builder& b, Slot slot, std::vector<Bone>& bones, SkinStats& stats,
             const std::vector<glm::vec3>& keepOut = {});

}  // namespace bm::builder::skin_detail
