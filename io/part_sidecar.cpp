#include "io/part_sidecar.h"

#include "io/json_fields.h"

namespace bm::io {
namespace {

using jsonf::Json;
using jsonf::Reader;

bool readIndexArray(const Json& j, const std::string& field, const Reader& r, std::vector<std::uint32_t>& out) {
  if (!jsonf::expectType(j, Json::value_t::array, "an array of indices", field, r)) return false;
  out.reserve(j.size());
  bool ok = true;
  for (size_t i = 0; i < j.size(); ++i) {
    std::int64_t v = 0;
    if (!jsonf::asInt(j[i], jsonf::index(field, i), r, 0, 0xffffffffLL, v)) {
      ok = false;
      continue;
    }
    out.push_back(static_cast<std::uint32_t>(v));
  }
  return ok;
}

bool readBorders(const Json& j, Slot slot, const Reader& r, std::vector<Border>& out) {
  if (!jsonf::expectType(j, Json::value_t::object, "an object: neighbour slot -> vertex indices", "borders", r))
    return false;
  bool ok = true;
  for (auto it = j.begin(); it != j.end(); ++it) {
    std::string field = jsonf::join("borders", it.key());
    auto s = slotFromName(it.key());
    if (!s) {
      r.error(field, "'" + it.key() + "' is not a slot name; expected one of the neighbours of " +
                         std::string(slotName(slot)));
      ok = false;
      continue;
    }
    Border b;
    b.neighbour = *s;
    ok &= readIndexArray(it.value(), field, r, b.loop);
    out.push_back(std::move(b));
  }
  return ok;
}

bool readConnections(const Json& j, const Reader& r, std::vector<ConnectionList>& out) {
  if (!jsonf::expectType(j, Json::value_t::object, "an object: in slot -> entries", "connections", r)) return false;
  bool ok = true;
  for (auto it = j.begin(); it != j.end(); ++it) {
    std::string field = jsonf::join("connections", it.key());
    auto s = slotFromName(it.key());
    if (!s) {
      r.error(field, "'" + it.key() + "' is not a slot name; expected a neighbour slot");
      ok = false;
      continue;
    }
    if (!jsonf::expectType(it.value(), Json::value_t::array, "an array of {out, in} entries", field, r)) {
      ok = false;
      continue;
    }
    ConnectionList list;
    list.in = *s;
    for (size_t i = 0; i < it.value().size(); ++i) {
      const Json& e = it.value()[i];
      std::string ef = jsonf::index(field, i);
      if (!jsonf::expectType(e, Json::value_t::object, "an object {out, in}", ef, r)) {
        ok = false;
        continue;
      }
      BoneConnection c;
      const Json* o = jsonf::member(e, "out", ef, r, true);
      const Json* in = jsonf::member(e, "in", ef, r, true);
      bool eok = o && in;
      if (o) eok &= jsonf::asString(*o, ef + ".out", r, c.out);
      if (in) eok &= jsonf::asString(*in, ef + ".in", r, c.in);
      if (eok) list.entries.push_back(std::move(c));
      ok &= eok;
    }
    out.push_back(std::move(list));
  }
  return ok;
}

bool readTarget(const Json& j, const std::string& field, const Reader& r, BoneTarget& t) {
  if (!jsonf::expectType(j, Json::value_t::object, "an object {type, chain, template, joint}", field, r)) return false;
  bool ok = true;
  if (const Json* type = jsonf::member(j, "type", field, r, true)) {
    std::int64_t v = 0;
    if (jsonf::asInt(*type, field + ".type", r, 1, 9, v))
      t.type = *connectionTypeFromNumber(static_cast<int>(v));
    else
      ok = false;
  } else {
    ok = false;
  }
  if (const Json* chain = jsonf::member(j, "chain", field, r, false)) {
    std::string s;
    if (!jsonf::asString(*chain, field + ".chain", r, s)) {
      ok = false;
    } else if (s == "proximalToDistal") {
      t.chain = ChainDirection::ProximalToDistal;
    } else if (s == "distalToProximal") {
      t.chain = ChainDirection::DistalToProximal;
    } else {
      r.error(field + ".chain", "'" + s + "'; expected 'proximalToDistal' or 'distalToProximal'");
      ok = false;
    }
  }
  if (const Json* tb = jsonf::member(j, "template", field, r, false))
    ok &= jsonf::asString(*tb, field + ".template", r, t.templateBone);
  if (const Json* jn = jsonf::member(j, "joint", field, r, false))
    ok &= jsonf::asString(*jn, field + ".joint", r, t.joint);
  return ok;
}

bool readBone(const Json& j, const std::string& field, const Reader& r, Bone& b) {
  if (!jsonf::expectType(j, Json::value_t::object, "an object {joints, binding, jointDiameters, targets}", field, r))
    return false;
  bool ok = true;
  if (const Json* joints = jsonf::member(j, "joints", field, r, true)) {
    std::string jf = field + ".joints";
    if (!jsonf::expectType(*joints, Json::value_t::array, "an array of {name, vertices}", jf, r)) {
      ok = false;
    } else if (joints->size() > 255) {
      r.error(jf, std::to_string(joints->size()) + " joints; expected at most 255");
      ok = false;
    } else {
      for (size_t i = 0; i < joints->size(); ++i) {
        const Json& e = (*joints)[i];
        std::string ef = jsonf::index(jf, i);
        if (!jsonf::expectType(e, Json::value_t::object, "an object {name, vertices}", ef, r)) {
          ok = false;
          continue;
        }
        Joint jt;
        const Json* name = jsonf::member(e, "name", ef, r, true);
        const Json* verts = jsonf::member(e, "vertices", ef, r, true);
        bool jok = name && verts;
        if (name) jok &= jsonf::asString(*name, ef + ".name", r, jt.name);
        if (verts) jok &= readIndexArray(*verts, ef + ".vertices", r, jt.vertices);
        if (jok) b.joints.push_back(std::move(jt));
        ok &= jok;
      }
    }
  } else {
    ok = false;
  }
  if (const Json* binding = jsonf::member(j, "binding", field, r, true)) {
    std::string bf = field + ".binding";
    if (!jsonf::expectType(*binding, Json::value_t::array, "an array of joint indices", bf, r)) {
      ok = false;
    } else {
      b.binding.reserve(binding->size());
      for (size_t i = 0; i < binding->size(); ++i) {
        std::int64_t v = 0;
        if (jsonf::asInt((*binding)[i], jsonf::index(bf, i), r, 0, 254, v))
          b.binding.push_back(static_cast<std::uint8_t>(v));
        else
          ok = false;
      }
    }
  } else {
    ok = false;
  }
  if (const Json* d = jsonf::member(j, "jointDiameters", field, r, false)) {
    std::string df = field + ".jointDiameters";
    if (!jsonf::expectType(*d, Json::value_t::object, "an object: joint name -> metres", df, r)) {
      ok = false;
    } else {
      for (auto it = d->begin(); it != d->end(); ++it) {
        JointDiameter jd;
        jd.joint = it.key();
        if (jsonf::asFloat(it.value(), jsonf::join(df, it.key()), r, jd.diameter))
          b.jointDiameters.push_back(jd);
        else
          ok = false;
      }
    }
  }
  if (const Json* t = jsonf::member(j, "targets", field, r, false)) {
    std::string tf = field + ".targets";
    if (!jsonf::expectType(*t, Json::value_t::object, "an object: target bone -> {type, chain}", tf, r)) {
      ok = false;
    } else {
      for (auto it = t->begin(); it != t->end(); ++it) {
        BoneTarget bt;
        bt.bone = it.key();
        if (readTarget(it.value(), jsonf::join(tf, it.key()), r, bt))
          b.targets.push_back(std::move(bt));
        else
          ok = false;
      }
    }
  }
  return ok;
}

}  // namespace

bool readPartSidecar(const std::filesystem::path& file, Slot slot, PartSidecar& out, Problems& problems) {
  Reader r{file.string(), &problems};
  Json doc;
  if (!jsonf::readFile(file, doc, r)) return false;
  int version = 0;
  if (!jsonf::checkHeader(doc, "beastmaster-part", r, kPartSidecarVersion, &version)) return false;
  if (version < kPartSidecarVersion) {
    // Version 1 parts have the border counts before issue 12 (12 at every limb joint, 16 at
    // the neck, 24 at the chest's rear, 8 at the tail): refused, rebuilt instead (a transition
    // band would join them to today's parts, but at every seam and at the old resolution).
    r.error("version", "version " + std::to_string(version) +
                           " has the old border vertex counts (docs/formats.md); rebuild the animal "
                           "(beastmaster build-animals) or make the part again");
    return false;
  }
  bool ok = true;
  if (const Json* s = jsonf::member(doc, "slot", "", r, true)) {
    std::string name;
    if (!jsonf::asString(*s, "slot", r, name)) {
      ok = false;
    } else if (name != slotName(slot)) {
      r.error("slot", "'" + name + "' does not match the file name; expected '" + std::string(slotName(slot)) + "'");
      ok = false;
    }
  } else {
    ok = false;
  }
  if (const Json* b = jsonf::member(doc, "borders", "", r, true))
    ok &= readBorders(*b, slot, r, out.borders);
  else
    ok = false;
  if (const Json* c = jsonf::member(doc, "connections", "", r, false)) ok &= readConnections(*c, r, out.connections);
  if (const Json* bones = jsonf::member(doc, "bones", "", r, true)) {
    if (!jsonf::expectType(*bones, Json::value_t::object, "an object: bone name -> attributes", "bones", r)) {
      ok = false;
    } else {
      for (auto it = bones->begin(); it != bones->end(); ++it) {
        Bone b;
        b.name = it.key();
        ok &= readBone(it.value(), jsonf::join("bones", it.key()), r, b);
        out.bones.push_back(std::move(b));
      }
    }
  } else {
    ok = false;
  }
  return ok;
}

std::string encodePartSidecar(const PartAsset& part) {
  Json doc = Json::object();
  doc["format"] = "beastmaster-part";
  doc["version"] = kPartSidecarVersion;
  doc["slot"] = std::string(slotName(part.slot));
  Json borders = Json::object();
  for (const Border& b : part.borders) borders[std::string(slotName(b.neighbour))] = b.loop;
  doc["borders"] = borders;
  Json conns = Json::object();
  for (const ConnectionList& l : part.connections) {
    Json entries = Json::array();
    for (const BoneConnection& c : l.entries) entries.push_back(Json{{"out", c.out}, {"in", c.in}});
    conns[std::string(slotName(l.in))] = entries;
  }
  doc["connections"] = conns;
  Json bones = Json::object();
  for (const Bone& b : part.bones) {
    Json jb = Json::object();
    Json joints = Json::array();
    for (const Joint& j : b.joints) joints.push_back(Json{{"name", j.name}, {"vertices", j.vertices}});
    jb["joints"] = joints;
    Json binding = Json::array();
    for (std::uint8_t v : b.binding) binding.push_back(static_cast<int>(v));
    jb["binding"] = binding;
    Json diam = Json::object();
    for (const JointDiameter& d : b.jointDiameters) diam[d.joint] = jsonf::floatJson(d.diameter);
    jb["jointDiameters"] = diam;
    Json targets = Json::object();
    for (const BoneTarget& t : b.targets) {
      Json jt = Json::object();
      jt["type"] = static_cast<int>(t.type);
      jt["chain"] = t.chain == ChainDirection::ProximalToDistal ? "proximalToDistal" : "distalToProximal";
      if (!t.templateBone.empty()) jt["template"] = t.templateBone;
      if (!t.joint.empty()) jt["joint"] = t.joint;
      targets[t.bone] = jt;
    }
    jb["targets"] = targets;
    bones[b.name] = jb;
  }
  doc["bones"] = bones;
  return jsonf::dumpFile(doc);
}

}  // namespace bm::io
