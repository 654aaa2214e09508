// Numbers in the messages the engine returns (problems, notes): formatted into strings, never
// printed: what %g, %.Nf and %0Nd give, without a buffer to size.
#pragma once

#include <string>

namespace bm {

std::string formatG(double v);                      // as %g: six significant digits
std::string formatFixed(double v, int decimals);    // as %.Nf
std::string zeroPadded(int v, int width);           // as %0Nd
std::string formatPoint(double x, double y, double z);  // "(x, y, z)", each as %g

}  // namespace bm
