// The "fixture_box" test animal: all 17 parts as boxes and tubes of quads with the border
// counts of docs/formats.md, a few bones per part named by convention, joints, binding,
// locators and connection lists; every Rt part is the exact mirror of its Lt part.
// Test-only (tests/data/make_fixture.cpp writes it; tests build variants of it).
#pragma once

#include "engine/part.h"

namespace bm::testdata {

Animal makeFixtureBox();

// The exact mirror of a Lt part as the Rt part (or back): mesh.h `mirrored` geometry, the same
// vertex indices, bone and locator names with Lt/Rt swapped.
PartAsset mirrorPart(const PartAsset& p);

}  // namespace bm::testdata
