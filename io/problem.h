// A problem found in a file: which file, which field, what was expected. Loaders never throw
// and never print; they return these.
#pragma once

#include <string>
#include <vector>

namespace bm::io {

struct Problem {
  enum class Severity { Error, Warning };
  Severity severity = Severity::Error;
  std::string file;     // path as given
  std::string field;    // e.g. "bones.LtRadius.binding[12]"; empty when about the whole file
  std::string message;  // what is wrong and what was expected

  std::string str() const;  // "file: field: message" (or "file: message")
};

using Problems = std::vector<Problem>;
bool hasErrors(const Problems& p);

}  // namespace bm::io
