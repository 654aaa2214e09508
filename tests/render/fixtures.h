// Meshes built in code for the render tests (no files): a quad sphere for skin and boxes for bones.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/mesh.h"

namespace bm::test {

// A cube of 6 n x n quad grids pushed onto a sphere; vertices shared along cube edges, quads
// counter-clockwise from outside. n >= 1.
QuadMesh quadSphere(float radius, int n, const glm::vec3& centre = glm::vec3(0));

// A closed axis-aligned box of 12 triangles, counter-clockwise from outside.
TriMesh box(const glm::vec3& min, const glm::vec3& max);

// A single quad in the z = 0 plane from (-h, -h) to (h, h), facing +Z.
QuadMesh flatQuad(float h);

// When BM_RENDER_TEST_OUT names a directory, writes the image there as NAME.png so a person
// can look at what the tests rendered; otherwise does nothing.
void maybeSavePng(const std::string& name, int width, int height, const std::vector<unsigned char>& rgba);

}  // namespace bm::test
