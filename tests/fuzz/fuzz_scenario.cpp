// libFuzzer target: scenario JSON (wsan/core/scenario.hpp). Any input may be rejected with scenario_error (or
// std::invalid_argument from world construction); a crash, a sanitizer report, a hang or any other
// exception is a bug.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "wsan/core/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1 << 16) return 0;  // keep the unit-disk graph build small
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto sc = wsan::parse_scenario(text, "<fuzz>");
    (void)sc.w.num_nodes();
  } catch (const wsan::scenario_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
