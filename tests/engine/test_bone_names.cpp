#include <catch2/catch.hpp>

#include "engine/bone_names.h"

using namespace bm;

TEST_CASE("bone names parse and format canonically", "[bones]") {
  for (const char* n : {"Skull", "Cervical03", "Thoracic12", "LtRib05", "LtScapula", "Sternum",
                        "Pelvis", "RtHumerus", "LtCarpal2", "LtMetacarpal3", "LtPhalanx3_1",
                        "Caudal21", "Sacrum"}) {
    auto p = parseBoneName(n);
    REQUIRE(p.has_value());
    CHECK(formatBoneName(*p) == n);
  }
  CHECK_FALSE(parseBoneName("Wing").has_value());
  CHECK_FALSE(parseBoneName("LtRib123").has_value());
  CHECK_FALSE(parseBoneName("Phalanx_2").has_value());
}

TEST_CASE("bone names are checked against the slot", "[bones]") {
  CHECK(checkBoneName("LtFemur", Slot::LtThigh).empty());
  CHECK_FALSE(checkBoneName("RtFemur", Slot::LtThigh).empty());
  CHECK_FALSE(checkBoneName("LtFemur", Slot::LtUpperArm).empty());
  CHECK_FALSE(checkBoneName("Femur", Slot::LtThigh).empty());
  CHECK_FALSE(checkBoneName("Cervical3", Slot::Neck).empty());
  CHECK(checkBoneName("Cervical03", Slot::Neck).empty());
  CHECK(checkBoneName("LtRib01", Slot::Chest).empty());
  CHECK_FALSE(checkBoneName("LtSkull", Slot::Head).empty());
  CHECK_FALSE(checkBoneName("LtPhalanx3", Slot::LtManus).empty());
}

TEST_CASE("generalized series expand in index order", "[bones]") {
  std::vector<std::string> names{"Thoracic10", "Thoracic02", "LtRib01", "Thoracic01", "Sternum"};
  REQUIRE(seriesPrefix("Thoracic*").has_value());
  CHECK(*seriesPrefix("Thoracic*") == "Thoracic");
  CHECK_FALSE(seriesPrefix("Thoracic01").has_value());
  auto e = expandSeries("Thoracic", names);
  CHECK(e == std::vector<std::string>{"Thoracic01", "Thoracic02", "Thoracic10"});
  CHECK(expandSeries("LtRib", names) == std::vector<std::string>{"LtRib01"});
}
