#include "io/specimen_io.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

namespace bm::io {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;
using builder::BodyPlan;
using builder::Tip;
using builder::LimbGirth;

// A limb's girth fields by their names in specimen.json, proximal to distal.
std::array<std::pair<const char*, float*>, 6> girthFields(LimbGirth& g) {
  return {{{"proximal", &g.proximal},
           {"midUpper", &g.midUpper},
           {"middle", &g.middle},
           {"midLower", &g.midLower},
           {"distal", &g.distal},
           {"midAutopod", &g.midAutopod}}};
}

constexpr const char* kFormat = "beastmaster-specimen";
constexpr int kVersion = 2;  // 2: each limb's girth as named fields; 1 listed them in order

// No measurement (metres, degrees) or direction component comes near this; a larger number is
// garbage, and one past float range would read as infinity (and be written back as null).
constexpr double kMaxSpecimenNumber = 1e9;

// Walks a JSON object, recording a problem for each missing or mistyped field. Optional fields
// keep the struct's default when absent.
class Reader {
 public:
  Reader(const std::string& file, Problems& problems) : file_(file), problems_(problems) {}

  void error(const std::string& field, const std::string& message) {
    problems_.push_back({Problem::Severity::Error, file_, field, message});
  }

  const json* member(const json& obj, const std::string& key, const std::string& path, bool required) {
    auto it = obj.find(key);
    if (it == obj.end()) {
      if (required) error(path, "missing; expected a value");
      return nullptr;
    }
    return &*it;
  }

  void number(const json& obj, const std::string& key, const std::string& prefix, float& out,
              bool required = false, float min = -kMaxSpecimenNumber, float max = kMaxSpecimenNumber) {
    const std::string path = prefix + key;
    const json* v = member(obj, key, path, required);
    if (!v) return;
    if (!v->is_number()) return error(path, "expected a number");
    const double d = v->get<double>();
    if (d < min || d > max) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "expected a number in [%g, %g], got %g", min, max, d);
      return error(path, buf);
    }
    out = static_cast<float>(d);
  }

  void integer(const json& obj, const std::string& key, const std::string& prefix, int& out,
               int min, int max, bool required = false) {
    const std::string path = prefix + key;
    const json* v = member(obj, key, path, required);
    if (!v) return;
    if (!v->is_number_integer()) return error(path, "expected an integer");
    const long long i = v->get<long long>();
    if (i < min || i > max)
      return error(path, "expected an integer in [" + std::to_string(min) + ", " +
                             std::to_string(max) + "], got " + std::to_string(i));
    out = static_cast<int>(i);
  }

  void text(const json& obj, const std::string& key, const std::string& prefix, std::string& out,
            bool required = false) {
    const std::string path = prefix + key;
    const json* v = member(obj, key, path, required);
    if (!v) return;
    if (!v->is_string()) return error(path, "expected a string");
    out = v->get<std::string>();
  }

  void boolean(const json& obj, const std::string& key, const std::string& prefix, bool& out) {
    const std::string path = prefix + key;
    const json* v = member(obj, key, path, false);
    if (!v) return;
    if (!v->is_boolean()) return error(path, "expected true or false");
    out = v->get<bool>();
  }

  void vec3(const json& obj, const std::string& key, const std::string& prefix, glm::vec3& out) {
    const std::string path = prefix + key;
    const json* v = member(obj, key, path, false);
    if (!v) return;
    auto component = [](const json& c) { return c.is_number() && std::fabs(c.get<double>()) <= kMaxSpecimenNumber; };
    if (!v->is_array() || v->size() != 3 || !component((*v)[0]) || !component((*v)[1]) || !component((*v)[2]))
      return error(path, "expected [x, y, z] numbers, each in [-1e+09, 1e+09]");
    glm::vec3 r((*v)[0].get<float>(), (*v)[1].get<float>(), (*v)[2].get<float>());
    if (r.x * r.x + r.y * r.y + r.z * r.z < 1e-12f) return error(path, "expected a non-zero direction");
    out = r;
  }

  void floats(const json& obj, const std::string& key, const std::string& prefix,
              std::vector<float>& out, float min) {
    const std::string path = prefix + key;
    const json* v = member(obj, key, path, false);
    if (!v) return;
    if (!v->is_array()) return error(path, "expected an array of numbers");
    out.clear();
    for (std::size_t i = 0; i < v->size(); ++i) {
      const json& e = (*v)[i];
      if (!e.is_number() || e.get<double>() < min || e.get<double>() > kMaxSpecimenNumber) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "expected a number in [%g, %g]", double(min), kMaxSpecimenNumber);
        error(path + "[" + std::to_string(i) + "]", buf);
        continue;
      }
      out.push_back(e.get<float>());
    }
  }

  const json* object(const json& obj, const std::string& key, const std::string& path, bool required) {
    const json* v = member(obj, key, path, required);
    if (v && !v->is_object()) {
      error(path, "expected an object");
      return nullptr;
    }
    return v;
  }

 private:
  std::string file_;
  Problems& problems_;
};

void readBone(Reader& r, const json& limb, const std::string& key, const std::string& prefix,
              builder::BoneSize& out, bool required) {
  const json* b = r.object(limb, key, prefix + key, required);
  if (!b) return;
  const std::string p = prefix + key + ".";
  r.number(*b, "length", p, out.length, true, 0, 100);
  r.number(*b, "diameter", p, out.diameter, true, 0, 10);
}

void readLimb(Reader& r, const json& obj, const std::string& key, builder::LimbSpec& limb, bool fore) {
  const json* l = r.object(obj, key, key, true);
  if (!l) return;
  const std::string p = key + ".";
  if (fore) readBone(r, *l, "girdle", p, limb.girdle, false);
  readBone(r, *l, "upper", p, limb.upper, true);
  readBone(r, *l, "lower", p, limb.lower, true);
  readBone(r, *l, "second", p, limb.second, false);
  readBone(r, *l, "fused", p, limb.fused, false);
  r.number(*l, "carpal", p, limb.carpal, false, 0, 10);
  std::string tip = "claw";
  r.text(*l, "tip", p, tip);
  if (tip == "claw") limb.tip = Tip::Claw;
  else if (tip == "hoof") limb.tip = Tip::Hoof;
  else if (tip == "nail") limb.tip = Tip::Nail;
  else r.error(p + "tip", "expected claw, hoof or nail, got '" + tip + "'");
  r.boolean(*l, "separateToes", p, limb.separateToes);
  r.boolean(*l, "cloven", p, limb.cloven);
  r.number(*l, "claw", p, limb.claw, false, 0, 10);
  if (fore) r.number(*l, "clavicle", p, limb.clavicle, false, 0, 10);
  else r.number(*l, "patella", p, limb.patella, false, 0, 10);
  r.vec3(*l, "girdleDir", p, limb.girdleDir);
  r.vec3(*l, "girdleAcross", p, limb.girdleAcross);
  r.vec3(*l, "upperDir", p, limb.upperDir);
  r.vec3(*l, "lowerDir", p, limb.lowerDir);
  r.vec3(*l, "metapodialDir", p, limb.metapodialDir);
  r.vec3(*l, "phalanxDir", p, limb.phalanxDir);
  r.number(*l, "lateral", p, limb.lateral, true, 0, 100);
  const json* girth = r.member(*l, "girth", p + "girth", true);
  if (girth && girth->is_array()) {  // version 1: the six diameters in order, proximal to distal
    std::vector<float> g;
    r.floats(*l, "girth", p, g, 0.0001f);
    if (g.size() != 6) {
      r.error(p + "girth", "expected 6 skin diameters (proximal, midUpper, middle, midLower, distal, midAutopod)");
    } else {
      std::size_t k = 0;
      for (const auto& field : girthFields(limb.girth)) *field.second = g[k++];
    }
  } else if (girth && girth->is_object()) {
    for (const auto& [name, field] : girthFields(limb.girth)) r.number(*girth, name, p + "girth.", *field, true, 0.0001f);
  } else if (girth) {
    r.error(p + "girth", "expected an object of skin diameters {proximal, midUpper, middle, midLower, distal, midAutopod}");
  }
  r.number(*l, "chord", p, limb.chord, false, 0, 100);
  r.number(*l, "span", p, limb.span, false, 0, 100);
  if (fore) r.number(*l, "membrane", p, limb.membrane, false, 0, 10);
  if (fore) r.number(*l, "membraneRoot", p, limb.membraneRoot, false, 0, 100);
  const json* digits = r.member(*l, "digits", p + "digits", true);
  if (!digits) return;
  if (!digits->is_array() || digits->empty()) return r.error(p + "digits", "expected a non-empty array of digits");
  for (std::size_t i = 0; i < digits->size(); ++i) {
    const std::string dp = p + "digits[" + std::to_string(i) + "].";
    const json& d = (*digits)[i];
    if (!d.is_object()) {
      r.error(dp, "expected an object");
      continue;
    }
    builder::DigitSpec ds;
    r.integer(d, "digit", dp, ds.digit, 1, 5, true);
    r.number(d, "metapodial", dp, ds.metapodial, false, 0, 10);
    r.number(d, "diameter", dp, ds.diameter, true, 0.0001f, 10);
    r.floats(d, "phalanges", dp, ds.phalanges, 0.0001f);
    r.number(d, "offset", dp, ds.offset, false, -10, 10);
    r.number(d, "yaw", dp, ds.yaw, false, -180, 180);
    r.number(d, "raise", dp, ds.raise, false, 0, 10);
    for (const builder::DigitSpec& other : limb.digits)
      if (other.digit == ds.digit) r.error(dp + "digit", "digit " + std::to_string(ds.digit) + " appears twice");
    limb.digits.push_back(ds);
  }
}

Stance stanceFrom(const std::string& s, bool& ok) {
  ok = true;
  if (s == "plantigrade") return Stance::Plantigrade;
  if (s == "digitigrade") return Stance::Digitigrade;
  if (s == "unguligrade") return Stance::Unguligrade;
  if (s == "sprawling") return Stance::Sprawling;
  if (s == "avian") return Stance::Avian;
  ok = false;
  return Stance::Digitigrade;
}

// Floats written with 6 significant digits: the files stay readable and hand-editable.
ordered_json num(float f) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", static_cast<double>(f));
  return ordered_json(std::stod(buf));
}
ordered_json vec(const glm::vec3& v) { return ordered_json::array({num(v.x), num(v.y), num(v.z)}); }
ordered_json bone(const builder::BoneSize& b) {
  ordered_json j;
  j["length"] = num(b.length);
  j["diameter"] = num(b.diameter);
  return j;
}
const char* tipName(Tip t) {
  switch (t) {
    case Tip::Claw: return "claw";
    case Tip::Hoof: return "hoof";
    case Tip::Nail: return "nail";
  }
  return "claw";
}
const char* planName(BodyPlan p) {
  switch (p) {
    case BodyPlan::Quadruped: return "quadruped";
    case BodyPlan::Biped: return "biped";
    case BodyPlan::Bird: return "bird";
  }
  return "quadruped";
}

ordered_json limbJson(const builder::LimbSpec& l, bool fore) {
  ordered_json j;
  if (fore) j["girdle"] = bone(l.girdle);
  j["upper"] = bone(l.upper);
  j["lower"] = bone(l.lower);
  if (l.second.length > 0) j["second"] = bone(l.second);
  if (l.fused.length > 0) j["fused"] = bone(l.fused);
  j["carpal"] = num(l.carpal);
  j["tip"] = tipName(l.tip);
  if (l.separateToes) j["separateToes"] = true;
  if (l.cloven) j["cloven"] = true;
  if (l.claw > 0) j["claw"] = num(l.claw);
  if (fore && l.clavicle > 0) j["clavicle"] = num(l.clavicle);
  if (!fore && l.patella > 0) j["patella"] = num(l.patella);
  j["girdleDir"] = vec(l.girdleDir);
  j["girdleAcross"] = vec(l.girdleAcross);
  j["upperDir"] = vec(l.upperDir);
  j["lowerDir"] = vec(l.lowerDir);
  j["metapodialDir"] = vec(l.metapodialDir);
  j["phalanxDir"] = vec(l.phalanxDir);
  j["lateral"] = num(l.lateral);
  ordered_json g = ordered_json::object();
  LimbGirth girth = l.girth;
  for (const auto& [name, field] : girthFields(girth)) g[name] = num(*field);
  j["girth"] = g;
  if (l.chord > 0) j["chord"] = num(l.chord);
  if (l.span > 0) j["span"] = num(l.span);
  if (fore && l.membrane > 0) j["membrane"] = num(l.membrane);
  if (fore && l.membraneRoot > 0) j["membraneRoot"] = num(l.membraneRoot);
  ordered_json digits = ordered_json::array();
  for (const builder::DigitSpec& d : l.digits) {
    ordered_json dj;
    dj["digit"] = d.digit;
    dj["metapodial"] = num(d.metapodial);
    dj["diameter"] = num(d.diameter);
    ordered_json ph = ordered_json::array();
    for (float f : d.phalanges) ph.push_back(num(f));
    dj["phalanges"] = ph;
    dj["offset"] = num(d.offset);
    dj["yaw"] = num(d.yaw);
    dj["raise"] = num(d.raise);
    digits.push_back(dj);
  }
  j["digits"] = digits;
  return j;
}

// How a number field of specimen.json is read and written: Required (an error when absent),
// Optional (the struct's default when absent, always written) or Sparse (optional, and written
// only where it is set, > 0, so a file lists just the features its animal has).
enum class Need { Required, Optional, Sparse };

template <class T>
struct Field {
  const char* key;
  float T::*member;
  float min, max;
  Need need;
};

template <class T>
struct IntField {
  const char* key;
  int T::*member;
  int min, max;
};

using builder::HeadSpec;
using builder::NeckTailSpec;
using builder::SpineSpec;
using builder::GirthStation;
constexpr Need kReq = Need::Required, kOpt = Need::Optional, kSparse = Need::Sparse;

// Every table lists its fields in the order the file writes them.
const IntField<SpineSpec> kSpineCounts[] = {
    {"cervical", &SpineSpec::cervical, 1, 30}, {"thoracic", &SpineSpec::thoracic, 1, 30},
    {"lumbar", &SpineSpec::lumbar, 0, 30},     {"sacral", &SpineSpec::sacral, 1, 20},
    {"caudal", &SpineSpec::caudal, 0, 60}};

const Field<SpineSpec> kSpineNumbers[] = {
    {"neckLength", &SpineSpec::neckLength, 0.001f, 100, kReq},
    {"thoracicLength", &SpineSpec::thoracicLength, 0.001f, 100, kReq},
    {"lumbarLength", &SpineSpec::lumbarLength, 0, 100, kReq},
    {"sacrumLength", &SpineSpec::sacrumLength, 0.001f, 100, kReq},
    {"tailLength", &SpineSpec::tailLength, 0, 100, kReq},
    {"centrum", &SpineSpec::centrum, 0.0001f, 10, kReq},
    {"neckPitch", &SpineSpec::neckPitch, -90, 120, kOpt},
    {"trunkPitch", &SpineSpec::trunkPitch, -90, 90, kOpt},
    {"tailPitch", &SpineSpec::tailPitch, -120, 90, kOpt},
    {"tailCurl", &SpineSpec::tailCurl, -180, 180, kOpt},
    {"neuralSpine", &SpineSpec::neuralSpine, 0, 20, kOpt},
    {"withers", &SpineSpec::withers, 0, 20, kOpt},
    {"pelvisRise", &SpineSpec::pelvisRise, -10, 10, kOpt},
    {"shoulderDrop", &SpineSpec::shoulderDrop, -10, 10, kOpt},
    {"shoulderBack", &SpineSpec::shoulderBack, -10, 10, kOpt}};

// The face's masses (zygomatic to nosePad) are Sparse: 0 means derived from the skull's sizes.
const Field<HeadSpec> kHeadFields[] = {
    {"length", &HeadSpec::length, 0.001f, 100, kReq},
    {"cranium", &HeadSpec::cranium, 0.05f, 0.95f, kReq},
    {"craniumWidth", &HeadSpec::craniumWidth, 0.001f, 100, kReq},
    {"craniumHeight", &HeadSpec::craniumHeight, 0.001f, 100, kReq},
    {"snoutWidth", &HeadSpec::snoutWidth, 0.001f, 100, kReq},
    {"snoutHeight", &HeadSpec::snoutHeight, 0.001f, 100, kReq},
    {"pitch", &HeadSpec::pitch, -90, 90, kOpt},
    {"baseAt", &HeadSpec::baseAt, 0, 0.9f, kOpt},
    {"baseDrop", &HeadSpec::baseDrop, 0, 2, kOpt},
    {"hook", &HeadSpec::hook, 0, 10, kOpt},
    {"stop", &HeadSpec::stop, -10, 10, kOpt},
    {"earLength", &HeadSpec::earLength, 0, 10, kOpt},
    {"earWidth", &HeadSpec::earWidth, 0, 10, kOpt},
    {"earPitch", &HeadSpec::earPitch, -180, 180, kOpt},
    {"earRound", &HeadSpec::earRound, 0, 1, kOpt},
    {"hornLength", &HeadSpec::hornLength, 0, 10, kOpt},
    {"nose", &HeadSpec::nose, 0, 10, kSparse},
    {"hornCurve", &HeadSpec::hornCurve, 0, 180, kSparse},
    {"hornBase", &HeadSpec::hornBase, 0, 10, kSparse},
    {"mane", &HeadSpec::mane, 0, 10, kSparse},
    {"zygomatic", &HeadSpec::zygomatic, 0, 100, kSparse},
    {"jawDepth", &HeadSpec::jawDepth, 0, 100, kSparse},
    {"mouthCorner", &HeadSpec::mouthCorner, 0, 1, kSparse},
    {"orbit", &HeadSpec::orbit, 0, 100, kSparse},
    {"orbitAt", &HeadSpec::orbitAt, 0, 1, kSparse},
    {"orbitAngle", &HeadSpec::orbitAngle, 0, 180, kSparse},
    {"brow", &HeadSpec::brow, 0, 10, kSparse},
    {"nosePad", &HeadSpec::nosePad, 0, 10, kSparse},
    {"margin", &HeadSpec::margin, 0, 1, kOpt}};

const Field<NeckTailSpec> kNeckTailFields[] = {
    {"neckBase", &NeckTailSpec::neckBase, 0.001f, 100, kReq},
    {"neckTop", &NeckTailSpec::neckTop, 0.001f, 100, kReq},
    {"tailBase", &NeckTailSpec::tailBase, 0.001f, 100, kReq},
    {"tailTip", &NeckTailSpec::tailTip, 0.001f, 100, kReq},
    {"tailFan", &NeckTailSpec::tailFan, 0, 100, kOpt},
    {"tailTuft", &NeckTailSpec::tailTuft, 0, 100, kSparse},
    {"dewlap", &NeckTailSpec::dewlap, 0, 100, kSparse}};

const Field<GirthStation> kStationFields[] = {
    {"at", &GirthStation::at, 0, 1, kReq},
    {"width", &GirthStation::width, 0.001f, 100, kReq},
    {"depth", &GirthStation::depth, 0.001f, 100, kReq},
    {"above", &GirthStation::above, -100, 100, kReq}};

template <class T, std::size_t N>
void readFields(Reader& r, const json& obj, const std::string& prefix, const Field<T> (&fields)[N], T& out) {
  for (const Field<T>& f : fields) r.number(obj, f.key, prefix, out.*f.member, f.need == Need::Required, f.min, f.max);
}

template <class T, std::size_t N>
void writeFields(ordered_json& j, const Field<T> (&fields)[N], const T& in) {
  for (const Field<T>& f : fields)
    if (f.need != Need::Sparse || in.*f.member > 0) j[f.key] = num(in.*f.member);
}

// The format and version; false (with the problem recorded) when the file is not one to read.
bool readHeader(Reader& r, const json& root) {
  std::string format;
  r.text(root, "format", "", format, true);
  if (!format.empty() && format != kFormat) {
    r.error("format", std::string("expected '") + kFormat + "', got '" + format + "'");
    return false;
  }
  int version = 0;
  r.integer(root, "version", "", version, 1, 1000000, true);
  if (version > kVersion) {
    r.error("version", "version " + std::to_string(version) + " is newer than this program understands (" +
                           std::to_string(kVersion) + ")");
    return false;
  }
  return true;
}

// The id, names, stance, body plan and whether the tail is a part of its own.
void readIdentity(Reader& r, const json& root, builder::Specimen& s) {
  r.text(root, "id", "", s.id, true);
  for (char c : s.id)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-')) {
      r.error("id", "expected [a-z0-9_-]+, got '" + s.id + "'");
      break;
    }
  if (s.id.empty()) r.error("id", "expected a non-empty id");
  r.text(root, "name", "", s.name, true);
  r.text(root, "taxon", "", s.taxon);
  std::string stance;
  r.text(root, "stance", "", stance, true);
  bool ok = true;
  s.stance = stanceFrom(stance, ok);
  if (!ok) r.error("stance", "expected plantigrade, digitigrade, unguligrade, sprawling or avian, got '" + stance + "'");
  std::string plan = "quadruped";
  r.text(root, "plan", "", plan);
  if (plan == "quadruped") s.plan = BodyPlan::Quadruped;
  else if (plan == "biped") s.plan = BodyPlan::Biped;
  else if (plan == "bird") s.plan = BodyPlan::Bird;
  else r.error("plan", "expected quadruped, biped or bird, got '" + plan + "'");
  r.boolean(root, "hasTailPart", "", s.hasTailPart);
}

// The trunk's girth stations, at least two, in increasing order along the trunk.
void readTrunk(Reader& r, const json& root, std::vector<builder::GirthStation>& out) {
  const json* trunk = r.member(root, "trunk", "trunk", true);
  if (!trunk) return;
  if (!trunk->is_array() || trunk->size() < 2) return r.error("trunk", "expected an array of at least 2 girth stations");
  for (std::size_t i = 0; i < trunk->size(); ++i) {
    const std::string p = "trunk[" + std::to_string(i) + "].";
    const json& t = (*trunk)[i];
    if (!t.is_object()) {
      r.error(p, "expected an object");
      continue;
    }
    builder::GirthStation g;
    readFields(r, t, p, kStationFields, g);
    if (!out.empty() && g.at <= out.back().at) r.error(p + "at", "expected stations in increasing order");
    out.push_back(g);
  }
}

}  // namespace

SpecimenReadResult parseSpecimen(const std::string& text, const std::string& file) {
  SpecimenReadResult out;
  Reader r(file, out.problems);
  json root = json::parse(text, nullptr, false);
  if (root.is_discarded() || !root.is_object()) {
    r.error("", "not a JSON object");
    return out;
  }
  if (!readHeader(r, root)) return out;
  builder::Specimen s;
  readIdentity(r, root, s);
  r.integer(root, "ribPairs", "", s.ribPairs, 0, 40, true);
  r.integer(root, "sternalRibs", "", s.sternalRibs, 0, 40, true);
  if (const json* sp = r.object(root, "spine", "spine", true)) {
    for (const IntField<builder::SpineSpec>& f : kSpineCounts)
      r.integer(*sp, f.key, "spine.", s.spine.*f.member, f.min, f.max, true);
    readFields(r, *sp, "spine.", kSpineNumbers, s.spine);
  }
  if (s.ribPairs > s.spine.thoracic) r.error("ribPairs", "expected at most one rib pair per thoracic vertebra");
  if (s.sternalRibs > s.ribPairs) r.error("sternalRibs", "expected at most ribPairs");
  readLimb(r, root, "fore", s.fore, true);
  readLimb(r, root, "hind", s.hind, false);
  if (const json* h = r.object(root, "head", "head", true)) readFields(r, *h, "head.", kHeadFields, s.head);
  if (const json* n = r.object(root, "neckTail", "neckTail", true)) readFields(r, *n, "neckTail.", kNeckTailFields, s.neckTail);
  readTrunk(r, root, s.trunk);
  if (auto it = root.find("measurements"); it != root.end()) {
    if (!it->is_object()) r.error("measurements", "expected an object");
    else s.measurementsJson = it->dump();
  }
  if (!hasErrors(out.problems)) out.specimen = std::move(s);
  return out;
}

SpecimenReadResult readSpecimen(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    SpecimenReadResult out;
    out.problems.push_back({Problem::Severity::Error, file.string(), "", "cannot open the file for reading"});
    return out;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseSpecimen(ss.str(), file.string());
}

std::string specimenToJson(const builder::Specimen& s) {
  ordered_json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["id"] = s.id;
  j["name"] = s.name;
  j["taxon"] = s.taxon;
  j["stance"] = std::string(stanceName(s.stance));
  j["plan"] = planName(s.plan);
  j["hasTailPart"] = s.hasTailPart;
  j["ribPairs"] = s.ribPairs;
  j["sternalRibs"] = s.sternalRibs;
  ordered_json sp;
  for (const IntField<builder::SpineSpec>& f : kSpineCounts) sp[f.key] = s.spine.*f.member;
  writeFields(sp, kSpineNumbers, s.spine);
  j["spine"] = sp;
  j["fore"] = limbJson(s.fore, true);
  j["hind"] = limbJson(s.hind, false);
  ordered_json h, n;
  writeFields(h, kHeadFields, s.head);
  j["head"] = h;
  writeFields(n, kNeckTailFields, s.neckTail);
  j["neckTail"] = n;
  ordered_json trunk = ordered_json::array();
  for (const builder::GirthStation& g : s.trunk) {
    ordered_json t;
    for (const Field<builder::GirthStation>& f : kStationFields) t[f.key] = num(g.*f.member);
    trunk.push_back(t);
  }
  j["trunk"] = trunk;
  if (!s.measurementsJson.empty()) {
    ordered_json m = ordered_json::parse(s.measurementsJson, nullptr, false);
    if (!m.is_discarded()) j["measurements"] = m;
  }
  return j.dump(2) + "\n";
}

WriteResult writeSpecimen(const builder::Specimen& s, const std::filesystem::path& file) {
  return writeFileAtomic(file, specimenToJson(s));
}

}  // namespace bm::io
