#include "io/problem.h"

#include <algorithm>

namespace bm::io {

std::string Problem::str() const {
  std::string out = file;
  if (!field.empty()) out += ": " + field;
  out += ": ";
  if (severity == Severity::Warning) out += "warning: ";
  out += message;
  return out;
}

bool hasErrors(const Problems& p) {
  return std::any_of(p.begin(), p.end(),
                     [](const Problem& x) { return x.severity == Problem::Severity::Error; });
}

}  // namespace bm::io
