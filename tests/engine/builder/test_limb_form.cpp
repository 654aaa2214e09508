// The built-in animals' limbs follow their muscles (issue 12 item 2): measured on the built skin,
// a forearm or lower leg swells into a belly below its proximal joint and (but above a hoof)
// narrows over the tendons above its distal one, and a calf's belly lies behind the shin.
#include <catch2/catch.hpp>

#include <filesystem>

#include <glm/geometric.hpp>

#include "engine/builder/build_animal.h"
#include "io/specimen_io.h"

using namespace bm;
namespace fs = std::filesystem;

namespace {

// A limb segment's skin seen along the line through its two borders' centres.
struct Segment {
  const PartAsset& part;
  glm::vec3 a{0}, ab{0};
  Segment(const PartAsset& p, Slot prox, Slot dist) : part(p) {
    a = centre(*p.findBorder(prox));
    ab = centre(*p.findBorder(dist)) - a;
  }
  glm::vec3 centre(const Border& b) const {
    glm::vec3 c(0);
    for (std::uint32_t v : b.loop) c += part.skin.positions[v];
    return c / static_cast<float>(b.loop.size());
  }
  float along(const glm::vec3& v) const { return glm::dot(v - a, ab) / glm::dot(ab, ab); }
  glm::vec3 radial(const glm::vec3& v) const {
    const glm::vec3 q = v - a;
    return q - ab * (glm::dot(q, ab) / glm::dot(ab, ab));
  }
  // The skin's mean distance from the line over the vertices within `h` of u (only those whose
  // radial direction has a positive dot with `towards`, when it is not zero); 0: none there.
  float radius(float u, float h = 0.07f, const glm::vec3& towards = glm::vec3(0)) const {
    float sum = 0;
    int n = 0;
    for (const glm::vec3& v : part.skin.positions) {
      if (std::fabs(along(v) - u) > h) continue;
      const glm::vec3 r = radial(v);
      if (glm::length(towards) > 0 && glm::dot(r, towards) <= 0) continue;
      sum += glm::length(r), ++n;
    }
    return n ? sum / static_cast<float>(n) : 0.0f;
  }
  float borderRadius(Slot neighbour) const {
    float sum = 0;
    const Border& b = *part.findBorder(neighbour);
    for (std::uint32_t v : b.loop) sum += glm::length(radial(part.skin.positions[v]));
    return sum / static_cast<float>(b.loop.size());
  }
};

}  // namespace

TEST_CASE("built-in animals: forearms and lower legs swell below the joint and narrow above the next", "[builder][animals]") {
  int checked = 0;
  for (const auto& e : fs::directory_iterator(fs::path(BM_ASSETS_DIR))) {
    if (!fs::is_regular_file(e.path() / "specimen.json")) continue;
    io::SpecimenReadResult r = io::readSpecimen(e.path() / "specimen.json");
    REQUIRE(r.specimen);
    const builder::Specimen& s = *r.specimen;
    const Animal a = builder::buildAnimal(s);
    // A wing's forearm is shaped by its chord, not by muscles.
    const bool wing = s.plan == builder::BodyPlan::Bird || s.fore.membrane > 0;
    // Above a hoof the lower forearm and the shank are bone and tendon under a thin skin: the
    // fitting holds the skin to the bones there and leaves no waist to measure.
    struct Seg {
      Slot part, prox, dist;
      bool calf, waist;
    };
    std::vector<Seg> segs = {{Slot::LtLowerLeg, Slot::LtThigh, Slot::LtPes, true, s.hind.tip != builder::Tip::Hoof}};
    if (!wing) segs.push_back({Slot::LtForearm, Slot::LtUpperArm, Slot::LtManus, false, s.fore.tip != builder::Tip::Hoof});
    for (const Seg& sg : segs) {
      INFO(s.id << " " << slotName(sg.part));
      const PartAsset* p = a.part(sg.part);
      REQUIRE(p);
      const Segment seg(*p, sg.prox, sg.dist);
      const float r0 = seg.borderRadius(sg.prox), r1 = seg.borderRadius(sg.dist);
      const float belly = seg.radius(0.3f), mid = seg.radius(0.58f), tendon = seg.radius(0.82f);
      INFO("radius at the joint " << r0 << ", belly " << belly << ", middle " << mid << ", tendons " << tendon
                                  << ", next joint " << r1);
      if (belly == 0 || mid == 0 || tendon == 0) continue;  // too few rings to measure
      ++checked;
      // The belly stands out of the straight line from the joint to the middle ...
      CHECK(belly > 1.04f * (r0 + mid) / 2);
      // ... and the tendons lie in a waist below the line from the middle to the next joint.
      if (sg.waist) CHECK(tendon < 0.98f * (mid + r1) / 2);
      if (sg.calf) {
        // The animal faces +Z: the calf's belly behind the shin stands further out than its front.
        const float behind = seg.radius(0.3f, 0.07f, {0, 0, -1}), front = seg.radius(0.3f, 0.07f, {0, 0, 1});
        INFO("calf behind " << behind << ", front " << front);
        CHECK(behind > 1.03f * front);
      }
    }
  }
  CHECK(checked >= 18);
}
