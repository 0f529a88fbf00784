// libFuzzer target: lab files (wsan_hw/lab.hpp). Any input may be rejected with lab_error; a crash, a
// sanitizer report, a hang or any other exception is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "wsan_hw/lab.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto L = wsan::hw::parse_lab(text, "<fuzz>");
    (void)L.centre_listener();
  } catch (const wsan::hw::lab_error&) {
  }
  return 0;
}
