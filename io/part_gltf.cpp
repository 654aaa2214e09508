#include "io/part_gltf.h"

#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>

#include <nlohmann/json.hpp>
#include <glm/common.hpp>
#include <tiny_gltf.h>

#include "io/gltf_mesh.h"

namespace bm::io {
namespace fs = std::filesystem;
namespace {

using nlohmann::json;

struct Ctx {
  std::string file;
  Problems* problems;
  void error(const std::string& field, const std::string& message) const {
    problems->push_back({Problem::Severity::Error, file, field, message});
  }
};

// ---- URIs -------------------------------------------------------------------------------

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// tinygltf percent-decodes URIs before opening them, so the check must see the decoded form.
std::string percentDecoded(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && hexValue(s[i + 1]) >= 0 && hexValue(s[i + 2]) >= 0) {
      out += static_cast<char>(hexValue(s[i + 1]) * 16 + hexValue(s[i + 2]));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

bool hasScheme(const std::string& s) {
  size_t colon = s.find(':');
  if (colon == std::string::npos || colon == 0) return false;
  for (size_t i = 0; i < colon; ++i) {
    char c = s[i];
    bool ok = std::isalpha(static_cast<unsigned char>(c)) ||
              (i > 0 && (std::isdigit(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.'));
    if (!ok) return false;
  }
  return true;
}

// Whether `p` (after resolving symlinks) lies inside the canonical folder `dir`.
bool isInside(const fs::path& p, const fs::path& canonicalDir) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(p, ec);
  if (ec) return false;
  auto d = canonicalDir.begin();
  auto q = c.begin();
  for (; d != canonicalDir.end(); ++d, ++q) {
    if (d->empty()) continue;  // trailing separator
    if (q == c.end() || *q != *d) return false;
  }
  return true;
}

struct FsGuard {
  fs::path canonicalDir;
};

bool guardedExists(const std::string& path, void* user) {
  auto* g = static_cast<FsGuard*>(user);
  std::error_code ec;
  return isInside(path, g->canonicalDir) && fs::is_regular_file(path, ec);
}

std::string guardedExpand(const std::string& path, void*) { return path; }  // no ~ or $VAR expansion

bool guardedRead(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  auto* g = static_cast<FsGuard*>(user);
  if (!isInside(path, g->canonicalDir)) {
    if (err) *err = "refused: outside the animal's folder";
    return false;
  }
  std::error_code ec;
  auto size = fs::file_size(path, ec);
  if (ec || size > kMaxBufferBytes) {
    if (err) *err = ec ? "cannot read" : "file larger than 64 MiB";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  out->resize(static_cast<size_t>(size));
  if (!in || (size > 0 && !in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(size)))) {
    if (err) *err = "cannot read";
    return false;
  }
  return true;
}

bool refuseWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err = "writing is not allowed while reading a part";
  return false;
}

// Parts carry no images; never decode any.
bool ignoreImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                 const unsigned char*, int, void*) {
  return true;
}

// ---- GLB container and a pre-scan of the JSON, before tinygltf allocates anything --------

std::uint32_t le32(const unsigned char* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
         std::uint32_t(p[3]) << 24;
}

// Checks the GLB header and chunk table; on success `jsonText` is the JSON chunk.
bool checkGlbContainer(const std::vector<unsigned char>& b, const Ctx& c, std::string& jsonText) {
  if (b.size() < 20) {
    c.error("", "file is truncated: " + std::to_string(b.size()) +
                    " bytes, a binary glTF needs at least a 12-byte header and a 8-byte chunk header");
    return false;
  }
  if (std::memcmp(b.data(), "glTF", 4) != 0) {
    c.error("", "not a binary glTF file: expected the magic 'glTF' in the first 4 bytes");
    return false;
  }
  std::uint32_t version = le32(&b[4]);
  std::uint32_t length = le32(&b[8]);
  if (version != 2) {
    c.error("header.version", "binary glTF version " + std::to_string(version) + "; expected 2");
    return false;
  }
  if (length != b.size()) {
    c.error("header.length", "file is " + std::string(length > b.size() ? "truncated" : "padded") +
                                 ": header says " + std::to_string(length) + " bytes, file has " +
                                 std::to_string(b.size()));
    return false;
  }
  std::uint64_t jsonLen = le32(&b[12]);
  if (std::memcmp(&b[16], "JSON", 4) != 0) {
    c.error("chunks[0].type", "expected the first chunk to be JSON");
    return false;
  }
  if (20 + jsonLen > b.size()) {
    c.error("chunks[0].length", "JSON chunk of " + std::to_string(jsonLen) + " bytes runs past the end of the file (" +
                                    std::to_string(b.size()) + " bytes): file is truncated");
    return false;
  }
  std::uint64_t at = 20 + jsonLen;
  at = (at + 3) & ~std::uint64_t(3);
  if (at + 8 <= b.size()) {
    std::uint64_t binLen = le32(&b[at]);
    if (std::memcmp(&b[at + 4], "BIN\0", 4) != 0) {
      c.error("chunks[1].type", "expected the second chunk to be BIN");
      return false;
    }
    if (at + 8 + binLen > b.size()) {
      c.error("chunks[1].length", "BIN chunk of " + std::to_string(binLen) +
                                      " bytes runs past the end of the file: file is truncated");
      return false;
    }
  } else if (at < b.size() && at + 8 > b.size()) {
    c.error("chunks[1]", "incomplete chunk header at the end of the file: file is truncated");
    return false;
  }
  jsonText.assign(reinterpret_cast<const char*>(&b[20]), static_cast<size_t>(jsonLen));
  return true;
}

// asset.version "2.x" (glTF 2.0 section 5.2: a reader refuses another major version).
bool checkAssetVersion(const json& j, const Ctx& c) {
  auto asset = j.find("asset");
  if (asset == j.end() || !asset->is_object()) {
    c.error("asset", "missing; a glTF file needs asset.version \"2.0\"");
    return false;
  }
  auto v = asset->find("version");
  if (v == asset->end() || !v->is_string() || v->get<std::string>().rfind("2.", 0) != 0) {
    c.error("asset.version", (v == asset->end() ? std::string("missing") : v->dump()) +
                                 "; expected \"2.0\" (this reader reads glTF 2)");
    return false;
  }
  return true;
}

// The byte offsets, lengths and strides of accessors and buffer views: non-negative integers,
// strides 4..252 in steps of 4 (glTF 2.0 3.6.2.4), checked before tinygltf stores them unsigned.
bool checkByteFields(const json& j, const Ctx& c) {
  bool ok = true;
  auto check = [&](const json& obj, const char* key, const std::string& f, std::int64_t lo, std::int64_t hi,
                   std::int64_t step) {
    auto it = obj.find(key);
    if (it == obj.end()) return;
    bool good = it->is_number_integer() && it->get<std::int64_t>() >= lo && it->get<std::int64_t>() <= hi &&
                it->get<std::int64_t>() % step == 0;
    if (!good) {
      c.error(f + "." + key, it->dump() + "; expected an integer from " + std::to_string(lo) + " to " +
                                 std::to_string(hi) + (step > 1 ? ", a multiple of " + std::to_string(step) : ""));
      ok = false;
    }
  };
  const std::int64_t maxBytes = static_cast<std::int64_t>(kMaxBufferBytes);
  for (const char* arr : {"accessors", "bufferViews"}) {
    auto a = j.find(arr);
    if (a == j.end() || !a->is_array()) continue;
    for (size_t i = 0; i < a->size(); ++i) {
      const json& e = (*a)[i];
      if (!e.is_object()) continue;
      std::string f = std::string(arr) + "[" + std::to_string(i) + "]";
      check(e, "byteOffset", f, 0, maxBytes, 1);
      if (std::string(arr) == "bufferViews") {
        check(e, "byteLength", f, 1, maxBytes, 1);
        check(e, "byteStride", f, 4, 252, 4);
      }
    }
  }
  return ok;
}

// Top-level arrays (nodes, meshes, accessors, buffer views) longer than this are refused: a part
// has a few dozen bones, each a node and a mesh.
constexpr std::size_t kMaxArrayEntries = 100000;

// The array under `key`, null when absent; not an array: an error, `ok` cleared.
const json* arrayOf(const json& j, const char* key, const Ctx& c, bool& ok) {
  auto it = j.find(key);
  if (it == j.end()) return nullptr;
  if (!it->is_array()) {
    c.error(key, "expected an array");
    ok = false;
    return nullptr;
  }
  return &*it;
}

// A `uri` of an entry that escapes the animal's folder: an error naming the field.
bool uriStaysInside(const json& entry, const std::string& field, const fs::path& animalDir, const Ctx& c) {
  auto uri = entry.is_object() ? entry.find("uri") : entry.end();
  if (!entry.is_object() || uri == entry.end() || !uri->is_string()) return true;
  const std::string why = checkUri(uri->get<std::string>(), animalDir);
  if (why.empty()) return true;
  c.error(field + ".uri", why);
  return false;
}

bool checkBuffers(const json& bufs, const fs::path& animalDir, const Ctx& c) {
  bool ok = true;
  for (size_t i = 0; i < bufs.size(); ++i) {
    const json& b = bufs[i];
    const std::string f = "buffers[" + std::to_string(i) + "]";
    if (!b.is_object()) continue;
    auto len = b.find("byteLength");
    if (len != b.end() && len->is_number() && (len->get<double>() > double(kMaxBufferBytes) || len->get<double>() < 0)) {
      c.error(f + ".byteLength", "buffer of " + len->dump() + " bytes; expected at most 64 MiB (" +
                                     std::to_string(kMaxBufferBytes) + ")");
      ok = false;
    }
    ok &= uriStaysInside(b, f, animalDir, c);
  }
  return ok;
}

bool checkAccessorCounts(const json& accs, const Ctx& c) {
  if (accs.size() > kMaxArrayEntries) {
    c.error("accessors", std::to_string(accs.size()) + " accessors; expected at most " + std::to_string(kMaxArrayEntries));
    return false;
  }
  for (size_t i = 0; i < accs.size(); ++i) {
    const json& a = accs[i];
    auto cnt = a.is_object() ? a.find("count") : a.end();
    if (a.is_object() && cnt != a.end() && cnt->is_number() &&
        (cnt->get<double>() > double(kMaxAccessorCount) || cnt->get<double>() < 0)) {
      c.error("accessors[" + std::to_string(i) + "].count",
              "count " + cnt->dump() + " is absurd; expected at most " + std::to_string(kMaxAccessorCount));
      return false;
    }
  }
  return true;
}

// Refuses absurd sizes and escaping URIs by reading the JSON ourselves first.
bool prescan(const std::string& text, const fs::path& animalDir, const Ctx& c) {
  // The JSON parsers stop at a NUL byte as at the end of the input; the glTF JSON is padded
  // with spaces, never NULs.
  if (size_t nul = text.find('\0'); nul != std::string::npos) {
    c.error("", "the glTF JSON has a NUL byte at offset " + std::to_string(nul) + "; expected JSON text (padded with spaces)");
    return false;
  }
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    c.error("", "the glTF JSON is not valid JSON");
    return false;
  }
  bool ok = checkAssetVersion(j, c);
  ok &= checkByteFields(j, c);
  if (const json* bufs = arrayOf(j, "buffers", c, ok)) ok &= checkBuffers(*bufs, animalDir, c);
  if (const json* imgs = arrayOf(j, "images", c, ok))
    for (size_t i = 0; i < imgs->size(); ++i) ok &= uriStaysInside((*imgs)[i], "images[" + std::to_string(i) + "]", animalDir, c);
  if (const json* accs = arrayOf(j, "accessors", c, ok); accs && ok) ok &= checkAccessorCounts(*accs, c);
  for (const char* key : {"nodes", "meshes", "bufferViews"}) {
    if (const json* arr = arrayOf(j, key, c, ok); arr && arr->size() > kMaxArrayEntries) {
      c.error(key, std::to_string(arr->size()) + " entries; expected at most " + std::to_string(kMaxArrayEntries));
      ok = false;
    }
  }
  return ok;
}

// ---- Extracting our part from the model --------------------------------------------------

// Relative slack for POSITION min/max against the data (float rounding by other writers).
constexpr double kBoundsTolerance = 1e-6;

struct AccessorData {
  const unsigned char* base = nullptr;
  size_t stride = 0;
  size_t count = 0;
  int componentType = 0;
};

bool accessorData(const tinygltf::Model& m, int index, int wantType, const std::string& field,
                  const Ctx& c, AccessorData& out) {
  if (index < 0 || index >= static_cast<int>(m.accessors.size())) {
    c.error(field, "accessor " + std::to_string(index) + " does not exist");
    return false;
  }
  const tinygltf::Accessor& a = m.accessors[index];
  std::string af = "accessors[" + std::to_string(index) + "]";
  if (a.sparse.isSparse) {
    c.error(af + ".sparse", "sparse accessors are not supported in parts");
    return false;
  }
  if (a.type != wantType) {
    c.error(af + ".type", std::string("expected ") + (wantType == TINYGLTF_TYPE_VEC3 ? "VEC3" : "SCALAR"));
    return false;
  }
  size_t comp = 0;
  switch (a.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: comp = 4; break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: comp = 2; break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: comp = 1; break;
    default:
      c.error(af + ".componentType", "unsupported component type " + std::to_string(a.componentType));
      return false;
  }
  size_t elem = comp * (wantType == TINYGLTF_TYPE_VEC3 ? 3 : 1);
  if (a.count > kMaxAccessorCount) {
    c.error(af + ".count", "count " + std::to_string(a.count) + " is absurd; expected at most " +
                               std::to_string(kMaxAccessorCount));
    return false;
  }
  if (a.bufferView < 0 || a.bufferView >= static_cast<int>(m.bufferViews.size())) {
    c.error(af + ".bufferView", "buffer view " + std::to_string(a.bufferView) + " does not exist");
    return false;
  }
  const tinygltf::BufferView& v = m.bufferViews[a.bufferView];
  std::string vf = "bufferViews[" + std::to_string(a.bufferView) + "]";
  if (v.buffer < 0 || v.buffer >= static_cast<int>(m.buffers.size())) {
    c.error(vf + ".buffer", "buffer " + std::to_string(v.buffer) + " does not exist");
    return false;
  }
  const tinygltf::Buffer& b = m.buffers[v.buffer];
  if (v.byteOffset > b.data.size() || v.byteLength > b.data.size() - v.byteOffset) {
    c.error(vf + ".byteLength", "view of " + std::to_string(v.byteLength) + " bytes at offset " +
                                    std::to_string(v.byteOffset) + " runs past its buffer's " +
                                    std::to_string(b.data.size()) + " bytes");
    return false;
  }
  size_t stride = v.byteStride ? v.byteStride : elem;
  if (stride < elem) {
    c.error(vf + ".byteStride", "stride " + std::to_string(stride) + " is smaller than an element");
    return false;
  }
  // glTF 2.0 3.6.2.4: every element starts on a multiple of its component size, or floats read
  // from a shifted view are garbage.
  if (a.byteOffset % comp != 0 || (v.byteOffset + a.byteOffset) % comp != 0 || stride % comp != 0) {
    c.error(af + ".byteOffset", "accessor at byte " + std::to_string(a.byteOffset) + " of a view at byte " +
                                    std::to_string(v.byteOffset) + " (stride " + std::to_string(stride) +
                                    ") is not aligned to its " + std::to_string(comp) + "-byte components");
    return false;
  }
  if (a.count > 0) {
    std::uint64_t need = std::uint64_t(a.byteOffset) + std::uint64_t(stride) * (a.count - 1) + elem;
    if (need > v.byteLength) {
      c.error(af + ".count", std::to_string(a.count) + " elements need " + std::to_string(need) +
                                 " bytes; its buffer view has " + std::to_string(v.byteLength));
      return false;
    }
  }
  out.base = b.data.data() + v.byteOffset + a.byteOffset;
  out.stride = stride;
  out.count = a.count;
  out.componentType = a.componentType;
  return true;
}

// POSITION's min and max (required by glTF 2.0 3.7.2.1) are the data's bounds, so a file whose
// floats are not what its writer meant (a shifted view, garbage) is caught.
bool checkBounds(const tinygltf::Accessor& a, const std::string& af, const std::vector<glm::vec3>& data,
                 const Ctx& c) {
  if (data.empty()) return true;
  if (a.minValues.size() != 3 || a.maxValues.size() != 3) {
    c.error(af + (a.minValues.size() != 3 ? ".min" : ".max"), "missing or not 3 numbers; a POSITION accessor must give its bounds");
    return false;
  }
  glm::vec3 lo = data[0], hi = data[0];
  for (const glm::vec3& p : data) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  for (int k = 0; k < 3; ++k) {
    // Bounds written as doubles of the same floats match exactly; allow for writers that round.
    auto near = [](double bound, float actual) {
      return std::fabs(bound - double(actual)) <= kBoundsTolerance * (1.0 + std::fabs(double(actual)));
    };
    const char* axis = k == 0 ? "[0]" : k == 1 ? "[1]" : "[2]";
    if (!near(a.minValues[k], lo[k]) || !near(a.maxValues[k], hi[k])) {
      bool minWrong = !near(a.minValues[k], lo[k]);
      c.error(af + (minWrong ? ".min" : ".max") + axis,
              std::to_string(minWrong ? a.minValues[k] : a.maxValues[k]) + " but the data's " +
                  (minWrong ? "smallest" : "largest") + " is " + std::to_string(minWrong ? lo[k] : hi[k]) +
                  "; expected the exact bounds of the positions");
      return false;
    }
  }
  return true;
}

bool readPositions(const tinygltf::Model& m, const tinygltf::Primitive& p, const std::string& field,
                   const Ctx& c, std::vector<glm::vec3>& out) {
  auto it = p.attributes.find("POSITION");
  if (it == p.attributes.end()) {
    c.error(field + ".attributes.POSITION", "missing; a mesh needs vertex positions");
    return false;
  }
  AccessorData d;
  if (!accessorData(m, it->second, TINYGLTF_TYPE_VEC3, field + ".attributes.POSITION", c, d)) return false;
  if (d.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
    c.error("accessors[" + std::to_string(it->second) + "].componentType", "POSITION must be float");
    return false;
  }
  out.resize(d.count);
  for (size_t i = 0; i < d.count; ++i) {
    float xyz[3];
    std::memcpy(xyz, d.base + i * d.stride, sizeof xyz);
    if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2])) {
      c.error(field + ".POSITION[" + std::to_string(i) + "]", "position is not a finite number");
      return false;
    }
    out[i] = {xyz[0], xyz[1], xyz[2]};
  }
  return checkBounds(m.accessors[it->second], "accessors[" + std::to_string(it->second) + "]", out, c);
}

bool readIndices(const tinygltf::Model& m, const tinygltf::Primitive& p, const std::string& field,
                 const Ctx& c, std::vector<std::uint32_t>& out) {
  if (p.indices < 0) {
    c.error(field + ".indices", "missing; meshes must be indexed");
    return false;
  }
  AccessorData d;
  if (!accessorData(m, p.indices, TINYGLTF_TYPE_SCALAR, field + ".indices", c, d)) return false;
  if (d.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
    c.error("accessors[" + std::to_string(p.indices) + "].componentType", "indices must be unsigned integers");
    return false;
  }
  out.resize(d.count);
  for (size_t i = 0; i < d.count; ++i) {
    const unsigned char* e = d.base + i * d.stride;
    if (d.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
      out[i] = e[0];
    } else if (d.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
      std::uint16_t v;
      std::memcpy(&v, e, 2);
      out[i] = v;
    } else {
      std::memcpy(&out[i], e, 4);
    }
  }
  if (out.size() % 3 != 0) {
    c.error(field + ".indices", std::to_string(out.size()) + " indices; expected a multiple of 3 (triangles)");
    return false;
  }
  return true;
}

// The single triangle primitive of the node's mesh.
const tinygltf::Primitive* onlyPrimitive(const tinygltf::Model& m, const tinygltf::Node& n,
                                         const std::string& field, const Ctx& c, std::string& primField) {
  if (n.mesh < 0 || n.mesh >= static_cast<int>(m.meshes.size())) {
    c.error(field + ".mesh", "node '" + n.name + "' needs a mesh");
    return nullptr;
  }
  const tinygltf::Mesh& mesh = m.meshes[n.mesh];
  primField = "meshes[" + std::to_string(n.mesh) + "].primitives";
  if (mesh.primitives.size() != 1) {
    c.error(primField, "mesh of node '" + n.name + "' has " + std::to_string(mesh.primitives.size()) +
                           " primitives; expected exactly 1");
    return nullptr;
  }
  primField += "[0]";
  const tinygltf::Primitive& p = mesh.primitives[0];
  if (p.mode != -1 && p.mode != TINYGLTF_MODE_TRIANGLES) {
    c.error(primField + ".mode", "mode " + std::to_string(p.mode) + "; expected 4 (TRIANGLES)");
    return nullptr;
  }
  return &p;
}

bool isIdentity(const tinygltf::Node& n, bool allowTranslation) {
  auto allEq = [](const std::vector<double>& v, std::initializer_list<double> want) {
    if (v.empty()) return true;
    if (v.size() != want.size()) return false;
    size_t i = 0;
    for (double w : want)
      if (v[i++] != w) return false;
    return true;
  };
  bool t = allowTranslation || allEq(n.translation, {0, 0, 0});
  return t && allEq(n.rotation, {0, 0, 0, 1}) && allEq(n.scale, {1, 1, 1}) &&
         allEq(n.matrix, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
}

// A part's nodes are one level deep: the root lists every other node once and no other node has
// children, so a child index out of range, a repeated child, the root as its own child and any
// cycle are refused.
bool checkNodeTree(const tinygltf::Model& m, int root, const Ctx& c) {
  bool ok = true;
  const int n = static_cast<int>(m.nodes.size());
  for (int i = 0; i < n; ++i) {
    const std::vector<int>& ch = m.nodes[i].children;
    const std::string f = "nodes[" + std::to_string(i) + "].children";
    if (i != root && !ch.empty()) {
      c.error(f, "node '" + m.nodes[i].name + "' has children; only the root node '" + m.nodes[root].name +
                     "' has any (a part's nodes are one level deep)");
      ok = false;
      continue;
    }
    std::vector<bool> seen(static_cast<size_t>(n), false);
    for (size_t k = 0; k < ch.size(); ++k) {
      const int x = ch[k];
      const std::string cf = f + "[" + std::to_string(k) + "]";
      if (x < 0 || x >= n) {
        c.error(cf, "node " + std::to_string(x) + " does not exist (the file has " + std::to_string(n) + " nodes)");
        ok = false;
      } else if (x == root) {
        c.error(cf, "the root node lists itself as a child; a node tree has no cycles");
        ok = false;
      } else if (seen[static_cast<size_t>(x)]) {
        c.error(cf, "node " + std::to_string(x) + " is listed twice");
        ok = false;
      } else {
        seen[static_cast<size_t>(x)] = true;
      }
    }
  }
  return ok;
}

// The part's root node (named after its slot, identity transform, the only one with children),
// or -1 with the problem recorded.
int findRoot(const tinygltf::Model& m, const std::string& slotStr, const Ctx& c) {
  int root = -1;
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes[i].name == slotStr) {
      if (root >= 0) {
        c.error("nodes[" + std::to_string(i) + "].name", "a second root node '" + slotStr + "'; expected one");
        return -1;
      }
      root = static_cast<int>(i);
    }
  if (root < 0) {
    c.error("nodes", "no root node named '" + slotStr + "' (the part's slot)");
    return -1;
  }
  if (!isIdentity(m.nodes[root], false)) {
    c.error("nodes[" + std::to_string(root) + "]", "the root node must have an identity transform");
    return -1;
  }
  return checkNodeTree(m, root, c) ? root : -1;
}

// The skin node's mesh: quads stored as triangle pairs (a,b,c),(a,c,d) with extras.quads.
bool readSkin(const tinygltf::Model& m, const tinygltf::Node& n, const std::string& nf, const Ctx& c, QuadMesh& skin) {
  std::string pf;
  const tinygltf::Primitive* p = onlyPrimitive(m, n, nf, c, pf);
  std::vector<std::uint32_t> idx;
  if (!p || !readPositions(m, *p, pf, c, skin.positions) || !readIndices(m, *p, pf, c, idx)) return false;
  bool quads = p->extras.IsObject() && p->extras.Has("quads") && p->extras.Get("quads").IsBool() &&
               p->extras.Get("quads").Get<bool>();
  if (!quads) {
    c.error(pf + ".extras.quads", "missing or not true; the skin must be quads stored as triangle pairs");
    return false;
  }
  size_t tris = idx.size() / 3;
  if (tris % 2 != 0) {
    c.error(pf + ".indices", std::to_string(tris) + " triangles; quads need an even number (two per quad)");
    return false;
  }
  skin.quads.reserve(tris / 2);
  for (size_t k = 0; k < tris / 2; ++k) {
    const std::uint32_t* t = &idx[k * 6];
    // Quad (a,b,c,d) is stored as (a,b,c) and (a,c,d).
    if (t[3] != t[0] || t[4] != t[2]) {
      c.error(pf + ".indices", "triangles " + std::to_string(2 * k) + " and " + std::to_string(2 * k + 1) +
                                   " do not form a quad: expected (a,b,c),(a,c,d), found (" + std::to_string(t[0]) +
                                   "," + std::to_string(t[1]) + "," + std::to_string(t[2]) + "),(" +
                                   std::to_string(t[3]) + "," + std::to_string(t[4]) + "," + std::to_string(t[5]) + ")");
      return false;
    }
    skin.quads.push_back({t[0], t[1], t[2], t[5]});
  }
  return true;
}

bool readBoneNode(const tinygltf::Model& m, const tinygltf::Node& n, const std::string& nf, const Ctx& c,
                  const std::string& name, std::vector<Bone>& bones) {
  Bone b;
  b.name = name;
  std::string pf;
  const tinygltf::Primitive* p = onlyPrimitive(m, n, nf, c, pf);
  std::vector<std::uint32_t> idx;
  if (!p || !readPositions(m, *p, pf, c, b.mesh.positions) || !readIndices(m, *p, pf, c, idx)) return false;
  b.mesh.triangles.resize(idx.size() / 3);
  for (size_t k = 0; k < b.mesh.triangles.size(); ++k) b.mesh.triangles[k] = {idx[3 * k], idx[3 * k + 1], idx[3 * k + 2]};
  bones.push_back(std::move(b));
  return true;
}

bool readLocatorNode(const tinygltf::Node& n, const std::string& nf, const Ctx& c, const std::string& name,
                     std::vector<Locator>& locators) {
  Locator l;
  l.name = name;
  if (n.translation.size() == 3)
    l.position = {static_cast<float>(n.translation[0]), static_cast<float>(n.translation[1]),
                  static_cast<float>(n.translation[2])};
  if (!std::isfinite(l.position.x) || !std::isfinite(l.position.y) || !std::isfinite(l.position.z)) {
    c.error(nf + ".translation", "locator position is not finite");
    return false;
  }
  bool ok = true;
  if (n.mesh >= 0) {
    c.error(nf + ".mesh", "locator '" + n.name + "' must not carry a mesh");
    ok = false;
  }
  locators.push_back(std::move(l));
  return ok;
}

bool extractPart(const tinygltf::Model& m, Slot slot, const Ctx& c, PartGeometry& out) {
  const std::string slotStr(slotName(slot));
  const std::string prefix = slotStr + "/";
  const int root = findRoot(m, slotStr, c);
  if (root < 0) return false;
  std::vector<bool> isChild(m.nodes.size(), false);
  for (int ch : m.nodes[root].children)
    if (ch >= 0 && ch < static_cast<int>(m.nodes.size())) isChild[ch] = true;
  const std::string expected = "; expected '" + prefix + "skin', '" + prefix + "bone/<Bone>' or '" + prefix + "locator/...'";
  bool ok = true;
  bool haveSkin = false;
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    if (static_cast<int>(i) == root) continue;
    const tinygltf::Node& n = m.nodes[i];
    std::string nf = "nodes[" + std::to_string(i) + "]";
    if (n.name.compare(0, prefix.size(), prefix) != 0) {
      c.error(nf + ".name", "node '" + n.name + "' is not part of slot " + slotStr + expected);
      ok = false;
      continue;
    }
    if (!isChild[i]) {
      c.error(nf, "node '" + n.name + "' must be a child of the root node '" + slotStr + "'");
      ok = false;
    }
    std::string rest = n.name.substr(prefix.size());
    bool isLocator = rest.compare(0, 8, "locator/") == 0;
    if (!isIdentity(n, isLocator)) {
      c.error(nf, "node '" + n.name + "': " +
                      (isLocator ? "locators carry only a translation" : "transform must be identity (geometry is in the animal's space)"));
      ok = false;
      continue;
    }
    if (rest == "skin") {
      if (haveSkin) c.error(nf + ".name", "a second skin node; expected one");
      ok = !haveSkin && readSkin(m, n, nf, c, out.skin) && ok;
      haveSkin = true;
    } else if (rest.compare(0, 5, "bone/") == 0) {
      ok = readBoneNode(m, n, nf, c, rest.substr(5), out.bones) && ok;
    } else if (isLocator) {
      ok = readLocatorNode(n, nf, c, rest.substr(8), out.locators) && ok;
    } else {
      c.error(nf + ".name", "node '" + n.name + "' is not a skin, bone or locator" + expected);
      ok = false;
    }
  }
  if (!haveSkin) {
    c.error("nodes", "no skin node '" + prefix + "skin'");
    ok = false;
  }
  return ok;
}

// ---- Writing ------------------------------------------------------------------------------


}  // namespace

std::string checkUri(const std::string& uri, const fs::path& animalDir) {
  if (uri.empty()) return "empty URI; expected a file name inside the animal's folder";
  if (uri.compare(0, 5, "data:") == 0) {
    // base64 carries 3 bytes in 4 characters.
    if (uri.size() > kMaxBufferBytes / 3 * 4 + 256)
      return "data: URI of " + std::to_string(uri.size()) + " characters holds more than 64 MiB";
    return {};
  }
  std::string path = percentDecoded(uri);
  if (hasScheme(path)) return "URI '" + uri + "' names another location; expected a file inside the animal's folder";
  if (path[0] == '/' || path[0] == '\\') return "absolute path '" + uri + "'; expected a file inside the animal's folder";
  for (const auto& part : fs::path(path))
    if (part == "..") return "URI '" + uri + "' leaves the animal's folder ('..'); expected a file inside it";
  if (path.find('\\') != std::string::npos) return "URI '" + uri + "' contains a backslash; use '/'";
  std::error_code ec;
  fs::path dir = fs::canonical(animalDir, ec);
  if (ec) return "cannot resolve the animal's folder '" + animalDir.string() + "'";
  fs::path target = dir / path;
  if (!fs::exists(target, ec)) return "file '" + uri + "' not found in the animal's folder";
  if (!isInside(target, dir)) return "URI '" + uri + "' resolves outside the animal's folder (through a symbolic link)";
  return {};
}

bool readPartGeometry(const fs::path& file, const fs::path& animalDir, Slot slot, PartGeometry& out,
                      Problems& problems) {
  Ctx c{file.string(), &problems};
  std::error_code ec;
  std::uintmax_t size = fs::file_size(file, ec);
  if (ec) {
    c.error("", "cannot read the file (" + ec.message() + ")");
    return false;
  }
  if (size > kMaxGltfFileBytes) {
    c.error("", "file is " + std::to_string(size) + " bytes; expected at most " + std::to_string(kMaxGltfFileBytes));
    return false;
  }
  std::vector<unsigned char> bytes(static_cast<size_t>(size));
  std::ifstream in(file, std::ios::binary);
  if (!in || (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size)))) {
    c.error("", "cannot read the file");
    return false;
  }
  bool binary = file.extension() == ".glb";
  std::string jsonText;
  if (binary) {
    if (!checkGlbContainer(bytes, c, jsonText)) return false;
  } else {
    jsonText.assign(bytes.begin(), bytes.end());
  }
  if (!prescan(jsonText, animalDir, c)) return false;

  FsGuard guard;
  guard.canonicalDir = fs::canonical(animalDir, ec);
  if (ec) {
    c.error("", "cannot resolve the animal's folder '" + animalDir.string() + "'");
    return false;
  }
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&guardedExists, &guardedExpand, &guardedRead, &refuseWrite, &guard});
  loader.SetImageLoader(&ignoreImage, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  bool loaded = false;
  try {
    loaded = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(),
                                                  static_cast<unsigned int>(bytes.size()), guard.canonicalDir.string())
                    : loader.LoadASCIIFromString(&model, &err, &warn, jsonText.data(),
                                                 static_cast<unsigned int>(jsonText.size()), guard.canonicalDir.string());
  } catch (const std::exception& e) {
    err = e.what();
  }
  if (!loaded) {
    while (!err.empty() && err.back() == '\n') err.pop_back();
    c.error("", "not a valid glTF file: " + (err.empty() ? std::string("unknown error") : err));
    return false;
  }
  return extractPart(model, slot, c, out);
}

bool encodePartGlb(const PartAsset& part, std::string& bytes, std::string& error) {
  const std::string slotStr(slotName(part.slot));
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "beastmaster";
  m.buffers.emplace_back();
  tinygltf::Node root;
  root.name = slotStr;
  m.nodes.push_back(root);

  tinygltf::Node skin;
  skin.name = slotStr + "/skin";
  skin.mesh = gltf::addTriangleMesh(m, skin.name, part.skin.positions, gltf::quadTriangleIndices(part.skin), true);
  m.nodes.push_back(skin);

  for (const Bone& b : part.bones) {
    tinygltf::Node n;
    n.name = slotStr + "/bone/" + b.name;
    n.mesh = gltf::addTriangleMesh(m, n.name, b.mesh.positions, gltf::triangleIndices(b.mesh), false);
    m.nodes.push_back(n);
  }
  for (const Locator& l : part.locators) {
    tinygltf::Node n;
    n.name = slotStr + "/locator/" + l.name;
    n.translation = {l.position.x, l.position.y, l.position.z};
    m.nodes.push_back(n);
  }
  for (size_t i = 1; i < m.nodes.size(); ++i) m.nodes[0].children.push_back(static_cast<int>(i));
  m.buffers[0].data.resize((m.buffers[0].data.size() + 3) & ~size_t(3), 0);
  if (m.buffers[0].data.size() > kMaxBufferBytes) {
    error = "part is too large: " + std::to_string(m.buffers[0].data.size()) + " bytes of geometry, at most 64 MiB";
    return false;
  }
  tinygltf::Scene scene;
  scene.name = slotStr;
  scene.nodes = {0};
  m.scenes.push_back(scene);
  m.defaultScene = 0;

  if (!gltf::encodeGlb(m, bytes, error)) return false;
  return true;
}

}  // namespace bm::io
