#include "engine/rules/spine_curve.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace bm {

SpineCurve::SpineCurve(std::vector<glm::vec3> pts, int samplesPerSegment) {
  for (const glm::vec3& p : pts)
    if (points_.empty() || glm::length(p - points_.back()) > 1e-7f) points_.push_back(p);
  if (points_.size() == 1) points_.push_back(points_[0] + glm::vec3(0, 0, 1e-4f));
  if (points_.empty()) points_ = {glm::vec3(0), glm::vec3(0, 0, 1e-4f)};
  samplesPerSegment = std::max(2, samplesPerSegment);
  samples_.push_back(points_[0]);
  cumulative_.push_back(0);
  pointSample_.push_back(0);
  sampleTangents_.push_back(segmentTangent(0, 0.0f));
  for (size_t seg = 0; seg + 1 < points_.size(); ++seg) {
    for (int k = 1; k <= samplesPerSegment; ++k) {
      const float t = float(k) / float(samplesPerSegment);
      glm::vec3 p = points_[seg] + evalSegment(seg, t);
      cumulative_.push_back(cumulative_.back() + glm::length(p - samples_.back()));
      samples_.push_back(p);
      sampleTangents_.push_back(segmentTangent(seg, t));
    }
    pointSample_.push_back(samples_.size() - 1);
  }
}

glm::vec3 SpineCurve::segmentTangent(size_t seg, float t) const {
  // A central difference of the segment's polynomial, in coordinates relative to the segment's
  // start: differences of absolute sample positions lose the direction to rounding on a small
  // animal far from the origin (1e-4 rad on a bird's 4 mm vertebrae).
  constexpr float kStep = 1e-2f;  // in the segment's parameter; the polynomial is smooth there
  const glm::vec3 d = evalSegment(seg, t + kStep) - evalSegment(seg, t - kStep);
  const float l = glm::length(d);
  return l > 0 ? d / l : glm::vec3(0, 0, 1);
}

glm::vec3 SpineCurve::evalSegment(size_t seg, float t) const {
  // Centripetal Catmull-Rom (alpha = 0.5) with mirrored end points, relative to points_[seg].
  const glm::vec3 origin = points_[seg];
  const glm::vec3 p1(0), p2 = points_[seg + 1] - origin;
  const glm::vec3 p0 = seg > 0 ? points_[seg - 1] - origin : p1 + (p1 - p2);
  const glm::vec3 p3 = seg + 2 < points_.size() ? points_[seg + 2] - origin : p2 + (p2 - p1);
  auto knot = [](const glm::vec3& a, const glm::vec3& b) {
    return std::max(1e-6f, std::sqrt(glm::length(b - a)));
  };
  float t0 = 0, t1 = t0 + knot(p0, p1), t2 = t1 + knot(p1, p2), t3 = t2 + knot(p2, p3);
  float u = t1 + (t2 - t1) * t;
  glm::vec3 a1 = p0 * ((t1 - u) / (t1 - t0)) + p1 * ((u - t0) / (t1 - t0));
  glm::vec3 a2 = p1 * ((t2 - u) / (t2 - t1)) + p2 * ((u - t1) / (t2 - t1));
  glm::vec3 a3 = p2 * ((t3 - u) / (t3 - t2)) + p3 * ((u - t2) / (t3 - t2));
  glm::vec3 b1 = a1 * ((t2 - u) / (t2 - t0)) + a2 * ((u - t0) / (t2 - t0));
  glm::vec3 b2 = a2 * ((t3 - u) / (t3 - t1)) + a3 * ((u - t1) / (t3 - t1));
  return b1 * ((t2 - u) / (t2 - t1)) + b2 * ((u - t1) / (t2 - t1));
}

float SpineCurve::lengthAtPoint(size_t i) const {
  if (i >= pointSample_.size()) return length();
  return cumulative_[pointSample_[i]];
}

glm::vec3 SpineCurve::pointAt(float s) const {
  if (s <= 0) return samples_.front() + tangentAt(0) * s;
  if (s >= length()) return samples_.back() + tangentAt(length()) * (s - length());
  size_t i = size_t(std::upper_bound(cumulative_.begin(), cumulative_.end(), s) - cumulative_.begin());
  i = std::clamp<size_t>(i, 1, samples_.size() - 1);
  float span = cumulative_[i] - cumulative_[i - 1];
  float t = span > 0 ? (s - cumulative_[i - 1]) / span : 0;
  return samples_[i - 1] + (samples_[i] - samples_[i - 1]) * t;
}

glm::vec3 SpineCurve::tangentAt(float s) const {
  s = std::clamp(s, 0.0f, length());
  size_t i = size_t(std::upper_bound(cumulative_.begin(), cumulative_.end(), s) - cumulative_.begin());
  i = std::clamp<size_t>(i, 1, samples_.size() - 1);
  const float span = cumulative_[i] - cumulative_[i - 1];
  const float t = span > 0 ? std::clamp((s - cumulative_[i - 1]) / span, 0.0f, 1.0f) : 0.0f;
  const glm::vec3 d = sampleTangents_[i - 1] * (1 - t) + sampleTangents_[i] * t;
  const float l = glm::length(d);
  return l > 0 ? d / l : sampleTangents_[i];
}

}  // namespace bm
