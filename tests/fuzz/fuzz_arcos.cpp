// libFuzzer target: the Pioneer byte stream (wsan_hw/arcos.hpp): the reader must resynchronise on any
// garbage, and every packet it yields must have a valid checksum and decode without crashing.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "wsan_hw/arcos.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wsan::hw::arcos;
  packet_reader r;
  std::vector<bytes> out;
  r.feed(data, size, out);
  for (const auto& p : out) {
    if (p.empty() || p.size() > max_payload) std::abort();
    (void)decode_command(p);
    (void)parse_sync2(p);
    if (const auto s = parse_sip(p)) {
      odometry od(conversion_for("p3dx"));
      od.update(*s);
    }
    // Re-framing a received payload gives back bytes the reader accepts again.
    packet_reader again;
    std::vector<bytes> back;
    again.feed(frame(p), back);
    if (back.size() != 1 || back[0] != p) std::abort();
  }
  return 0;
}
