// The spine curve of a type B connection (thesis 4.4.1.2): a smooth curve through the vertebrae
// of both parts (the head gives two points, the base of the skull and the snout tip), with arc
// length by table so that positions at a given distance are found without a stepping search.
//
// The curve is a centripetal Catmull-Rom spline through the points (it passes through every
// point, does not overshoot between uneven spacings, and needs no solver). Cost: construction
// O(points x samplesPerSegment); pointAt / tangentAt O(log table size).
#pragma once

#include <vector>

#include <glm/vec3.hpp>

namespace bm {

class SpineCurve {
 public:
  // Needs at least two distinct points; consecutive duplicates are dropped.
  explicit SpineCurve(std::vector<glm::vec3> points, int samplesPerSegment = 24);

  float length() const { return cumulative_.empty() ? 0 : cumulative_.back(); }
  // Arc length at control point i (0 at the first point).
  float lengthAtPoint(size_t i) const;
  // Position and unit tangent at arc length s; beyond either end the curve continues straight.
  // The tangent is continuous in s (interpolated between the samples' tangents).
  glm::vec3 pointAt(float s) const;
  glm::vec3 tangentAt(float s) const;
  size_t pointCount() const { return points_.size(); }

 private:
  glm::vec3 evalSegment(size_t seg, float t) const;  // relative to points_[seg]
  glm::vec3 segmentTangent(size_t seg, float t) const;
  std::vector<glm::vec3> points_;
  std::vector<glm::vec3> samples_;   // dense polyline along the spline
  std::vector<float> cumulative_;    // arc length at each sample
  std::vector<glm::vec3> sampleTangents_;  // unit tangent at each sample
  std::vector<size_t> pointSample_;  // sample index of each control point
};

}  // namespace bm
