// libFuzzer target: the run files read back by `wsan render` / `wsan view` (wsan/present/trace_files.hpp): the
// navigate trace and triplets CSVs, the allocate trace JSON and the holes JSON. The first input byte
// picks the reader. Any input may be rejected with std::runtime_error; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "wsan/present/trace_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    switch (data[0] % 3) {
      case 0: (void)wsan::parse_trajectories(text, "<fuzz>"); break;
      case 1: {
        std::vector<wsan::triplet> t;
        std::vector<wsan::point> stops;
        wsan::parse_triplets(text, "<fuzz>", 40, t, stops);
        break;
      }
      default: (void)wsan::parse_holes(text, "<fuzz>", 40); break;
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
