// libFuzzer target: animal.json (io/animal_file.h). An animal file that reads encodes and reads
// back to the same fields.
#include <cstdio>
#include <cstdlib>

#include "io/animal_file.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace bm;
  const auto file = fuzz::writeInput(fuzz::scratchDir(), "animal.json", data, size);
  AnimalInfo info;
  io::Problems problems;
  if (!io::readAnimalFile(file, info, problems)) return 0;
  std::string text, error;
  if (!io::encodeAnimalFile(info, {}, text, error)) {
    std::fprintf(stderr, "bm fuzz: a read animal.json does not encode: %s\n", error.c_str());
    std::abort();
  }
  const auto again = fuzz::writeInput(fuzz::scratchDir(), "again.json",
                                      reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  AnimalInfo back;
  io::Problems backProblems;
  if (!io::readAnimalFile(again, back, backProblems) || back.name != info.name || back.taxon != info.taxon ||
      back.stance != info.stance) {
    std::fprintf(stderr, "bm fuzz: animal.json does not read back unchanged: %s\n",
                 backProblems.empty() ? "different fields" : backProblems.front().str().c_str());
    std::abort();
  }
  return 0;
}
