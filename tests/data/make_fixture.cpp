// Writes the fixture_box test animal (tests/data/fixture_box.h) into a folder:
//   make_fixture OUT_DIR        e.g. make_fixture tests/data/animals/fixture_box
// Test-only tool; the committed copy under tests/data/animals/fixture_box is its output.
#include <cstdio>

#include "io/library.h"
#include "tests/data/fixture_box.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fputs("usage: make_fixture OUT_DIR\n", stderr);
    return 2;
  }
  bm::io::WriteResult r = bm::io::writeAnimal(bm::testdata::makeFixtureBox(), argv[1],
                                              R"({"origin": "tests/data/make_fixture.cpp"})");
  if (!r) {
    std::fprintf(stderr, "make_fixture: %s\n", r.error.c_str());
    return 1;
  }
  return 0;
}
