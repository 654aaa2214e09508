// The assembly report (docs/formats.md, "Assembly report"): what `beastmaster assemble --report`
// writes. Per connection, in document order: the two parts, the rule types used, every bone a
// rule changed with its length and diameter ratios, vertebrae added and removed, each joint it
// made measured in the final state (engine checkJoints) and the largest gap there, milliseconds
// and notes, and what the skin stage did (ConnectionStats::skin); then totals over the whole
// creature.
//
// Every field of bm::ConnectionStats goes into its connection's object here, in one place
// (connectionJson in report_json.cpp): a stage that adds a field to ConnectionStats adds it
// there and to the format table. Readers ignore fields they do not know, so added fields keep
// version 1. Numbers are rounded to 6 significant digits (milliseconds to 0.001); a non-finite
// number is written as null. Apart from milliseconds the bytes are deterministic.
#pragma once

#include <filesystem>
#include <string>

#include "engine/advice/plausibility.h"
#include "engine/creature/creature_state.h"
#include "io/atomic_file.h"

namespace bm::io {

struct AssemblyReportInfo {
  std::string document;                 // the creature document's path, as given
  double evaluationMilliseconds = 0;    // the whole evaluate() call (placement included)
  const Plausibility* plausibility = nullptr;  // written as "plausibility" when given
};

std::string encodeAssemblyReport(const CreatureState& state, const AssemblyReportInfo& info);

// encodeAssemblyReport, written atomically.
WriteResult writeAssemblyReport(const std::filesystem::path& file, const CreatureState& state,
                                const AssemblyReportInfo& info);

}  // namespace bm::io
