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

}  // namespace

SpecimenReadResult parseSpecimen(const std::string& text, const std::string& file) {
  SpecimenReadResult out;
  Reader r(file, out.problems);
  json root = json::parse(text, nullptr, false);
  if (root.is_discarded() || !root.is_object()) {
    r.error("", "not a JSON object");
    return out;
  }
  std::string format;
  r.text(root, "format", "", format, true);
  if (!format.empty() && format != kFormat) {
    r.error("format", std::string("expected '") + kFormat + "', got '" + format + "'");
    return out;
  }
  int version = 0;
  r.integer(root, "version", "", version, 1, 1000000, true);
  if (version > kVersion) {
    r.error("version", "version " + std::to_string(version) + " is newer than this program understands (" +
                           std::to_string(kVersion) + ")");
    return out;
  }
  builder::Specimen s;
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
  r.integer(root, "ribPairs", "", s.ribPairs, 0, 40, true);
  r.integer(root, "sternalRibs", "", s.sternalRibs, 0, 40, true);

  if (const json* sp = r.object(root, "spine", "spine", true)) {
    const std::string p = "spine.";
    r.integer(*sp, "cervical", p, s.spine.cervical, 1, 30, true);
    r.integer(*sp, "thoracic", p, s.spine.thoracic, 1, 30, true);
    r.integer(*sp, "lumbar", p, s.spine.lumbar, 0, 30, true);
    r.integer(*sp, "sacral", p, s.spine.sacral, 1, 20, true);
    r.integer(*sp, "caudal", p, s.spine.caudal, 0, 60, true);
    r.number(*sp, "neckLength", p, s.spine.neckLength, true, 0.001f, 100);
    r.number(*sp, "thoracicLength", p, s.spine.thoracicLength, true, 0.001f, 100);
    r.number(*sp, "lumbarLength", p, s.spine.lumbarLength, true, 0.0f, 100);
    r.number(*sp, "sacrumLength", p, s.spine.sacrumLength, true, 0.001f, 100);
    r.number(*sp, "tailLength", p, s.spine.tailLength, true, 0.0f, 100);
    r.number(*sp, "centrum", p, s.spine.centrum, true, 0.0001f, 10);
    r.number(*sp, "neckPitch", p, s.spine.neckPitch, false, -90, 120);
    r.number(*sp, "trunkPitch", p, s.spine.trunkPitch, false, -90, 90);
    r.number(*sp, "tailPitch", p, s.spine.tailPitch, false, -120, 90);
    r.number(*sp, "tailCurl", p, s.spine.tailCurl, false, -180, 180);
    r.number(*sp, "neuralSpine", p, s.spine.neuralSpine, false, 0, 20);
    r.number(*sp, "withers", p, s.spine.withers, false, 0, 20);
    r.number(*sp, "pelvisRise", p, s.spine.pelvisRise, false, -10, 10);
    r.number(*sp, "shoulderDrop", p, s.spine.shoulderDrop, false, -10, 10);
    r.number(*sp, "shoulderBack", p, s.spine.shoulderBack, false, -10, 10);
  }
  if (s.ribPairs > s.spine.thoracic) r.error("ribPairs", "expected at most one rib pair per thoracic vertebra");
  if (s.sternalRibs > s.ribPairs) r.error("sternalRibs", "expected at most ribPairs");
  readLimb(r, root, "fore", s.fore, true);
  readLimb(r, root, "hind", s.hind, false);
  if (const json* h = r.object(root, "head", "head", true)) {
    const std::string p = "head.";
    r.number(*h, "length", p, s.head.length, true, 0.001f, 100);
    r.number(*h, "cranium", p, s.head.cranium, true, 0.05f, 0.95f);
    r.number(*h, "craniumWidth", p, s.head.craniumWidth, true, 0.001f, 100);
    r.number(*h, "craniumHeight", p, s.head.craniumHeight, true, 0.001f, 100);
    r.number(*h, "snoutWidth", p, s.head.snoutWidth, true, 0.001f, 100);
    r.number(*h, "snoutHeight", p, s.head.snoutHeight, true, 0.001f, 100);
    r.number(*h, "pitch", p, s.head.pitch, false, -90, 90);
    r.number(*h, "baseAt", p, s.head.baseAt, false, 0, 0.9f);
    r.number(*h, "baseDrop", p, s.head.baseDrop, false, 0, 2);
    r.number(*h, "hook", p, s.head.hook, false, 0, 10);
    r.number(*h, "stop", p, s.head.stop, false, -10, 10);
    r.number(*h, "earLength", p, s.head.earLength, false, 0, 10);
    r.number(*h, "earWidth", p, s.head.earWidth, false, 0, 10);
    r.number(*h, "earPitch", p, s.head.earPitch, false, -180, 180);
    r.number(*h, "earRound", p, s.head.earRound, false, 0, 1);
    r.number(*h, "hornLength", p, s.head.hornLength, false, 0, 10);
    r.number(*h, "nose", p, s.head.nose, false, 0, 10);
    r.number(*h, "zygomatic", p, s.head.zygomatic, false, 0, 100);
    r.number(*h, "jawDepth", p, s.head.jawDepth, false, 0, 100);
    r.number(*h, "mouthCorner", p, s.head.mouthCorner, false, 0, 1);
    r.number(*h, "orbit", p, s.head.orbit, false, 0, 100);
    r.number(*h, "orbitAt", p, s.head.orbitAt, false, 0, 1);
    r.number(*h, "orbitAngle", p, s.head.orbitAngle, false, 0, 180);
    r.number(*h, "brow", p, s.head.brow, false, 0, 10);
    r.number(*h, "nosePad", p, s.head.nosePad, false, 0, 10);
    r.number(*h, "hornCurve", p, s.head.hornCurve, false, 0, 180);
    r.number(*h, "hornBase", p, s.head.hornBase, false, 0, 10);
    r.number(*h, "mane", p, s.head.mane, false, 0, 10);
    r.number(*h, "margin", p, s.head.margin, false, 0, 1);
  }
  if (const json* n = r.object(root, "neckTail", "neckTail", true)) {
    const std::string p = "neckTail.";
    r.number(*n, "neckBase", p, s.neckTail.neckBase, true, 0.001f, 100);
    r.number(*n, "neckTop", p, s.neckTail.neckTop, true, 0.001f, 100);
    r.number(*n, "tailBase", p, s.neckTail.tailBase, true, 0.001f, 100);
    r.number(*n, "tailTip", p, s.neckTail.tailTip, true, 0.001f, 100);
    r.number(*n, "tailFan", p, s.neckTail.tailFan, false, 0, 100);
    r.number(*n, "tailTuft", p, s.neckTail.tailTuft, false, 0, 100);
    r.number(*n, "dewlap", p, s.neckTail.dewlap, false, 0, 100);
  }
  const json* trunk = r.member(root, "trunk", "trunk", true);
  if (trunk) {
    if (!trunk->is_array() || trunk->size() < 2) {
      r.error("trunk", "expected an array of at least 2 girth stations");
    } else {
      for (std::size_t i = 0; i < trunk->size(); ++i) {
        const std::string p = "trunk[" + std::to_string(i) + "].";
        const json& t = (*trunk)[i];
        if (!t.is_object()) {
          r.error(p, "expected an object");
          continue;
        }
        builder::GirthStation g;
        r.number(t, "at", p, g.at, true, 0, 1);
        r.number(t, "width", p, g.width, true, 0.001f, 100);
        r.number(t, "depth", p, g.depth, true, 0.001f, 100);
        r.number(t, "above", p, g.above, true, -100, 100);
        if (!s.trunk.empty() && g.at <= s.trunk.back().at) r.error(p + "at", "expected stations in increasing order");
        s.trunk.push_back(g);
      }
    }
  }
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
  sp["cervical"] = s.spine.cervical;
  sp["thoracic"] = s.spine.thoracic;
  sp["lumbar"] = s.spine.lumbar;
  sp["sacral"] = s.spine.sacral;
  sp["caudal"] = s.spine.caudal;
  sp["neckLength"] = num(s.spine.neckLength);
  sp["thoracicLength"] = num(s.spine.thoracicLength);
  sp["lumbarLength"] = num(s.spine.lumbarLength);
  sp["sacrumLength"] = num(s.spine.sacrumLength);
  sp["tailLength"] = num(s.spine.tailLength);
  sp["centrum"] = num(s.spine.centrum);
  sp["neckPitch"] = num(s.spine.neckPitch);
  sp["trunkPitch"] = num(s.spine.trunkPitch);
  sp["tailPitch"] = num(s.spine.tailPitch);
  sp["tailCurl"] = num(s.spine.tailCurl);
  sp["neuralSpine"] = num(s.spine.neuralSpine);
  sp["withers"] = num(s.spine.withers);
  sp["pelvisRise"] = num(s.spine.pelvisRise);
  sp["shoulderDrop"] = num(s.spine.shoulderDrop);
  sp["shoulderBack"] = num(s.spine.shoulderBack);
  j["spine"] = sp;
  j["fore"] = limbJson(s.fore, true);
  j["hind"] = limbJson(s.hind, false);
  ordered_json h;
  h["length"] = num(s.head.length);
  h["cranium"] = num(s.head.cranium);
  h["craniumWidth"] = num(s.head.craniumWidth);
  h["craniumHeight"] = num(s.head.craniumHeight);
  h["snoutWidth"] = num(s.head.snoutWidth);
  h["snoutHeight"] = num(s.head.snoutHeight);
  h["pitch"] = num(s.head.pitch);
  h["baseAt"] = num(s.head.baseAt);
  h["baseDrop"] = num(s.head.baseDrop);
  h["hook"] = num(s.head.hook);
  h["stop"] = num(s.head.stop);
  h["earLength"] = num(s.head.earLength);
  h["earWidth"] = num(s.head.earWidth);
  h["earPitch"] = num(s.head.earPitch);
  h["earRound"] = num(s.head.earRound);
  h["hornLength"] = num(s.head.hornLength);
  if (s.head.nose > 0) h["nose"] = num(s.head.nose);  // written only where there is one
  if (s.head.hornCurve > 0) h["hornCurve"] = num(s.head.hornCurve);  // these too
  if (s.head.hornBase > 0) h["hornBase"] = num(s.head.hornBase);
  if (s.head.mane > 0) h["mane"] = num(s.head.mane);
  // The face's masses, written where given (0: derived from the skull's sizes).
  for (const auto& [key, value] : {std::pair<const char*, float>{"zygomatic", s.head.zygomatic}, {"jawDepth", s.head.jawDepth},
                                   {"mouthCorner", s.head.mouthCorner}, {"orbit", s.head.orbit}, {"orbitAt", s.head.orbitAt},
                                   {"orbitAngle", s.head.orbitAngle}, {"brow", s.head.brow}, {"nosePad", s.head.nosePad}})
    if (value > 0) h[key] = num(value);
  h["margin"] = num(s.head.margin);
  j["head"] = h;
  ordered_json n;
  n["neckBase"] = num(s.neckTail.neckBase);
  n["neckTop"] = num(s.neckTail.neckTop);
  n["tailBase"] = num(s.neckTail.tailBase);
  n["tailTip"] = num(s.neckTail.tailTip);
  n["tailFan"] = num(s.neckTail.tailFan);
  if (s.neckTail.tailTuft > 0) n["tailTuft"] = num(s.neckTail.tailTuft);
  if (s.neckTail.dewlap > 0) n["dewlap"] = num(s.neckTail.dewlap);
  j["neckTail"] = n;
  ordered_json trunk = ordered_json::array();
  for (const builder::GirthStation& g : s.trunk) {
    ordered_json t;
    t["at"] = num(g.at);
    t["width"] = num(g.width);
    t["depth"] = num(g.depth);
    t["above"] = num(g.above);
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
