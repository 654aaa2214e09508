// specimen.json: round trip and clear errors naming the field.
#include <catch2/catch.hpp>

#include <filesystem>

#include "io/specimen_io.h"

using namespace bm;

TEST_CASE("specimen.json round-trips to the same bytes", "[specimen]") {
  const auto file = std::filesystem::path(BM_ASSETS_DIR) / "dog" / "specimen.json";
  const io::SpecimenReadResult r = io::readSpecimen(file);
  for (const auto& p : r.problems) INFO(p.str());
  REQUIRE(r.specimen);
  CHECK(r.specimen->id == "dog");
  CHECK(r.specimen->spine.thoracic == 13);
  CHECK(r.specimen->fore.digits.size() == 5);
  const std::string text = io::specimenToJson(*r.specimen);
  const io::SpecimenReadResult again = io::parseSpecimen(text, "again");
  REQUIRE(again.specimen);
  CHECK(io::specimenToJson(*again.specimen) == text);
  CHECK_FALSE(r.specimen->hind.separateToes);
  CHECK(r.specimen->fore.claw == Approx(0.012f));
  const io::SpecimenReadResult eagle = io::readSpecimen(std::filesystem::path(BM_ASSETS_DIR) / "eagle" / "specimen.json");
  REQUIRE(eagle.specimen);
  CHECK(eagle.specimen->hind.separateToes);
  CHECK(io::specimenToJson(*eagle.specimen).find("\"separateToes\": true") != std::string::npos);
}

TEST_CASE("specimen.json errors name the file and field", "[specimen]") {
  const auto file = std::filesystem::path(BM_ASSETS_DIR) / "dog" / "specimen.json";
  const io::SpecimenReadResult r = io::readSpecimen(file);
  REQUIRE(r.specimen);
  std::string text = io::specimenToJson(*r.specimen);
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const auto at = t.find(from);
    REQUIRE(at != std::string::npos);
    t.replace(at, from.size(), to);
    return io::parseSpecimen(t, "bad.json");
  };
  auto hasField = [](const io::SpecimenReadResult& res, const std::string& field) {
    for (const auto& p : res.problems)
      if (p.field == field && p.file == "bad.json") return true;
    return false;
  };
  // Each edit of the dog's normal form, and the field its error must name.
  const struct {
    const char* from;
    const char* to;
    const char* field;
  } cases[] = {
      {"\"stance\": \"digitigrade\"", "\"stance\": \"hopping\"", "stance"},
      {"\"thoracic\": 13", "\"thoracic\": \"many\"", "spine.thoracic"},
      {"\"ribPairs\": 13", "\"ribPairs\": 14", "ribPairs"},
      {"\"format\": \"beastmaster-specimen\"", "\"format\": \"other\"", "format"},
      {"\"version\": 2", "\"version\": 7", "version"},
      {"\"tip\": \"claw\"", "\"tip\": \"claw\", \"separateToes\": \"yes\"", "fore.separateToes"},
      {"\"claw\": 0.012", "\"claw\": -1", "fore.claw"},
      {"\"patella\": 0.022", "\"patella\": \"big\"", "hind.patella"},
      {"\"orbitAngle\": 60.0", "\"orbitAngle\": 200", "head.orbitAngle"},
      {"\"mouthCorner\": 0.55", "\"mouthCorner\": 1.5", "head.mouthCorner"},
      {"\"nosePad\": 0.035", "\"nosePad\": \"wet\"", "head.nosePad"},
  };
  for (const auto& c : cases) {
    INFO(c.to);
    const auto res = replaced(c.from, c.to);
    CHECK(!res.specimen);
    CHECK(hasField(res, c.field));
  }
  CHECK(!io::parseSpecimen("{ not json", "bad.json").specimen);
  CHECK(!io::readSpecimen("/nonexistent/specimen.json").specimen);
}

// fuzz_specimen (issue 11): a direction component or a list entry past float range read as
// infinity and was written back as null, so the normal form did not read back. Numbers are
// limited to 1e9 in magnitude everywhere in a specimen; at the limit they read and round-trip.
TEST_CASE("specimen.json numbers past 1e9 are refused, in directions and lists too", "[specimen][limits]") {
  const auto file = std::filesystem::path(BM_ASSETS_DIR) / "dog" / "specimen.json";
  const io::SpecimenReadResult r = io::readSpecimen(file);
  REQUIRE(r.specimen);
  const std::string text = io::specimenToJson(*r.specimen);
  auto withPhalanxDirX = [&](const std::string& x) {
    std::string t = text;
    const std::string key = "\"phalanxDir\": [";
    const auto at = t.find(key);
    REQUIRE(at != std::string::npos);
    const auto comma = t.find(',', at);
    t.replace(at + key.size(), comma - at - key.size(), x);
    return io::parseSpecimen(t, "limit.json");
  };
  const io::SpecimenReadResult atLimit = withPhalanxDirX("1e9");
  REQUIRE(atLimit.specimen);
  const std::string normal = io::specimenToJson(*atLimit.specimen);
  const io::SpecimenReadResult back = io::parseSpecimen(normal, "again.json");
  REQUIRE(back.specimen);
  CHECK(io::specimenToJson(*back.specimen) == normal);
  for (const char* past : {"1.0001e9", "-1.0001e9", "8.9e45"}) {
    INFO(past);
    const io::SpecimenReadResult res = withPhalanxDirX(past);
    CHECK(!res.specimen);
    REQUIRE(!res.problems.empty());
    CHECK(res.problems.front().field == "fore.phalanxDir");
  }
  std::string girth = text;
  const std::string proximal = "\"proximal\": ";
  const auto at = girth.find(proximal);
  REQUIRE(at != std::string::npos);
  girth.insert(at + proximal.size(), "1e40");
  girth.erase(at + proximal.size() + 4, girth.find_first_of(",\n}", at + proximal.size() + 4) - (at + proximal.size() + 4));
  const io::SpecimenReadResult res = io::parseSpecimen(girth, "limit.json");
  CHECK(!res.specimen);
  REQUIRE(!res.problems.empty());
  CHECK(res.problems.front().field == "fore.girth.proximal");
  // A girth field missing is named.
  std::string missing = text;
  const auto m = missing.find("\"midLower\": ");
  REQUIRE(m != std::string::npos);
  missing.replace(m, 10, "\"midlower\"");  // the key misspelt
  const io::SpecimenReadResult r2 = io::parseSpecimen(missing, "missing.json");
  CHECK(!r2.specimen);
  bool named = false;
  for (const auto& p : r2.problems) named = named || p.field == "fore.girth.midLower";
  CHECK(named);
}

TEST_CASE("a version 1 specimen, its girths listed in order, reads as the same specimen", "[specimen]") {
  const io::SpecimenReadResult r = io::readSpecimen(std::filesystem::path(BM_ASSETS_DIR) / "dog" / "specimen.json");
  REQUIRE(r.specimen);
  const std::string text = io::specimenToJson(*r.specimen);
  std::string old = text;
  old.replace(old.find("\"version\": 2"), 12, "\"version\": 1");
  for (std::size_t at = old.find("\"girth\": {"); at != std::string::npos; at = old.find("\"girth\": {", at)) {
    const std::size_t end = old.find('}', at);
    std::string list;
    for (const char* name : {"proximal", "midUpper", "middle", "midLower", "distal", "midAutopod"}) {
      const std::size_t k = old.find(std::string("\"") + name + "\": ", at) + std::string(name).size() + 4;
      list += (list.empty() ? "" : ", ") + old.substr(k, old.find_first_of(",\n}", k) - k);
    }
    old.replace(at, end + 1 - at, "\"girth\": [" + list + "]");
  }
  REQUIRE(old.find("\"girth\": [") != std::string::npos);
  const io::SpecimenReadResult back = io::parseSpecimen(old, "old.json");
  REQUIRE(back.specimen);
  CHECK(io::specimenToJson(*back.specimen) == text);
}
