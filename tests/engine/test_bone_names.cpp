#include <catch2/catch.hpp>

#include "engine/bone_names.h"

using namespace bm;

TEST_CASE("bone names parse and format canonically", "[bones]") {
  for (const char* n : {"Skull", "Cervical03", "Thoracic12", "LtRib05", "LtScapula", "Sternum",
                        "Pelvis", "RtHumerus", "LtCarpal2", "LtMetacarpal3", "LtPhalanx3_1",
                        "Caudal21", "Sacrum", "Cervical100", "Caudal207"}) {
    auto p = parseBoneName(n);
    REQUIRE(p.has_value());
    CHECK(formatBoneName(*p) == n);
  }
  CHECK_FALSE(parseBoneName("Wing").has_value());
  CHECK_FALSE(parseBoneName("LtRib1234").has_value());
  CHECK_FALSE(parseBoneName("Phalanx_2").has_value());
  // Found by fuzz_sidecar under UBSan: the digits were summed into an int before their count was
  // checked, so a long number overflowed (tests/fuzz/regressions/fuzz_sidecar/).
  CHECK_FALSE(parseBoneName("Cervical555555555555").has_value());
  CHECK_FALSE(parseBoneName("Phalanx1_99999999999").has_value());
}

TEST_CASE("bone names are checked against the slot", "[bones]") {
  CHECK(checkBoneName("LtFemur", Slot::LtThigh).empty());
  CHECK_FALSE(checkBoneName("RtFemur", Slot::LtThigh).empty());
  CHECK_FALSE(checkBoneName("LtFemur", Slot::LtUpperArm).empty());
  CHECK_FALSE(checkBoneName("Femur", Slot::LtThigh).empty());
  CHECK_FALSE(checkBoneName("Cervical3", Slot::Neck).empty());
  CHECK(checkBoneName("Cervical03", Slot::Neck).empty());
  CHECK(checkBoneName("Cervical150", Slot::Neck).empty());  // a long neck's inserted vertebrae
  CHECK_FALSE(checkBoneName("Cervical003", Slot::Neck).empty());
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
  // Past 99 a series sorts by its number, not as text.
  CHECK(expandSeries("Cervical", {"Cervical100", "Cervical99", "Cervical09", "Cervical101"}) ==
        std::vector<std::string>{"Cervical09", "Cervical99", "Cervical100", "Cervical101"});
}
