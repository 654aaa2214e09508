#include <cstdio>

#include "app/cli/commands.h"

namespace bm::app {
// Replaced by the real command in this session's work on issue 2.
int runAnimals(const Words&) {
  std::fputs("beastmaster animals: not built yet\n", stderr);
  return 2;
}
}  // namespace bm::app
