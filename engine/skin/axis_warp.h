// Warps of a part along and across its axis, a polyline (issue 13 item 2, length and thickness
// per part; engine/creature/proportions.h): the bones of a lengthened spine part that are not
// vertebrae (the sternum, the pelvis) ride along its vertebrae's curve, and a thicker part's skin,
// bones and locators widen about its axis alike, so they keep their places relative to each other.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

namespace bm {

// The point of `line` (at least one point) nearest to p.
glm::vec3 closestOnPolyline(const std::vector<glm::vec3>& line, const glm::vec3& p);

// p moved along the axis as if the polyline were scaled by `factor` about its first point: by
// (factor - 1) times the offset of p's nearest polyline point from line[0]. Points nearest to the
// first point stay; those beyond the last ride with it.
glm::vec3 stretchAlongAxis(const std::vector<glm::vec3>& line, float factor, const glm::vec3& p);

// p moved away from (or towards) its nearest polyline point by `factor`: across the axis, since
// the offset to an inner point of a segment is perpendicular to it.
glm::vec3 scaleAcrossAxis(const std::vector<glm::vec3>& line, float factor, const glm::vec3& p);

}  // namespace bm
