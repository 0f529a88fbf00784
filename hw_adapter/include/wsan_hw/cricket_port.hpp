// wsan_hw/cricket_port.hpp — a command to a Cricket on its serial port with reply matching: sends
// "G XX" or "P XX args" (CR-terminated) and waits for the reply line that echoes the mnemonic ("XX …"),
// passing the readings that arrive meanwhile to the caller. A timeout is an error naming the port.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "wsan_hw/cricket.hpp"
#include "wsan_hw/transport.hpp"

namespace wsan::hw {

inline std::string cricket_command(transport& t, cricket::line_parser& parser, char directive, const std::string& mnemonic,
                                   const std::string& args = "", int timeout_ms = 1500, std::vector<cricket::reading>* readings = nullptr) {
  const std::string line = cricket::command(directive, mnemonic, args);
  if (line.empty()) throw io_error(t.describe() + ": not a Cricket command: " + std::string(1, directive) + " " + mnemonic);
  t.write_all(reinterpret_cast<const std::uint8_t*>(line.data()), line.size(), timeout_ms);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<cricket::reading> scratch;
  std::vector<std::string> replies;
  for (;;) {
    const auto left = timeout_ms - std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0).count();
    if (left <= 0) throw io_error(t.describe() + ": no reply to \"" + line.substr(0, line.size() - 1) + "\" within " + std::to_string(timeout_ms) + " ms");
    std::uint8_t buf[512];
    const std::size_t n = t.read_some(buf, sizeof buf, int(std::min<long long>(left, 50)));
    parser.feed(reinterpret_cast<const char*>(buf), n, readings ? *readings : scratch, &replies);
    for (const auto& r : replies)
      if (r.rfind(mnemonic, 0) == 0) return r.size() > 3 ? r.substr(3) : std::string();
    replies.clear();
  }
}

}  // namespace wsan::hw
