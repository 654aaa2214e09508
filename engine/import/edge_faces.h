#pragma once

// The edges of a face list, each with the faces that use it: what the import's surface checks,
// its quadrangulation and its cuts walk (engine-internal, engine/import only).

#include <cstdint>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace bm::import {

using Edge = std::pair<std::uint32_t, std::uint32_t>;  // (smaller, larger)
inline Edge undirected(std::uint32_t a, std::uint32_t b) { return a < b ? Edge{a, b} : Edge{b, a}; }

struct EdgeFaces {
  std::map<Edge, std::vector<std::uint32_t>> faces;  // undirected edge -> faces using it
  std::set<std::pair<std::uint32_t, std::uint32_t>> directed;
  int misoriented = 0;
};

inline EdgeFaces edgeFaces(const std::vector<std::vector<std::uint32_t>>& faces) {
  EdgeFaces e;
  for (std::uint32_t f = 0; f < faces.size(); ++f)
    for (std::size_t i = 0; i < faces[f].size(); ++i) {
      const std::uint32_t a = faces[f][i], b = faces[f][(i + 1) % faces[f].size()];
      e.faces[undirected(a, b)].push_back(f);
      if (!e.directed.insert({a, b}).second) ++e.misoriented;
    }
  return e;
}

// Faces sharing an edge with each face.
inline std::vector<std::vector<std::uint32_t>> faceNeighbours(std::size_t faceCount, const EdgeFaces& e) {
  std::vector<std::vector<std::uint32_t>> adj(faceCount);
  for (const auto& [edge, fs] : e.faces)
    if (fs.size() == 2) adj[fs[0]].push_back(fs[1]), adj[fs[1]].push_back(fs[0]);
  return adj;
}

}  // namespace bm::import
