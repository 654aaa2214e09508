#include <catch2/catch.hpp>

#include <algorithm>

#include <string>

#include "engine/anatomy.h"

using namespace bm;

TEST_CASE("slot names round-trip and match thesis Table A-1", "[anatomy]") {
  const char* expected[] = {"Head", "Neck", "Chest", "Abdomen", "Tail", "RtUpperArm", "LtUpperArm",
                            "RtForearm", "LtForearm", "RtManus", "LtManus", "RtThigh", "LtThigh",
                            "RtLowerLeg", "LtLowerLeg", "RtPes", "LtPes"};
  int i = 0;
  for (Slot s : allSlots()) {
    CHECK(slotName(s) == expected[i]);
    REQUIRE(slotFromName(expected[i]).has_value());
    CHECK(*slotFromName(expected[i]) == s);
    ++i;
  }
  CHECK(i == kSlotCount);
  CHECK_FALSE(slotFromName("head").has_value());
  CHECK_FALSE(slotFromName("LeftPes").has_value());
}

TEST_CASE("sides and mirrors", "[anatomy]") {
  CHECK(slotSide(Slot::LtPes) == Side::Left);
  CHECK(slotSide(Slot::RtThigh) == Side::Right);
  CHECK(slotSide(Slot::Tail) == Side::Center);
  for (Slot s : allSlots()) {
    CHECK(mirrorSlot(mirrorSlot(s)) == s);
    CHECK(slotRegion(mirrorSlot(s)) == slotRegion(s));
  }
  CHECK(mirrorSlot(Slot::LtForearm) == Slot::RtForearm);
}

TEST_CASE("neighbours are symmetric and form a tree rooted at the chest", "[anatomy]") {
  int edges = 0;
  for (Slot a : allSlots()) {
    for (Slot b : neighbours(a)) {
      CHECK(areNeighbours(b, a));
      ++edges;
    }
    if (a == Slot::Chest) {
      CHECK_FALSE(proximalSlot(a).has_value());
    } else {
      REQUIRE(proximalSlot(a).has_value());
      CHECK(neighbours(a).front() == *proximalSlot(a));
    }
  }
  CHECK(edges == 2 * (kSlotCount - 1));  // a tree on 17 nodes
  CHECK(*proximalSlot(Slot::LtManus) == Slot::LtForearm);
  CHECK(*proximalSlot(Slot::RtThigh) == Slot::Abdomen);
  CHECK(*proximalSlot(Slot::LtUpperArm) == Slot::Chest);
  CHECK_FALSE(areNeighbours(Slot::LtForearm, Slot::RtUpperArm));
}

TEST_CASE("every neighbouring pair has one border kind with a fixed count", "[anatomy]") {
  for (Slot a : allSlots())
    for (Slot b : allSlots()) {
      auto k = borderKind(a, b);
      CHECK(k.has_value() == areNeighbours(a, b));
      if (k) {
        CHECK(borderKind(b, a) == k);
        CHECK(borderVertexCount(*k) > 0);
        CHECK(borderVertexCount(*k) % 4 == 0);
      }
    }
  CHECK(borderKind(Slot::LtForearm, Slot::LtManus) == BorderKind::Wrist);
  CHECK(borderKind(Slot::Abdomen, Slot::Tail) == BorderKind::AbdomenTail);
  CHECK(borderKind(Slot::Chest, Slot::RtUpperArm) == BorderKind::Shoulder);
}

TEST_CASE("connection types map to the thesis deformation kinds", "[anatomy]") {
  CHECK(deformKindOf(ConnectionType::LimbBone) == DeformKind::LimbStretch);
  CHECK(deformKindOf(ConnectionType::ScapulaToHumerus) == DeformKind::LimbStretch);
  CHECK(deformKindOf(ConnectionType::VertebraToVertebraOrHead) == DeformKind::VertebraCurve);
  CHECK(deformKindOf(ConnectionType::RibsToScapula) == DeformKind::TransverseStretch);
  CHECK(deformKindOf(ConnectionType::VertebraToScapulaOrPelvis) == DeformKind::SagittalShift);
  for (int n = 1; n <= 9; ++n) CHECK(connectionTypeFromNumber(n).has_value());
  CHECK_FALSE(connectionTypeFromNumber(0).has_value());
  CHECK_FALSE(connectionTypeFromNumber(10).has_value());
  CHECK(connectionAllowed(Slot::Neck, Slot::Chest));
  CHECK(connectionAllowed(Slot::Chest, Slot::Neck));
  CHECK_FALSE(connectionAllowed(Slot::Head, Slot::Chest));
  CHECK(usesManusPesSpecialCase(Slot::RtPes));
  CHECK_FALSE(usesManusPesSpecialCase(Slot::RtLowerLeg));
}

TEST_CASE("the extra limb pair: instance 2 of the forelimb slots, hanging from the chest", "[anatomy][extra]") {
  int extras = 0;
  for (Slot s : allPartSlots()) {
    REQUIRE(partSlotFromName(slotName(s)).has_value());
    CHECK(*partSlotFromName(slotName(s)) == s);
    CHECK(baseSlot(baseSlot(s)) == baseSlot(s));
    CHECK(slotRegion(baseSlot(s)) == slotRegion(s));
    CHECK(slotSide(baseSlot(s)) == slotSide(s));
    CHECK(*instanceSlot(baseSlot(s), slotInstance(s)) == s);
    CHECK(mirrorSlot(mirrorSlot(s)) == s);
    CHECK(slotInstance(mirrorSlot(s)) == slotInstance(s));
    if (!isExtraSlot(s)) continue;
    ++extras;
    CHECK_FALSE(slotFromName(slotName(s)).has_value());  // never an animal's own part
    CHECK(slotName(s) == std::string(slotName(baseSlot(s))) + "#" + std::to_string(slotInstance(s)));
    const Slot up = *proximalSlot(s);
    CHECK(areNeighbours(s, up));
    if (s != Slot::Chest2) CHECK(borderKind(s, up) == borderKind(baseSlot(s), baseSlot(up)));
    // It meets its own instance, or the one chest; never a primary limb.
    CHECK((isExtraSlot(up) || up == Slot::Chest));
    for (Slot n : neighbours(s)) CHECK((isExtraSlot(n) || n == Slot::Chest));
  }
  CHECK(extras == kPartSlotCount - kSlotCount);
  CHECK(*proximalSlot(Slot::LtUpperArm2) == Slot::Chest);
  CHECK(*proximalSlot(Slot::RtManus2) == Slot::RtForearm2);
  CHECK(mirrorSlot(Slot::LtForearm2) == Slot::RtForearm2);
  CHECK(borderKind(Slot::Chest, Slot::LtUpperArm2) == BorderKind::Shoulder);
  CHECK_FALSE(areNeighbours(Slot::LtForearm2, Slot::LtUpperArm));
  CHECK_FALSE(instanceSlot(Slot::Chest, 3).has_value());
  CHECK_FALSE(instanceSlot(Slot::LtThigh, 2).has_value());
  // The chest's own list is its asset's borders: the 17-slot table.
  for (Slot n : neighbours(Slot::Chest)) CHECK_FALSE(isExtraSlot(n));
}

TEST_CASE("the second trunk: a chest, neck, head and arms standing on the chest's front", "[anatomy][trunk]") {
  const std::vector<Slot> trunk{Slot::Chest2,      Slot::Neck2,      Slot::Head2,     Slot::LtUpperArm3, Slot::LtForearm3,
                                Slot::LtManus3,    Slot::RtUpperArm3, Slot::RtForearm3, Slot::RtManus3};
  for (Slot s : allPartSlots()) CHECK((slotTrunk(s) == 2) == (std::find(trunk.begin(), trunk.end(), s) != trunk.end()));
  CHECK(*proximalSlot(Slot::Chest2) == Slot::Chest);
  CHECK(*proximalSlot(Slot::Neck2) == Slot::Chest2);
  CHECK(*proximalSlot(Slot::Head2) == Slot::Neck2);
  CHECK(*proximalSlot(Slot::LtUpperArm3) == Slot::Chest2);
  CHECK(*proximalSlot(Slot::RtManus3) == Slot::RtForearm3);
  CHECK(*secondTrunkSlot(Slot::Neck) == Slot::Neck2);
  CHECK(*secondTrunkSlot(Slot::LtManus) == Slot::LtManus3);
  CHECK_FALSE(secondTrunkSlot(Slot::Abdomen).has_value());
  CHECK(slotName(Slot::LtUpperArm3) == std::string("LtUpperArm#3"));
  CHECK(*partSlotFromName("Chest#2") == Slot::Chest2);
  // It stands on the chest's neck border; the second chest lists its own neck and arms.
  CHECK(borderKind(Slot::Chest2, Slot::Chest) == BorderKind::NeckChest);
  CHECK(isAttachedRoot(Slot::Chest2));
  CHECK(isAttachedRoot(Slot::LtUpperArm2));
  CHECK_FALSE(isAttachedRoot(Slot::LtUpperArm3));
  CHECK(neighbours(Slot::Chest2) == std::vector<Slot>{Slot::Chest, Slot::Neck2, Slot::RtUpperArm3, Slot::LtUpperArm3});
  CHECK_FALSE(areNeighbours(Slot::Neck2, Slot::Chest));
  CHECK_FALSE(areNeighbours(Slot::LtUpperArm3, Slot::Chest));
  CHECK(connectionAllowed(Slot::Chest2, Slot::Chest));
}
