#include "io/report_json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "engine/creature/evaluate.h"
#include "engine/skin/enclose_bones.h"
#include "io/json_fields.h"

namespace bm::io {
namespace {

using jsonf::Json;

// 6 significant digits: ratios and gaps read as the engine's float precision, not as
// 1.2000000476837158.
Json number(double v, const char* format = "%.6g") {
  if (!std::isfinite(v)) return nullptr;
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return std::strtod(buf, nullptr);
}

Json millis(double ms) { return number(ms, "%.3f"); }

Json strings(const std::vector<std::string>& v) {
  Json a = Json::array();
  for (const std::string& s : v) a.push_back(s);
  return a;
}

std::string animalIn(const CreatureState& st, Slot s) {
  const PartState* p = st.part(s);
  return p ? p->animal : std::string();
}

// The skin stage's part of a connection (engine/skin/skin_stage.h). Seam pairs are counted, not
// listed: they are vertex indices for the merge, not something to read.
Json skinJson(const SkinStageStats& s, const ConnectionResult& made) {
  Json j = Json::object();
  j["ran"] = s.ran;
  j["part"] = s.skinPart;
  j["seamGapBefore"] = number(s.seamGapBefore);
  j["seamPairs"] = made.seamPairs.size();
  j["verticesMoved"] = s.verticesMoved;
  j["maxFollowDisplacement"] = number(s.maxFollowDisplacement);
  j["ringsAdded"] = s.ringsAdded;
  j["ringsCut"] = s.ringsCut;
  j["bandRows"] = s.bandRows;
  j["bandQuads"] = s.bandQuads;
  j["shortenedBy"] = number(s.shortenedBy);
  if (s.volumeMeasured) {
    j["volumeBefore"] = number(s.volumeBefore);
    j["volumeAfter"] = number(s.volumeAfter);
  } else {
    j["volumeBefore"] = nullptr;
    j["volumeAfter"] = nullptr;
  }
  j["smoothMaxMove"] = number(s.smoothMaxMove);
  j["encloseRounds"] = s.encloseRounds;
  j["boneVerticesOutside"] = s.boneVerticesOutside;
  Json ms = Json::object();
  ms["follow"] = millis(s.followMs);
  ms["extrude"] = millis(s.extrudeMs);
  ms["seam"] = millis(s.seamMs);
  ms["smooth"] = millis(s.smoothMs);
  j["milliseconds"] = std::move(ms);
  j["problems"] = strings(s.problems);
  return j;
}

// The joints of one connection in the final state (engine checkJoints), and the largest opening.
Json jointsJson(const std::vector<JointCheck>& all, int connection, float& opening) {
  Json a = Json::array();
  opening = 0;
  for (const JointCheck& j : all) {
    if (j.connection != connection) continue;
    Json e = Json::object();
    e["joint"] = j.name;
    e["made"] = number(j.made);
    e["now"] = number(j.now);
    e["holds"] = j.holds;
    a.push_back(std::move(e));
    opening = std::isfinite(j.now) ? std::max(opening, std::fabs(j.now - j.made)) : INFINITY;
  }
  return a;
}

// The one place ConnectionStats becomes JSON (see the header).
Json connectionJson(const CreatureState& st, const ConnectionStats& c, const std::vector<JointCheck>& joints,
                    int index, float& gap) {
  Json j = Json::object();
  j["out"] = std::string(slotName(c.connection.out));
  j["in"] = std::string(slotName(c.connection.in));
  j["outAnimal"] = animalIn(st, c.connection.out);
  j["inAnimal"] = animalIn(st, c.connection.in);
  j["rules"] = strings(c.rules);
  Json bones = Json::array();
  for (const BoneChange& b : c.bones) {
    Json e = Json::object();
    e["bone"] = b.bone;
    e["rule"] = b.rule;
    e["lengthRatio"] = number(b.lengthRatio);
    e["diameterRatio"] = number(b.diameterRatio);
    bones.push_back(std::move(e));
  }
  j["bones"] = std::move(bones);
  j["vertebraeAdded"] = c.made.vertebraeAdded;
  j["vertebraeRemoved"] = c.made.vertebraeRemoved;
  // The final state's gap: what the rule left when it ran plus how far a later step opened it.
  float opening = 0;
  j["joints"] = jointsJson(joints, index, opening);
  gap = c.largestJointGap + opening;
  j["largestJointGap"] = number(gap);
  j["rejoins"] = c.rejoins;
  j["milliseconds"] = millis(c.milliseconds);
  j["notes"] = strings(c.notes);
  j["skin"] = skinJson(c.skin, c.made);
  return j;
}

}  // namespace

Json vec3(const glm::vec3& v) { return Json::array({number(v.x), number(v.y), number(v.z)}); }

// The plausibility advice (engine/advice/plausibility.h): figures and the lines people read.
Json plausibilityJson(const Plausibility& p) {
  Json j = Json::object();
  j["massKg"] = number(p.balance.massKg);
  j["centreOfMass"] = vec3(p.balance.centreOfMass);
  j["supportMargin"] = p.balance.margin ? number(*p.balance.margin) : Json(nullptr);
  Json support = Json::array();
  for (const glm::vec3& v : p.balance.support) support.push_back(vec3(v));
  j["support"] = std::move(support);
  Json limbs = Json::array();
  for (const LimbLoad& l : p.limbs)
    limbs.push_back({{"slot", std::string(slotName(l.slot))}, {"diameterRatio", number(l.diameterRatio)}});
  j["limbs"] = std::move(limbs);
  Json sides = Json::array();
  for (const SideDifference& d : p.sides)
    sides.push_back({{"left", std::string(slotName(d.left))}, {"right", std::string(slotName(mirrorSlot(d.left)))},
                     {"metres", number(d.metres)}, {"sameAnimal", d.sameAnimal}});
  j["sides"] = std::move(sides);
  j["advice"] = strings(p.advice);
  return j;
}

namespace {

// The parts in slot order, each with its bone vertices outside every skin in the final state.
Json partsJson(const CreatureState& st, int& boneCount, int& insertedCount, int& outsideCount) {
  Json parts = Json::array();
  const std::vector<std::pair<Slot, int>> outside = boneVerticesOutsideEachPart(st);
  for (const auto& [s, out] : outside) {
    const PartState* p = st.part(s);
    int inserted = 0;
    for (const BoneState& b : p->bones) inserted += b.inserted ? 1 : 0;
    Json e = Json::object();
    e["slot"] = std::string(slotName(s));
    e["animal"] = p->animal;
    e["bones"] = int(p->bones.size());
    e["insertedBones"] = inserted;
    e["boneVerticesOutside"] = out;
    parts.push_back(std::move(e));
    boneCount += int(p->bones.size());
    insertedCount += inserted;
    outsideCount += out;
  }
  return parts;
}

}  // namespace

std::string encodeAssemblyReport(const CreatureState& st, const AssemblyReportInfo& info) {
  Json doc = Json::object();
  doc["format"] = "beastmaster-assembly-report";
  doc["version"] = 1;
  doc["document"] = info.document;
  int boneCount = 0, insertedCount = 0, outsideNow = 0;
  doc["parts"] = partsJson(st, boneCount, insertedCount, outsideNow);

  Json conns = Json::array();
  int changed = 0, added = 0, removed = 0, notes = 0, skinProblems = 0, outside = 0;
  float gap = 0;
  bool gapFinite = true;
  double ms = 0;
  const std::vector<JointCheck> joints = checkJoints(st);
  int holding = 0;
  for (const JointCheck& j : joints) holding += j.holds ? 1 : 0;
  for (size_t k = 0; k < st.connections.size(); ++k) {
    const ConnectionStats& c = st.connections[k];
    float cgap = 0;
    conns.push_back(connectionJson(st, c, joints, int(k), cgap));
    changed += int(c.bones.size());
    added += c.made.vertebraeAdded;
    removed += c.made.vertebraeRemoved;
    notes += int(c.notes.size());
    skinProblems += int(c.skin.problems.size());
    outside += c.skin.boneVerticesOutside;
    if (!std::isfinite(cgap)) gapFinite = false;
    else gap = std::max(gap, cgap);
    ms += c.milliseconds;
  }
  doc["connections"] = std::move(conns);

  Json totals = Json::object();
  totals["parts"] = doc["parts"].size();
  totals["bones"] = boneCount;
  totals["insertedBones"] = insertedCount;
  totals["connections"] = st.connections.size();
  totals["bonesChanged"] = changed;
  totals["vertebraeAdded"] = added;
  totals["vertebraeRemoved"] = removed;
  totals["largestJointGap"] = gapFinite ? number(gap) : Json(nullptr);
  totals["joints"] = joints.size();
  totals["jointsHolding"] = holding;
  totals["notes"] = notes;
  totals["skinProblems"] = skinProblems;
  totals["boneVerticesOutside"] = outsideNow;
  totals["boneVerticesOutsideWhenRun"] = outside;
  totals["connectionMilliseconds"] = millis(ms);
  totals["evaluationMilliseconds"] = millis(info.evaluationMilliseconds);
  doc["totals"] = std::move(totals);
  if (info.plausibility) doc["plausibility"] = plausibilityJson(*info.plausibility);
  return jsonf::dumpFile(doc);
}

WriteResult writeAssemblyReport(const std::filesystem::path& file, const CreatureState& state,
                                const AssemblyReportInfo& info) {
  return writeFileAtomic(file, encodeAssemblyReport(state, info));
}

}  // namespace bm::io
