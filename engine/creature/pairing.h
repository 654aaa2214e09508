// Which two parts a Connect joins (thesis 4.3): the artist selects two groups of parts that are
// already connected among themselves; only one part of each group actually connects. The out
// part (the one that deforms) comes from the first group, the in part from the second; they must
// be neighbouring slots, both placed, and not already linked to each other in either direction
// (an unlinked connection between them may be made again).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/document.h"

namespace bm {

struct PairingResult {
  std::optional<PartConnection> connection;  // empty: no valid pair, see `message`
  std::string message;    // why nothing was found, or which pair was chosen among several
  int candidates = 0;     // how many valid pairs there were
};

// Among several valid pairs (possible when a group spans more than one border with the other),
// the one where the in part is the out part's proximal neighbour (the anatomical direction a part
// hangs from) wins; ties go to the first in slot order of out, then in. An extra limb's upper arm
// and the chest pair as the arm to the chest whichever group comes first (the only direction
// checkDocument allows). Deterministic, O(|a||b|).
PairingResult findPairing(const Document& doc, const std::vector<Slot>& first,
                          const std::vector<Slot>& second);

// The slots connected to `s` through the document's linked connections (s included), in slot
// order: what clicking a part selects. Unlinked connections (disconnect mode 1) do not join.
std::vector<Slot> connectedGroup(const Document& doc, Slot s);

}  // namespace bm
