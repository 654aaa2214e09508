#include "io/animal_file.h"

#include <algorithm>

#include "io/json_fields.h"

namespace bm::io {

using jsonf::Json;

namespace {
constexpr Stance kStances[] = {Stance::Plantigrade, Stance::Digitigrade, Stance::Unguligrade, Stance::Sprawling,
                               Stance::Avian};
}

bool isValidAnimalId(const std::string& id) {
  return !id.empty() && std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

bool readAnimalFile(const std::filesystem::path& file, AnimalInfo& out, Problems& problems) {
  jsonf::Reader r{file.string(), &problems};
  Json doc;
  if (!jsonf::readFile(file, doc, r)) return false;
  if (!jsonf::checkHeader(doc, "beastmaster-animal", r)) return false;
  bool ok = true;
  if (const Json* n = jsonf::member(doc, "name", "", r, true)) {
    if (jsonf::asString(*n, "name", r, out.name)) {
      if (out.name.empty() || out.name.size() > 64) {
        r.error("name", "name of " + std::to_string(out.name.size()) + " characters; expected 1 to 64");
        ok = false;
      }
    } else {
      ok = false;
    }
  } else {
    ok = false;
  }
  if (const Json* t = jsonf::member(doc, "taxon", "", r, true))
    ok &= jsonf::asString(*t, "taxon", r, out.taxon);
  else
    ok = false;
  if (const Json* s = jsonf::member(doc, "stance", "", r, true)) {
    std::string name;
    if (jsonf::asString(*s, "stance", r, name)) {
      bool found = false;
      for (Stance st : kStances)
        if (stanceName(st) == name) {
          out.stance = st;
          found = true;
        }
      if (!found) {
        r.error("stance", "'" + name + "'; expected plantigrade, digitigrade, unguligrade, sprawling or avian");
        ok = false;
      }
    } else {
      ok = false;
    }
  } else {
    ok = false;
  }
  if (const Json* u = jsonf::member(doc, "units", "", r, true)) {
    std::string units;
    if (jsonf::asString(*u, "units", r, units) && units != "m") {
      r.error("units", "'" + units + "'; expected 'm' (metres)");
      ok = false;
    } else if (!u->is_string()) {
      ok = false;
    }
  } else {
    ok = false;
  }
  if (const Json* m = jsonf::member(doc, "measurements", "", r, false))
    ok &= jsonf::expectType(*m, Json::value_t::object, "an object", "measurements", r);
  return ok;
}

bool encodeAnimalFile(const AnimalInfo& info, const std::string& measurementsJson, std::string& text,
                      std::string& error) {
  Json doc = Json::object();
  doc["format"] = "beastmaster-animal";
  doc["version"] = 1;
  doc["name"] = info.name;
  doc["taxon"] = info.taxon;
  doc["stance"] = std::string(stanceName(info.stance));
  doc["units"] = "m";
  if (!measurementsJson.empty()) {
    Json m;
    try {
      m = Json::parse(measurementsJson);
    } catch (const std::exception& e) {
      error = std::string("measurements are not valid JSON: ") + e.what();
      return false;
    }
    if (!m.is_object()) {
      error = "measurements must be a JSON object";
      return false;
    }
    doc["measurements"] = m;
  }
  text = jsonf::dumpFile(doc);
  return true;
}

}  // namespace bm::io
