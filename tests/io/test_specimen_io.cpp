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
  {
    auto res = replaced("\"stance\": \"digitigrade\"", "\"stance\": \"hopping\"");
    CHECK(!res.specimen);
    CHECK(hasField(res, "stance"));
  }
  {
    auto res = replaced("\"thoracic\": 13", "\"thoracic\": \"many\"");
    CHECK(!res.specimen);
    CHECK(hasField(res, "spine.thoracic"));
  }
  {
    auto res = replaced("\"ribPairs\": 13", "\"ribPairs\": 14");
    CHECK(!res.specimen);
    CHECK(hasField(res, "ribPairs"));
  }
  {
    auto res = replaced("\"format\": \"beastmaster-specimen\"", "\"format\": \"other\"");
    CHECK(!res.specimen);
    CHECK(hasField(res, "format"));
  }
  {
    auto res = replaced("\"version\": 1", "\"version\": 7");
    CHECK(!res.specimen);
    CHECK(hasField(res, "version"));
  }
  {
    auto res = replaced("\"tip\": \"claw\"", "\"tip\": \"claw\", \"separateToes\": \"yes\"");
    CHECK(!res.specimen);
    CHECK(hasField(res, "fore.separateToes"));
  }
  {
    auto res = replaced("\"claw\": 0.012", "\"claw\": -1");
    CHECK(!res.specimen);
    CHECK(hasField(res, "fore.claw"));
  }
  CHECK(!io::parseSpecimen("{ not json", "bad.json").specimen);
  CHECK(!io::readSpecimen("/nonexistent/specimen.json").specimen);
}
