// Which part of each selected group connects (thesis 4.3).
#include <catch2/catch.hpp>

#include "engine/creature/pairing.h"

using namespace bm;

namespace {
Document withParts(std::initializer_list<Slot> slots) {
  Document d;
  for (Slot s : slots) d.parts.push_back({s, "a"});
  return d;
}
}  // namespace

TEST_CASE("the out part comes from the first group and the in part from the second", "[pairing]") {
  Document d = withParts({Slot::Head, Slot::Neck, Slot::Chest});
  d.connections = {{Slot::Head, Slot::Neck}};
  PairingResult r = findPairing(d, {Slot::Head, Slot::Neck}, {Slot::Chest});
  REQUIRE(r.connection);
  CHECK(r.connection->out == Slot::Neck);
  CHECK(r.connection->in == Slot::Chest);
  CHECK(r.candidates == 1);
  PairingResult back = findPairing(d, {Slot::Chest}, {Slot::Head, Slot::Neck});
  REQUIRE(back.connection);
  CHECK(back.connection->out == Slot::Chest);
  CHECK(back.connection->in == Slot::Neck);
}

TEST_CASE("no neighbouring parts: no connection and a message naming both groups", "[pairing]") {
  Document d = withParts({Slot::Head, Slot::Chest});
  PairingResult r = findPairing(d, {Slot::Head}, {Slot::Chest});
  CHECK_FALSE(r.connection);
  CHECK(r.message.find("Head") != std::string::npos);
  CHECK(r.message.find("Chest") != std::string::npos);
  CHECK(r.message.find("borders") != std::string::npos);
}

TEST_CASE("already connected neighbours, in either direction, are not offered again", "[pairing]") {
  Document d = withParts({Slot::Neck, Slot::Chest});
  d.connections = {{Slot::Chest, Slot::Neck}};
  PairingResult r = findPairing(d, {Slot::Neck}, {Slot::Chest});
  CHECK_FALSE(r.connection);
  CHECK(r.message.find("already connected") != std::string::npos);
}

TEST_CASE("a part in both groups, missing parts and empty groups are refused", "[pairing]") {
  Document d = withParts({Slot::Neck, Slot::Chest});
  CHECK_FALSE(findPairing(d, {Slot::Neck, Slot::Chest}, {Slot::Chest}).connection);
  CHECK_FALSE(findPairing(d, {}, {Slot::Chest}).connection);
  CHECK_FALSE(findPairing(d, {Slot::Head}, {Slot::Neck}).connection);  // Head not placed
}

TEST_CASE("among several valid pairs the anatomical one wins", "[pairing]") {
  // Abdomen borders both the chest and the left thigh: the abdomen hangs from the chest.
  Document d = withParts({Slot::Abdomen, Slot::Tail, Slot::Chest, Slot::LtThigh});
  d.connections = {{Slot::Tail, Slot::Abdomen}, {Slot::LtThigh, Slot::Chest}};
  // LtThigh-Chest are not neighbours, but they are one group here for the test's sake.
  PairingResult r = findPairing(d, {Slot::Abdomen, Slot::Tail}, {Slot::Chest, Slot::LtThigh});
  REQUIRE(r.connection);
  CHECK(r.candidates == 2);
  CHECK(r.connection->out == Slot::Abdomen);
  CHECK(r.connection->in == Slot::Chest);
  CHECK(r.message.find("2 possible") != std::string::npos);
}

TEST_CASE("connected groups follow linked connections, not unlinked ones", "[pairing]") {
  Document d = withParts({Slot::Head, Slot::Neck, Slot::Chest, Slot::Tail});
  d.connections = {{Slot::Head, Slot::Neck}, {Slot::Neck, Slot::Chest}};
  CHECK(connectedGroup(d, Slot::Head) == std::vector<Slot>{Slot::Head, Slot::Neck, Slot::Chest});
  CHECK(connectedGroup(d, Slot::Tail) == std::vector<Slot>{Slot::Tail});
  d.connections[1].unlinked = true;
  CHECK(connectedGroup(d, Slot::Head) == std::vector<Slot>{Slot::Head, Slot::Neck});
}
