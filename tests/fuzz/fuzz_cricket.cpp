// libFuzzer target: the Cricket listener stream (wsan_hw/cricket.hpp). It never throws; the counts must
// add up.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "wsan_hw/cricket.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  wsan::hw::cricket::line_parser p(256);
  std::vector<wsan::hw::cricket::reading> out;
  std::vector<std::string> replies;
  p.feed(reinterpret_cast<const char*>(data), size, out, &replies);
  const auto& s = p.statistics();
  if (s.readings != out.size() || s.replies != replies.size() || s.ranged > s.readings) std::abort();
  return 0;
}
