#include "engine/creature/evaluate.h"

#include <algorithm>

#include "engine/creature/placement.h"

namespace bm {
namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

bool involves(const PartConnection& c, Slot s) { return c.out == s || c.in == s; }

// The first connection whose result may differ between the cached document and the new one,
// or -1 when even placement must be redone. Returns connections.size() when all are reusable.
int firstDirty(const Document& a, const Document& b) {
  // A snap depends on the partner's placement: any snap change or any change to a snapping part
  // redoes placement altogether (cheap: copies of the assets).
  std::vector<Slot> changed;
  for (Slot s : allSlots()) {
    const PartPlacement* pa = a.find(s);
    const PartPlacement* pb = b.find(s);
    if (!pa && !pb) continue;
    if (!pa || !pb || !(*pa == *pb)) {
      if ((pa && pa->snap) || (pb && pb->snap)) return -1;
      if (!pa || !pb || pa->animal != pb->animal) return -1;
      changed.push_back(s);
    }
  }
  size_t n = std::min(a.connections.size(), b.connections.size());
  size_t first = n;
  for (size_t k = 0; k < n; ++k)
    if (!(a.connections[k] == b.connections[k])) {
      first = k;
      break;
    }
  if (a.connections.size() != b.connections.size()) first = std::min(first, n);
  // A moved part changes every connection from the first that involves it.
  for (Slot s : changed)
    for (size_t k = 0; k < b.connections.size() && k < first; ++k)
      if (involves(b.connections[k], s)) {
        first = k;
        break;
      }
  // Placement itself must be redone when a changed part is used before `first`, which the loop
  // above rules out; parts not involved earlier are re-placed on the cached copy below.
  return static_cast<int>(first);
}

void runConnection(CreatureState& st, const PartConnection& c, const EvaluateOptions& o, SkinStage skin) {
  auto t0 = std::chrono::steady_clock::now();
  ConnectionStats stats;
  stats.connection = c;
  // The out part before this connection: shared, not copied (the bone stage clones on write).
  std::shared_ptr<const PartState> before = st.snapshot(c.out);
  std::shared_ptr<const PartState> inBefore = st.snapshot(c.in);
  connectBones(st, c, o.connect, stats);
  if (skin && before && inBefore) skin(st, c, *before, *inBefore, stats);
  stats.milliseconds = msSince(t0);
  st.connections.push_back(std::move(stats));
}

}  // namespace

void Evaluator::clear() {
  lib_ = nullptr;
  doc_ = Document{};
  after_.clear();
}

Evaluation Evaluator::evaluate(const Library& lib, const Document& doc, const EvaluateOptions& o) {
  auto t0 = std::chrono::steady_clock::now();
  Evaluation ev;
  ev.problems = checkDocument(lib, doc);
  if (!ev.problems.empty()) {
    ev.milliseconds = msSince(t0);
    return ev;
  }
  int start = -1;
  if (lib_ == &lib && !after_.empty()) start = firstDirty(doc_, doc);
  std::shared_ptr<CreatureState> st;
  if (start < 0) {
    st = std::make_shared<CreatureState>();
    placeParts(lib, doc, *st);
    after_.assign(1, st);
    start = 0;
  } else {
    after_.resize(static_cast<size_t>(start) + 1);
    st = std::make_shared<CreatureState>(*after_.back());
    st->connections.resize(static_cast<size_t>(start));
    // Parts whose placement changed but which no connection before `start` touched: place anew.
    for (const PartPlacement& p : doc.parts) {
      const PartPlacement* old = doc_.find(p.slot);
      if (old && *old == p) continue;
      const PartAsset* asset = lib.part(p.animal, p.slot);
      if (asset) st->parts[static_cast<int>(p.slot)] = std::make_shared<PartState>(instantiatePart(*asset, p));
    }
    for (Slot s : allSlots())
      if (!doc.find(s)) st->parts[static_cast<int>(s)].reset();
    if (start == 0) after_[0] = std::make_shared<CreatureState>(*st);
  }
  for (size_t k = static_cast<size_t>(start); k < doc.connections.size(); ++k) {
    runConnection(*st, doc.connections[k], o, skin_);
    after_.push_back(std::make_shared<CreatureState>(*st));
    ++ev.connectionsRun;
  }
  lib_ = &lib;
  doc_ = doc;
  ev.state = st;
  ev.milliseconds = msSince(t0);
  return ev;
}

Evaluation evaluate(const Library& lib, const Document& doc, const EvaluateOptions& o, SkinStage skin) {
  Evaluator e(skin);
  return e.evaluate(lib, doc, o);
}

}  // namespace bm
