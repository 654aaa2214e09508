// Typed access to JSON fields with problems that name the file and the field path. Internal to
// bm_io: included only by the few translation units that read or write our JSON formats.
// Insertion-ordered JSON keeps files in the order they were written, so a write after a read
// reproduces the same bytes.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "io/problem.h"

namespace bm::io::jsonf {

using Json = nlohmann::ordered_json;

// Everything we read is small; a bigger file is a mistake, not a part.
inline constexpr std::uintmax_t kMaxJsonFileBytes = 64u << 20;

struct Reader {
  std::string file;
  Problems* problems;

  void error(const std::string& field, const std::string& message) const {
    problems->push_back({Problem::Severity::Error, file, field, message});
  }
  void warning(const std::string& field, const std::string& message) const {
    problems->push_back({Problem::Severity::Warning, file, field, message});
  }
};

inline std::string join(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}
inline std::string index(const std::string& parent, size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

inline const char* typeName(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned: return "an integer";
    case Json::value_t::number_float: return "a number";
    case Json::value_t::string: return "a string";
    case Json::value_t::array: return "an array";
    case Json::value_t::object: return "an object";
    default: return "something else";
  }
}

// Why `path` cannot be read as a file: missing, a folder, or not a regular file (a FIFO would
// block the reader); empty when it can.
inline std::string unreadableFile(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(st)) return "no such file";
  if (std::filesystem::is_directory(st)) return "is a folder, not a file";
  if (!std::filesystem::is_regular_file(st)) return "is not a regular file (a FIFO, socket or device); not read";
  return {};
}

// Reads and parses a whole file of at most `maxBytes`; false (with a problem naming the file) on
// any failure, including anything after the JSON value but whitespace.
inline bool readFile(const std::filesystem::path& path, Json& out, const Reader& r,
                     std::uintmax_t maxBytes = kMaxJsonFileBytes) {
  if (std::string why = unreadableFile(path); !why.empty()) {
    r.error("", why);
    return false;
  }
  std::error_code ec;
  std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) {
    r.error("", "cannot read the file (" + ec.message() + ")");
    return false;
  }
  if (size > maxBytes) {
    r.error("", "file is " + std::to_string(size) + " bytes; expected at most " + std::to_string(maxBytes) +
                    " for this kind of file");
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  std::string text(static_cast<size_t>(size), '\0');
  if (!in || !in.read(text.data(), static_cast<std::streamsize>(size))) {
    r.error("", "cannot read the file");
    return false;
  }
  // nlohmann's parser stops at a NUL byte as at the end of the input, so "{...}\0garbage" would
  // parse; JSON text has no NUL anywhere.
  if (size_t nul = text.find('\0'); nul != std::string::npos) {
    r.error("", "not valid JSON: a NUL byte at offset " + std::to_string(nul) + " (JSON is text)");
    return false;
  }
  try {
    out = Json::parse(text);
  } catch (const std::exception& e) {
    r.error("", std::string("not valid JSON: ") + e.what());
    return false;
  }
  if (!out.is_object()) {
    r.error("", std::string("expected a JSON object at the top, found ") + typeName(out));
    return false;
  }
  return true;
}

// The member `key` of object `obj` (nullptr when absent; a problem when required).
inline const Json* member(const Json& obj, const char* key, const std::string& parent,
                          const Reader& r, bool required) {
  auto it = obj.find(key);
  if (it == obj.end()) {
    if (required) r.error(join(parent, key), "missing; this field is required");
    return nullptr;
  }
  return &*it;
}

inline bool expectType(const Json& j, Json::value_t want, const char* wantName,
                       const std::string& field, const Reader& r) {
  bool ok = j.type() == want ||
            (want == Json::value_t::number_integer && j.is_number_unsigned());
  if (!ok) r.error(field, std::string("expected ") + wantName + ", found " + typeName(j));
  return ok;
}

inline bool asString(const Json& j, const std::string& field, const Reader& r, std::string& out) {
  if (!j.is_string()) {
    r.error(field, std::string("expected a string, found ") + typeName(j));
    return false;
  }
  out = j.get<std::string>();
  return true;
}

inline bool asBool(const Json& j, const std::string& field, const Reader& r, bool& out) {
  if (!j.is_boolean()) {
    r.error(field, std::string("expected true or false, found ") + typeName(j));
    return false;
  }
  out = j.get<bool>();
  return true;
}

// An integer in [lo, hi].
inline bool asInt(const Json& j, const std::string& field, const Reader& r, std::int64_t lo,
                  std::int64_t hi, std::int64_t& out) {
  if (!j.is_number_integer()) {
    r.error(field, std::string("expected an integer, found ") + typeName(j));
    return false;
  }
  if (j.is_number_unsigned() && j.get<std::uint64_t>() > static_cast<std::uint64_t>(hi)) {
    r.error(field, "value " + j.dump() + " out of range; expected " + std::to_string(lo) + ".." + std::to_string(hi));
    return false;
  }
  std::int64_t v = j.get<std::int64_t>();
  if (v < lo || v > hi) {
    r.error(field, "value " + std::to_string(v) + " out of range; expected " + std::to_string(lo) +
                       ".." + std::to_string(hi));
    return false;
  }
  out = v;
  return true;
}

inline bool asFloat(const Json& j, const std::string& field, const Reader& r, float& out) {
  if (!j.is_number()) {
    r.error(field, std::string("expected a number, found ") + typeName(j));
    return false;
  }
  double d = j.get<double>();
  if (!std::isfinite(d) || std::fabs(d) > 1e30) {
    r.error(field, "expected a finite number");
    return false;
  }
  out = static_cast<float>(d);
  return true;
}

// A float as the shortest decimal that reads back as the same float, so files say 0.021, not
// 0.020999999716877937.
inline Json floatJson(float f) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, f);
  return Json(std::strtod(std::string(buf, res.ptr).c_str(), nullptr));
}

// Checks "format" and "version": a known format, version 1 (newer versions are refused).
// `maxVersion`: the newest version of `format` this build reads; `version` gets the file's.
inline bool checkHeader(const Json& doc, std::string_view format, const Reader& r, int maxVersion = 1,
                        int* version = nullptr) {
  const Json* f = member(doc, "format", "", r, true);
  const Json* v = member(doc, "version", "", r, true);
  bool ok = f && v;
  std::string s;
  if (f && asString(*f, "format", r, s) && s != format) {
    r.error("format", "unknown format '" + s + "'; expected '" + std::string(format) + "'");
    ok = false;
  } else if (f && !f->is_string()) {
    ok = false;
  }
  if (v) {
    if (!v->is_number_integer()) {
      r.error("version", std::string("expected an integer, found ") + typeName(*v));
      ok = false;
    } else if (v->is_number_unsigned() ? v->get<std::uint64_t>() > std::uint64_t(maxVersion)
                                       : v->get<std::int64_t>() > maxVersion) {
      r.error("version", "version " + v->dump() + " is newer than this build understands (" +
                             std::to_string(maxVersion) + ")");
      ok = false;
    } else if (v->get<std::int64_t>() < 1) {
      r.error("version", "version " + v->dump() + " is not valid; expected 1" +
                             (maxVersion > 1 ? " to " + std::to_string(maxVersion) : std::string()));
      ok = false;
    } else if (version) {
      *version = static_cast<int>(v->get<std::int64_t>());
    }
  }
  return ok;
}

// Serialises with two-space indentation, keeping arrays of scalars and small flat objects on
// one line: sidecars are mostly index lists, one number per line would bury their structure.
inline void dumpCompact(const Json& j, int indent, std::string& out) {
  auto flat = [](const Json& x) {
    for (const Json& e : x)
      if (e.is_structured()) return false;
    return true;
  };
  std::string pad(static_cast<size_t>(indent + 2), ' ');
  std::string closePad(static_cast<size_t>(indent), ' ');
  if (j.is_array()) {
    if (j.empty() || flat(j)) {
      out += '[';
      bool first = true;
      for (const Json& e : j) {
        if (!first) out += ", ";
        out += e.dump();
        first = false;
      }
      out += ']';
      return;
    }
    out += "[\n";
    for (size_t i = 0; i < j.size(); ++i) {
      out += pad;
      dumpCompact(j[i], indent + 2, out);
      out += i + 1 < j.size() ? ",\n" : "\n";
    }
    out += closePad + "]";
    return;
  }
  if (j.is_object()) {
    if (j.empty()) {
      out += "{}";
      return;
    }
    // Small objects of scalars and scalar lists read best on one line: { "name": "tip", "vertices": [4, 5] }.
    bool small = j.size() <= 4;
    for (const Json& e : j) small &= !e.is_structured() || (e.is_array() && flat(e));
    if (small) {
      std::string line = "{ ";
      bool first = true;
      for (auto it = j.begin(); it != j.end(); ++it) {
        if (!first) line += ", ";
        std::string value;
        dumpCompact(it.value(), indent + 2, value);
        line += Json(it.key()).dump() + ": " + value;
        first = false;
      }
      line += " }";
      if (line.size() <= 100) {
        out += line;
        return;
      }
    }
    out += "{\n";
    size_t i = 0;
    for (auto it = j.begin(); it != j.end(); ++it, ++i) {
      out += pad + Json(it.key()).dump() + ": ";
      dumpCompact(it.value(), indent + 2, out);
      out += i + 1 < j.size() ? ",\n" : "\n";
    }
    out += closePad + "}";
    return;
  }
  out += j.dump();
}

inline std::string dumpFile(const Json& j) {
  std::string out;
  dumpCompact(j, 0, out);
  out += '\n';
  return out;
}

}  // namespace bm::io::jsonf
