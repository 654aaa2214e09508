#include "io/document_io.h"

#include <algorithm>
#include <cmath>

#include "engine/rig/joints.h"
#include "io/json_fields.h"

namespace bm::io {
namespace fs = std::filesystem;
namespace {

using jsonf::Json;
using jsonf::Reader;

// Version 2 adds the extra limb pair and second trunk: slot names with an instance,
// "LtUpperArm#2". Version 3 marks a document with a pose, so that a build that knows no poses
// refuses it instead of dropping the pose; the pose itself reads in any version.
constexpr int kDocumentVersion = 3;
constexpr int kFirstVersionWithExtras = 2;
constexpr int kFirstVersionWithPose = 3;

bool readSlot(const Json& j, const std::string& field, const Reader& r, int version, Slot& out) {
  std::string name;
  if (!jsonf::asString(j, field, r, name)) return false;
  auto s = partSlotFromName(name);
  if (!s) {
    r.error(field, "'" + name + "' is not a slot name; expected one of Head, Neck, Chest, Abdomen, Tail, "
                                "Lt/RtUpperArm, Lt/RtForearm, Lt/RtManus, Lt/RtThigh, Lt/RtLowerLeg, Lt/RtPes"
                                " (from version 2 also Lt/RtUpperArm#2, Lt/RtForearm#2, Lt/RtManus#2, Chest#2, Neck#2, Head#2,"
                                " Lt/RtUpperArm#3, Lt/RtForearm#3, Lt/RtManus#3)");
    return false;
  }
  if (isExtraSlot(*s) && version < kFirstVersionWithExtras) {
    r.error(field, "'" + name + "' is an extra limb's slot, which documents have from version 2; this one says " +
                       std::to_string(version));
    return false;
  }
  out = *s;
  return true;
}

// "attach": {"to": "Chest", "site": "back"}: where an extra limb's upper arm hangs ("front": a
// second trunk's chest).
bool readAttach(const Json& j, const std::string& f, const Reader& r, int version, PartPlacement& p) {
  if (version < kFirstVersionWithExtras) {
    r.error(f, "attach belongs to an extra limb, which documents have from version 2");
    return false;
  }
  if (!jsonf::expectType(j, Json::value_t::object, "an object {to, site}", f, r)) return false;
  LimbAttachment a;
  bool ok = true;
  if (const Json* t = jsonf::member(j, "to", f, r, true)) ok &= readSlot(*t, f + ".to", r, version, a.to);
  else ok = false;
  if (const Json* s = jsonf::member(j, "site", f, r, true)) {
    std::string name;
    if (!jsonf::asString(*s, f + ".site", r, name)) {
      ok = false;
    } else if (auto site = attachSiteFromName(name)) {
      a.site = *site;
    } else {
      r.error(f + ".site", "site " + s->dump() + "; expected \"back\" or \"front\"");
      ok = false;
    }
  } else {
    ok = false;
  }
  if (ok) p.attach = a;
  return ok;
}

// Three numbers, each within +-limit.
bool readVec3(const Json& j, const std::string& field, float limit, const char* unit, const Reader& r,
              glm::vec3& out) {
  if (!j.is_array() || j.size() != 3) {
    r.error(field, std::string("expected an array of 3 numbers, found ") + jsonf::typeName(j) +
                       (j.is_array() ? " of " + std::to_string(j.size()) : std::string()));
    return false;
  }
  bool ok = true;
  for (int i = 0; i < 3; ++i) {
    std::string f = jsonf::index(field, i);
    if (!jsonf::asFloat(j[i], f, r, out[i])) {
      ok = false;
    } else if (!(std::fabs(out[i]) <= limit)) {
      r.error(f, j[i].dump() + " " + unit + "; expected at most " + jsonf::floatJson(limit).dump() + " either way");
      ok = false;
    }
  }
  return ok;
}

// An array of at most `limit` entries, or a problem saying why not.
bool expectArray(const Json& j, const char* what, const char* field, size_t limit, const char* why, const Reader& r) {
  if (!jsonf::expectType(j, Json::value_t::array, what, field, r)) return false;
  if (j.size() <= limit) return true;
  r.error(field, std::to_string(j.size()) + " entries; expected at most " + std::to_string(limit) + " (" + why + ")");
  return false;
}

bool readAlign(const Json& j, const std::string& f, const Reader& r, SnapAlign& out) {
  std::string s;
  if (!jsonf::asString(j, f, r, s)) return false;
  if (s == "socket" || s == "posture") {
    out = s == "posture" ? SnapAlign::Posture : SnapAlign::Socket;
    return true;
  }
  r.error(f, "align " + j.dump() + "; expected \"socket\" or \"posture\"");
  return false;
}

// An optional length or thickness factor (1 when absent): a number within the document's limits.
bool readProportion(const Json& j, const std::string& f, const char* name, const Reader& r, float& out) {
  const Json* v = jsonf::member(j, name, f, r, false);
  if (!v) return true;
  const std::string field = f + "." + name;
  if (!jsonf::asFloat(*v, field, r, out)) return false;
  if (!(out >= kMinProportion && out <= kMaxProportion)) {
    r.error(field, std::string(name) + " " + v->dump() + "; expected a number from " +
                       jsonf::floatJson(kMinProportion).dump() + " to " + jsonf::floatJson(kMaxProportion).dump());
    return false;
  }
  return true;
}

bool readPlacement(const Json& j, const std::string& f, const Reader& r, int version, PartPlacement& p) {
  if (!jsonf::expectType(j, Json::value_t::object, "an object {slot, animal, ...}", f, r)) return false;
  bool ok = true;
  if (const Json* s = jsonf::member(j, "slot", f, r, true)) ok &= readSlot(*s, f + ".slot", r, version, p.slot);
  else ok = false;
  if (const Json* a = jsonf::member(j, "animal", f, r, true)) ok &= jsonf::asString(*a, f + ".animal", r, p.animal);
  else ok = false;
  if (const Json* s = jsonf::member(j, "snap", f, r, false)) ok &= jsonf::asBool(*s, f + ".snap", r, p.snap);
  if (const Json* a = jsonf::member(j, "align", f, r, false)) ok &= readAlign(*a, f + ".align", r, p.align);
  if (const Json* t = jsonf::member(j, "translate", f, r, false))
    ok &= readVec3(*t, f + ".translate", kMaxTranslateMetres, "metres", r, p.translate);
  if (const Json* t = jsonf::member(j, "rotate", f, r, false))
    ok &= readVec3(*t, f + ".rotate", kMaxRotateDegrees, "degrees", r, p.rotateDegrees);
  if (const Json* s = jsonf::member(j, "scale", f, r, false)) {
    if (!jsonf::asFloat(*s, f + ".scale", r, p.scale)) {
      ok = false;
    } else if (!(p.scale >= kMinScale && p.scale <= kMaxScale)) {
      r.error(f + ".scale", "scale " + s->dump() + "; expected a number from " + jsonf::floatJson(kMinScale).dump() +
                                " to " + jsonf::floatJson(kMaxScale).dump());
      ok = false;
    }
  }
  ok &= readProportion(j, f, "length", r, p.length);
  ok &= readProportion(j, f, "thickness", r, p.thickness);
  if (const Json* a = jsonf::member(j, "attach", f, r, false)) ok &= readAttach(*a, f + ".attach", r, version, p);
  return ok;
}

Json vec3Json(const glm::vec3& v) {
  return Json::array({jsonf::floatJson(v.x), jsonf::floatJson(v.y), jsonf::floatJson(v.z)});
}

// A 4x4 matrix as 16 numbers, column by column (glm's order).
Json matrixJson(const glm::mat4& m) {
  Json a = Json::array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) a.push_back(jsonf::floatJson(m[c][r]));
  return a;
}

bool readMatrix(const Json& j, const std::string& field, const Reader& r, glm::mat4& out) {
  if (!jsonf::expectType(j, Json::value_t::array, "an array of 16 numbers", field, r)) return false;
  if (j.size() != 16) {
    r.error(field, "an array of 16 numbers (a 4x4 matrix, column by column); found " + std::to_string(j.size()));
    return false;
  }
  bool ok = true;
  for (int i = 0; i < 16; ++i) {
    std::string f = jsonf::index(field, size_t(i));
    float& v = out[i / 4][i % 4];
    if (!jsonf::asFloat(j[size_t(i)], f, r, v)) {
      ok = false;
    } else if (!(std::fabs(v) <= kMaxHoldEntry)) {
      r.error(f, j[size_t(i)].dump() + "; expected at most " + jsonf::floatJson(kMaxHoldEntry).dump() + " either way");
      ok = false;
    }
  }
  return ok;
}

// "hold": {"out": [16], "in": [16]}: where an unlinked connection's parts sat (UnlinkHold).
bool readHold(const Json& j, const std::string& field, const Reader& r, PartConnection& c) {
  if (!jsonf::expectType(j, Json::value_t::object, "an object {out, in}", field, r)) return false;
  const Json* o = jsonf::member(j, "out", field, r, true);
  const Json* i = jsonf::member(j, "in", field, r, true);
  UnlinkHold h;
  if (!o || !i || !readMatrix(*o, field + ".out", r, h.outPlacement) || !readMatrix(*i, field + ".in", r, h.inPlacement))
    return false;
  if (!c.unlinked) {
    r.error(field, "a hold belongs to an unlinked connection (\"unlinked\": true)");
    return false;
  }
  c.hold = h;
  return true;
}

}  // namespace

// "pose": {joint name: [x, y, z] degrees}; the names must be joint names (engine/rig/joints.h),
// whether this creature has them is known only once it is evaluated (engine/rig/pose.h).
bool readPose(const Json& j, const Reader& r, Pose& out) {
  if (!jsonf::expectType(j, Json::value_t::object, "an object {joint name: [x, y, z] degrees}", "pose", r)) return false;
  if (j.size() > kMaxPoseJoints) {
    r.error("pose", std::to_string(j.size()) + " joints; expected at most " + std::to_string(kMaxPoseJoints));
    return false;
  }
  bool ok = true;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string f = "pose." + it.key();
    if (!validJointName(it.key())) {
      r.error(f, "\"" + it.key() + "\" is not a joint name (letters, digits and underscore, as LtThigh_Femur)");
      ok = false;
      continue;
    }
    glm::vec3 degrees(0);
    if (readVec3(it.value(), f, kMaxPoseDegrees, "degrees", r, degrees)) out[it.key()] = degrees;
    else ok = false;
  }
  return ok;
}

LoadedDocument loadDocument(const fs::path& file) {
  LoadedDocument out;
  Reader r{file.string(), &out.problems};
  Json doc;
  int version = 1;
  if (!jsonf::readFile(file, doc, r, kMaxDocumentBytes) ||
      !jsonf::checkHeader(doc, "beastmaster-creature", r, kDocumentVersion, &version))
    return out;
  Document d;
  std::vector<fs::path> dirs;
  bool ok = true;
  if (const Json* lib = jsonf::member(doc, "library", "", r, false)) {
    if (!expectArray(*lib, "an array of folder names", "library", kMaxLibraryEntries, "folders to search", r)) {
      ok = false;
    } else {
      for (size_t i = 0; i < lib->size(); ++i) {
        std::string s;
        if (!jsonf::asString((*lib)[i], jsonf::index("library", i), r, s)) {
          ok = false;
          continue;
        }
        fs::path p(s);
        dirs.push_back(p.is_absolute() ? p : (file.parent_path() / p).lexically_normal());
      }
    }
  }
  if (const Json* parts = jsonf::member(doc, "parts", "", r, true)) {
    if (!expectArray(*parts, "an array of parts", "parts", kMaxDocumentParts, "one per slot", r)) {
      ok = false;
    } else {
      for (size_t i = 0; i < parts->size(); ++i) {
        PartPlacement p;
        if (readPlacement((*parts)[i], jsonf::index("parts", i), r, version, p)) d.parts.push_back(p);
        else ok = false;
        if ((*parts)[i].is_object() && !(*parts)[i].contains("scale")) out.withoutScale.push_back(p.slot);
      }
    }
  } else {
    ok = false;
  }
  if (const Json* conns = jsonf::member(doc, "connections", "", r, false)) {
    if (!expectArray(*conns, "an array of {out, in}", "connections", kMaxDocumentConnections,
                     "one per pair of neighbouring slots", r)) {
      ok = false;
    } else {
      for (size_t i = 0; i < conns->size(); ++i) {
        const Json& e = (*conns)[i];
        std::string f = jsonf::index("connections", i);
        if (!jsonf::expectType(e, Json::value_t::object, "an object {out, in}", f, r)) {
          ok = false;
          continue;
        }
        PartConnection c;
        const Json* o = jsonf::member(e, "out", f, r, true);
        const Json* in = jsonf::member(e, "in", f, r, true);
        bool eok = o && in;
        if (o) eok &= readSlot(*o, f + ".out", r, version, c.out);
        if (in) eok &= readSlot(*in, f + ".in", r, version, c.in);
        if (const Json* u = jsonf::member(e, "unlinked", f, r, false)) {
          if (jsonf::expectType(*u, Json::value_t::boolean, "true or false", f + ".unlinked", r)) c.unlinked = u->get<bool>();
          else eok = false;
        }
        if (const Json* h = jsonf::member(e, "hold", f, r, false)) eok &= readHold(*h, f + ".hold", r, c);
        if (eok) d.connections.push_back(c);
        ok &= eok;
      }
    }
  }
  if (const Json* pose = jsonf::member(doc, "pose", "", r, false)) ok &= readPose(*pose, r, d.pose);
  if (ok) {
    out.document = std::move(d);
    out.libraryDirs = std::move(dirs);
  } else {
    out.withoutScale.clear();
  }
  return out;
}

std::string encodeDocument(const fs::path& file, const Document& doc, const std::vector<fs::path>& libraryDirs) {
  Json j = Json::object();
  j["format"] = "beastmaster-creature";
  // Version 1 while the document has no extra limb, so that older builds still open it.
  j["version"] = !doc.pose.empty() ? kFirstVersionWithPose : doc.namesExtraSlots() ? kFirstVersionWithExtras : 1;
  if (!libraryDirs.empty()) {
    Json lib = Json::array();
    fs::path base = file.parent_path();
    for (const fs::path& d : libraryDirs) {
      // Relative to the document, so a folder of documents and animals can move as a whole.
      fs::path rel = d.is_absolute() == base.is_absolute() || base.empty() ? d.lexically_relative(base.empty() ? "." : base) : fs::path();
      lib.push_back(rel.empty() ? d.generic_string() : rel.generic_string());
    }
    j["library"] = lib;
  }
  Json parts = Json::array();
  for (const PartPlacement& p : doc.parts) {
    Json e = Json::object();
    e["slot"] = std::string(slotName(p.slot));
    e["animal"] = p.animal;
    if (p.snap) e["snap"] = true;
    if (p.align == SnapAlign::Posture) e["align"] = "posture";
    if (p.translate != glm::vec3(0)) e["translate"] = vec3Json(p.translate);
    if (p.rotateDegrees != glm::vec3(0)) e["rotate"] = vec3Json(p.rotateDegrees);
    e["scale"] = jsonf::floatJson(p.scale);  // always: a part without one is sized on load
    if (p.length != 1.0f) e["length"] = jsonf::floatJson(p.length);
    if (p.thickness != 1.0f) e["thickness"] = jsonf::floatJson(p.thickness);
    if (p.attach)
      e["attach"] = Json{{"to", std::string(slotName(p.attach->to))}, {"site", std::string(attachSiteName(p.attach->site))}};
    parts.push_back(e);
  }
  j["parts"] = parts;
  Json conns = Json::array();
  for (const PartConnection& c : doc.connections) {
    Json e{{"out", std::string(slotName(c.out))}, {"in", std::string(slotName(c.in))}};
    if (c.unlinked) e["unlinked"] = true;
    if (c.hold) e["hold"] = Json{{"out", matrixJson(c.hold->outPlacement)}, {"in", matrixJson(c.hold->inPlacement)}};
    conns.push_back(e);
  }
  j["connections"] = conns;
  if (!doc.pose.empty()) {
    Json pose = Json::object();
    for (const auto& [joint, degrees] : doc.pose) pose[joint] = vec3Json(degrees);
    j["pose"] = pose;
  }
  return jsonf::dumpFile(j);
}

WriteResult saveDocument(const fs::path& file, const Document& doc, const std::vector<fs::path>& libraryDirs) {
  return writeFileAtomic(file, encodeDocument(file, doc, libraryDirs));
}

}  // namespace bm::io
