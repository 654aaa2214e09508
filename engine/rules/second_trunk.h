// The spine junction of a second trunk (issue 13 item 4: a centaur): its chest (Chest#2, a human's)
// stands on the first chest (a horse's) where that chest's neck would leave it, on a socket grown
// from the neck border (engine/skin/trunk_socket.h). Its spine continues the first chest's as a
// neck continues a chest's: type 3, the second chest's thoracics and then the lumbars it brought
// from its own animal's abdomen (the last lumbar meeting the first chest; inserted vertebrae are
// copies of it) running along one spine curve from the first chest's cranial thoracic
// (engine/rules/vertebra_curve.h), its ribs following their vertebra (type 5) and its other bones
// the nearest moved bone; the first chest stays put, as every in part does. The plan is the second
// chest's own connection list for its abdomen, the vertebra entries only, aimed at the first
// chest's thoracics instead of the lumbars. Its neck, head and arms then connect to it by the
// rules that connect an animal's own.
#pragma once

#include "engine/rules/connect_bones.h"

namespace bm {

// Whether `c` is a second trunk's chest connecting to the first chest.
bool isSecondTrunk(const PartConnection& c);

// The bone plan of Chest#2 -> Chest (above); notes say what did not resolve.
BonePlan secondTrunkPlan(const PartState& chest2, const PartState& chest);

}  // namespace bm
