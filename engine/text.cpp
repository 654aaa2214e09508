#include "engine/text.h"

#include <iomanip>
#include <sstream>

namespace bm {

std::string formatG(double v) {
  std::ostringstream o;  // the default float format is %g with precision 6
  o << v;
  return o.str();
}

std::string formatFixed(double v, int decimals) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(decimals) << v;
  return o.str();
}

std::string zeroPadded(int v, int width) {
  std::ostringstream o;
  o << std::setw(width) << std::setfill('0') << v;
  return o.str();
}

std::string formatPoint(double x, double y, double z) {
  return "(" + formatG(x) + ", " + formatG(y) + ", " + formatG(z) + ")";
}

}  // namespace bm
