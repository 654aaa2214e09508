// The assembly report: every connection's statistics in document order, totals that add up,
// rounding, non-finite numbers as null, and the atomic write.
#include <cmath>

#include "io/report_json.h"
#include "tests/io/evaluated_fixture.h"

using namespace bm;
using namespace bm::iotest;

TEST_CASE("assembly report: per connection and totals", "[io][report]") {
  auto st = evaluatedFixtureCreature();
  Json j = Json::parse(io::encodeAssemblyReport(*st, {"creature.beast.json", 12.34567}));
  CHECK(j["format"] == "beastmaster-assembly-report");
  CHECK(j["version"] == 1);
  CHECK(j["document"] == "creature.beast.json");
  REQUIRE(j["connections"].size() == st->connections.size());
  REQUIRE(st->connections.size() == 3);

  int bones = 0, changed = 0, added = 0, removed = 0;
  float gap = 0;
  for (size_t k = 0; k < st->connections.size(); ++k) {
    const ConnectionStats& c = st->connections[k];
    const Json& e = j["connections"][k];
    INFO("connection " << k);
    CHECK(e["out"] == std::string(slotName(c.connection.out)));
    CHECK(e["in"] == std::string(slotName(c.connection.in)));
    CHECK(e["outAnimal"] == "fixture_box");
    CHECK(e["inAnimal"] == "fixture_box");
    REQUIRE(e["rules"].size() == c.rules.size());
    for (size_t r = 0; r < c.rules.size(); ++r) CHECK(e["rules"][r] == c.rules[r]);
    REQUIRE(e["bones"].size() == c.bones.size());
    for (size_t b = 0; b < c.bones.size(); ++b) {
      CHECK(e["bones"][b]["bone"] == c.bones[b].bone);
      CHECK(e["bones"][b]["rule"] == c.bones[b].rule);
      CHECK(e["bones"][b]["lengthRatio"].get<double>() == Approx(c.bones[b].lengthRatio).epsilon(1e-5));
      CHECK(e["bones"][b]["diameterRatio"].get<double>() == Approx(c.bones[b].diameterRatio).epsilon(1e-5));
    }
    CHECK(e["vertebraeAdded"] == c.made.vertebraeAdded);
    CHECK(e["vertebraeRemoved"] == c.made.vertebraeRemoved);
    CHECK(e["largestJointGap"].get<double>() == Approx(c.largestJointGap).epsilon(1e-5).margin(1e-12));
    CHECK(e["milliseconds"].get<double>() == Approx(c.milliseconds).margin(0.0005));
    REQUIRE(e["notes"].size() == c.notes.size());
    changed += int(c.bones.size());
    added += c.made.vertebraeAdded;
    removed += c.made.vertebraeRemoved;
    gap = std::max(gap, c.largestJointGap);
  }
  CHECK(j["connections"][0]["out"] == "Neck");
  CHECK(j["connections"][0]["rules"][0].get<std::string>().rfind("3 ", 0) == 0);  // type B vertebrae
  CHECK(added > 0);

  REQUIRE(j["parts"].size() == 4);
  for (const Json& p : j["parts"]) bones += p["bones"].get<int>();
  const Json& t = j["totals"];
  CHECK(t["parts"] == 4);
  CHECK(t["bones"] == bones);
  CHECK(t["connections"] == 3);
  CHECK(t["bonesChanged"] == changed);
  CHECK(t["vertebraeAdded"] == added);
  CHECK(t["vertebraeRemoved"] == removed);
  CHECK(t["insertedBones"].get<int>() > 0);
  CHECK(t["largestJointGap"].get<double>() == Approx(gap).epsilon(1e-5).margin(1e-12));
  CHECK(t["evaluationMilliseconds"].get<double>() == 12.346);
}

TEST_CASE("assembly report: rounded numbers, null for non-finite, atomic write", "[io][report]") {
  CreatureState st;
  ConnectionStats c;
  c.connection = {Slot::LtUpperArm, Slot::Chest};
  c.rules = {"1 limb bone"};
  c.bones.push_back({"LtHumerus", "A (limb stretch)", 1.2f, std::nanf("")});
  c.largestJointGap = INFINITY;
  c.notes = {"a note"};
  st.connections.push_back(c);
  std::string text = io::encodeAssemblyReport(st, {"x.beast.json", 1});
  CHECK_THAT(text, Catch::Contains("\"lengthRatio\": 1.2,"));  // not 1.2000000476837158
  Json j = Json::parse(text);
  const Json& e = j["connections"][0];
  CHECK(e["outAnimal"] == "");  // no such part in this hand-made state
  CHECK(e["bones"][0]["diameterRatio"].is_null());
  CHECK(e["largestJointGap"].is_null());
  CHECK(j["totals"]["largestJointGap"].is_null());
  CHECK(j["totals"]["notes"] == 1);
  CHECK(j["parts"].empty());

  TempDir tmp;
  REQUIRE(io::writeAssemblyReport(tmp.path / "r.json", st, {"x.beast.json", 1}).ok);
  CHECK(readText(tmp.path / "r.json") == text);
  io::WriteResult w = io::writeAssemblyReport(tmp.path / "no/such/dir/r.json", st, {});
  CHECK_FALSE(w.ok);
  CHECK_THAT(w.error, Catch::Contains("no/such/dir"));
}

TEST_CASE("assembly report: bone vertices outside are counted in the final state, per part", "[io][report]") {
  auto st = evaluatedFixtureCreature();
  const Json before = Json::parse(io::encodeAssemblyReport(*st, {"creature.beast.json", 1}));
  // A bone vertex moved far from every skin after all connections ran: no connection's count
  // sees it, the final state's does.
  CreatureState moved = *st;
  PartState* head = moved.edit(Slot::Head);
  REQUIRE(head);
  REQUIRE_FALSE(head->bones.empty());
  head->bones.front().mesh.positions.front() += glm::vec3(0, 10, 0);
  const Json after = Json::parse(io::encodeAssemblyReport(moved, {"creature.beast.json", 1}));
  int sum = 0;
  for (size_t i = 0; i < after["parts"].size(); ++i) {
    const Json &a = after["parts"][i], &b = before["parts"][i];
    sum += a["boneVerticesOutside"].get<int>();
    CHECK(a["boneVerticesOutside"].get<int>() - b["boneVerticesOutside"].get<int>() == (a["slot"] == "Head" ? 1 : 0));
  }
  CHECK(after["totals"]["boneVerticesOutside"] == sum);
  CHECK(after["totals"]["boneVerticesOutside"].get<int>() == before["totals"]["boneVerticesOutside"].get<int>() + 1);
  CHECK(after["totals"]["boneVerticesOutsideWhenRun"] == before["totals"]["boneVerticesOutsideWhenRun"]);
}
