// libFuzzer target: specimen.json (io/specimen_io.h). A specimen that parses is written as text
// and parsed again; that text must give the same text once more (reading and writing a specimen
// gives back the same bytes, docs/formats.md).
#include <cstdio>
#include <cstdlib>
#include <string>

#include "io/specimen_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace bm;
  io::SpecimenReadResult r = io::parseSpecimen(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
  if (!r.specimen) return 0;
  const std::string text = io::specimenToJson(*r.specimen);
  io::SpecimenReadResult back = io::parseSpecimen(text, "again.json");
  if (!back.specimen || io::specimenToJson(*back.specimen) != text) {
    std::fprintf(stderr, "bm fuzz: a specimen does not read back to the same text: %s\n",
                 back.problems.empty() ? "different text" : back.problems.front().str().c_str());
    std::abort();
  }
  return 0;
}
