#include <cstdio>

#include "app/cli/commands.h"

namespace bm::app {
// Replaced by the real command in this session's work on issue 2.
int runRender(const Words&) {
  std::fputs("beastmaster render: not built yet\n", stderr);
  return 2;
}
}  // namespace bm::app
