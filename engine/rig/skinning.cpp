// Linear blend skinning (contract in skinning.h).
#include "engine/rig/skinning.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtx/quaternion.hpp>

namespace bm {

glm::mat4 JointPose::matrix() const {
  glm::mat4 m = glm::mat4_cast(rotation);
  m[3] = glm::vec4(translation, 1);
  return m;
}

std::vector<JointPose> restPose(const Rig& rig) {
  std::vector<JointPose> pose(rig.joints.size());
  for (std::size_t j = 0; j < rig.joints.size(); ++j) {
    const RigJoint& r = rig.joints[j];
    const glm::mat4 local = r.parent < 0 ? r.rest : glm::affineInverse(rig.joints[std::size_t(r.parent)].rest) * r.rest;
    pose[j].translation = glm::vec3(local[3]);
    pose[j].rotation = glm::normalize(glm::quat_cast(glm::mat3(local)));
  }
  return pose;
}

std::vector<glm::mat4> globalTransforms(const Rig& rig, const std::vector<JointPose>& local) {
  std::vector<glm::mat4> g(rig.joints.size(), glm::mat4(1.0f));
  for (std::size_t j = 0; j < rig.joints.size() && j < local.size(); ++j) {
    const int p = rig.joints[j].parent;
    g[j] = p < 0 ? local[j].matrix() : g[std::size_t(p)] * local[j].matrix();
  }
  return g;
}

std::vector<glm::mat4> inverseBindMatrices(const Rig& rig) {
  std::vector<glm::mat4> g = globalTransforms(rig, restPose(rig));
  for (glm::mat4& m : g) {
    m = glm::affineInverse(m);
    m[0][3] = m[1][3] = m[2][3] = 0.0f;
    m[3][3] = 1.0f;
  }
  return g;
}

std::vector<glm::vec3> skinPositions(const std::vector<glm::vec3>& rest, const SkinWeights& weights,
                                     const std::vector<glm::mat4>& globals, const std::vector<glm::mat4>& inverseBind) {
  std::vector<glm::vec3> out(rest.size(), glm::vec3(0));
  for (std::size_t v = 0; v < rest.size() && v < weights.vertices.size(); ++v) {
    const VertexWeights& w = weights.vertices[v];
    glm::vec3 p(0);
    for (int k = 0; k < w.count; ++k) {
      const std::size_t j = w.joint[std::size_t(k)];
      p += w.weight[std::size_t(k)] * glm::vec3(globals[j] * (inverseBind[j] * glm::vec4(rest[v], 1)));
    }
    out[v] = p;
  }
  return out;
}

}  // namespace bm
