#include "tests/render/fixtures.h"

#include <cstdlib>
#include <map>

#include <glm/geometric.hpp>
#include <stb_image_write.h>

namespace bm::test {

QuadMesh quadSphere(float radius, int n, const glm::vec3& centre) {
  QuadMesh m;
  std::map<int, std::uint32_t> index;  // integer lattice point on the cube -> vertex
  auto vertex = [&](int x, int y, int z) {
    int key = x + (n + 1) * (y + (n + 1) * z);
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    glm::vec3 p(x, y, z);
    p = p / static_cast<float>(n) * 2.0f - 1.0f;
    m.positions.push_back(centre + glm::normalize(p) * radius);
    std::uint32_t i = static_cast<std::uint32_t>(m.positions.size() - 1);
    index[key] = i;
    return i;
  };
  for (int axis = 0; axis < 3; ++axis) {
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;  // e_b x e_c = e_axis
    for (int side = 0; side < 2; ++side) {
      for (int u = 0; u < n; ++u) {
        for (int v = 0; v < n; ++v) {
          std::uint32_t q[4];
          const int corners[4][2] = {{u, v}, {u + 1, v}, {u + 1, v + 1}, {u, v + 1}};
          for (int k = 0; k < 4; ++k) {
            int p[3];
            p[axis] = side ? n : 0;
            p[b] = corners[k][0];
            p[c] = corners[k][1];
            q[k] = vertex(p[0], p[1], p[2]);
          }
          if (side) m.quads.push_back({q[0], q[1], q[2], q[3]});
          else m.quads.push_back({q[0], q[3], q[2], q[1]});
        }
      }
    }
  }
  return m;
}

TriMesh box(const glm::vec3& lo, const glm::vec3& hi) {
  TriMesh t;
  for (int i = 0; i < 8; ++i)
    t.positions.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
  // Faces as quads (counter-clockwise from outside), split in two.
  const std::uint32_t faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& f : faces) {
    t.triangles.push_back({f[0], f[1], f[2]});
    t.triangles.push_back({f[0], f[2], f[3]});
  }
  return t;
}

QuadMesh flatQuad(float h) {
  QuadMesh m;
  m.positions = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
  m.quads = {{0, 1, 2, 3}};
  return m;
}

void maybeSavePng(const std::string& name, int width, int height, const std::vector<unsigned char>& rgba) {
  const char* dir = std::getenv("BM_RENDER_TEST_OUT");
  if (!dir || !*dir) return;
  std::string path = (std::filesystem::path(dir) / (name + ".png")).string();
  stbi_write_png(path.c_str(), width, height, 4, rgba.data(), width * 4);
}

}  // namespace bm::test
