// libFuzzer target: the creature document loader (io/document_io.h) on arbitrary bytes.
// Beyond "never crashes": a document with any error comes back empty (docs/formats.md), and a
// document that loads is saved and loaded back unchanged (the writer never writes what the
// reader refuses).
#include <cstdio>
#include <cstdlib>

#include "io/document_io.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace bm;
  const auto file = fuzz::writeInput(fuzz::scratchDir(), "fuzz.beast.json", data, size);
  io::LoadedDocument d = io::loadDocument(file);
  if (io::hasErrors(d.problems)) {
    if (!d.document.parts.empty() || !d.document.connections.empty()) {
      std::fprintf(stderr, "bm fuzz: a document with errors was not left empty\n");
      std::abort();
    }
    return 0;
  }
  const auto again = fuzz::scratchDir() / "again.beast.json";
  if (!io::saveDocument(again, d.document, d.libraryDirs).ok) {
    std::fprintf(stderr, "bm fuzz: a loaded document could not be saved\n");
    std::abort();
  }
  io::LoadedDocument back = io::loadDocument(again);
  if (io::hasErrors(back.problems) || !(back.document == d.document)) {
    std::fprintf(stderr, "bm fuzz: a saved document does not load back unchanged: %s\n",
                 back.problems.empty() ? "different content" : back.problems.front().str().c_str());
    std::abort();
  }
  return 0;
}
