#pragma once

#include "engine/import/skinned_model.h"

namespace bm::import {

// The surface as quads: unchanged when it is all quads; a triangulated quad mesh (what glTF
// exporters write) paired back into its quads; else one Catmull-Clark step (every n-gon becomes
// n quads), the influences of a new vertex the mean of the vertices it comes from.
SkinnedModel quadrangulated(const SkinnedModel& model, bool* subdivided = nullptr);

}  // namespace bm::import
