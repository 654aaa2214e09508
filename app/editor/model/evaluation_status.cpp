#include "app/editor/model/evaluation_status.h"

#include <cstdio>

namespace bm::app {
namespace {
// Open joints named in the status line before it says "and N more": the line stays one line.
constexpr int kNamedOpenJoints = 2;
}  // namespace

std::string evaluationWarning(const Evaluation& ev) {
  std::string out;
  int open = 0;
  for (const JointCheck& j : ev.joints) {
    if (j.holds) continue;
    if (++open > kNamedOpenJoints) continue;
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s open by %.1f mm", j.name.c_str(), 1000.0 * double(j.now - j.made));
    out += (out.empty() ? "" : "; ") + std::string(buf);
  }
  if (open > kNamedOpenJoints) out += "; and " + std::to_string(open - kNamedOpenJoints) + " more joints open";
  if (ev.state)
    for (const ConnectionStats& c : ev.state->connections)
      for (const std::string& n : c.notes)
        if (n.rfind("warning:", 0) == 0) out += (out.empty() ? "" : "; ") + n.substr(9);
  return out;
}

}  // namespace bm::app
