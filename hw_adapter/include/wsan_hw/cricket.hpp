// wsan_hw/cricket.hpp — the MIT Cricket v2 listener's serial output and command replies
// (../shared/reference/hardware_protocols.md §1): a line splitter that ends lines at CR or LF, and a
// key-based, tolerant parser of format-3 lines (`VR=…,ID=…,SP=…,DB=…,DR=…,TM=…,TS=…`, any order, any
// subset). Truncated or corrupted lines, command replies and echoes mixed into the stream are told
// apart and counted, never fatal.
#pragma once

#include <cctype>     // std::isxdigit
#include <cstdint>    // std::uint64_t
#include <optional>   // std::optional
#include <string>     // std::string
#include <vector>     // std::vector

namespace wsan::hw::cricket {

/// One listener report of a beacon's RF message; distances only when the ultrasound pulse arrived.
struct reading {
  std::string version;            ///< VR
  std::uint64_t beacon = 0;       ///< ID: the 64-bit unique id (8 hex bytes joined by ':', 1–2 digits each)
  std::string space;              ///< SP (may be empty)
  std::optional<long> distance;   ///< DB, in UN units (cm by default)
  std::optional<long> duration;   ///< DR, µs of corrected time of flight
  std::optional<long> tof;        ///< TM, raw time of flight (µs, unconfirmed)
  std::optional<long> time;       ///< TS, listener time (ms since boot, unconfirmed)
  bool has_range() const { return distance.has_value() || duration.has_value(); }
};

/// What one line was.
enum class line_kind { reading, reply, config, empty, garbage };

struct parse_stats {
  std::size_t lines = 0, readings = 0, ranged = 0, replies = 0, config = 0, garbage = 0, overlong = 0;
};

namespace detail {
inline std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t')) --b;
  return s.substr(a, b - a);
}
inline std::optional<long> integer(const std::string& s) {
  if (s.empty() || s.size() > 12) return std::nullopt;
  long v = 0;
  std::size_t i = s[0] == '-' ? 1 : 0;
  if (i == s.size()) return std::nullopt;
  for (; i < s.size(); ++i) {
    if (s[i] < '0' || s[i] > '9') return std::nullopt;
    v = v * 10 + (s[i] - '0');
  }
  return s[0] == '-' ? -v : v;
}
/// "1:5e:3c:3c:a:0:0:ba" or "01:25:61:61:0b:00:00:42" → 64 bits; nullopt unless exactly 8 hex bytes.
inline std::optional<std::uint64_t> beacon_id(const std::string& s) {
  std::uint64_t v = 0;
  std::size_t bytes = 0, digits = 0;
  unsigned cur = 0;
  for (std::size_t i = 0; i <= s.size(); ++i) {
    if (i == s.size() || s[i] == ':') {
      if (digits == 0 || digits > 2) return std::nullopt;
      v = (v << 8) | cur;
      ++bytes, digits = 0, cur = 0;
      continue;
    }
    const char c = s[i];
    if (!std::isxdigit(static_cast<unsigned char>(c))) return std::nullopt;
    cur = cur * 16 + unsigned(c <= '9' ? c - '0' : (c | 0x20) - 'a' + 10);
    ++digits;
  }
  return bytes == 8 ? std::optional<std::uint64_t>(v) : std::nullopt;
}
}  // namespace detail

/// Parses one line (without its terminator). A reading needs VR and a valid ID; DB/DR/TM/TS are taken
/// when they parse as integers, and ignored (not fatal) when they do not.
inline line_kind parse_line(const std::string& raw, reading& out) {
  const std::string line = detail::trim(raw);
  if (line.empty()) return line_kind::empty;
  if (line.rfind("VR=", 0) != 0) {
    // A command reply echoes the 2-letter mnemonic, then the result ("UL 40000", "PC (32,2,3)").
    if (line.size() >= 2 && std::isupper(static_cast<unsigned char>(line[0])) && std::isupper(static_cast<unsigned char>(line[1])) &&
        (line.size() == 2 || line[2] == ' '))
      return line_kind::reply;
    // The CF block: "Cricket configuration:" and "Key: value" lines.
    if (line.rfind("Cricket configuration", 0) == 0 || (line.find(": ") != std::string::npos && line.find('=') == std::string::npos))
      return line_kind::config;
    return line_kind::garbage;
  }
  reading r;
  bool id_ok = false;
  std::size_t start = 0;
  while (start <= line.size()) {
    std::size_t end = line.find(',', start);
    if (end == std::string::npos) end = line.size();
    const std::string tok = line.substr(start, end - start);
    start = end + 1;
    const std::size_t eq = tok.find('=');
    if (eq == std::string::npos) continue;  // a truncated token ("S", "DB")
    const std::string key = detail::trim(tok.substr(0, eq)), val = detail::trim(tok.substr(eq + 1));
    if (key == "VR") r.version = val;
    else if (key == "ID") { if (auto id = detail::beacon_id(val)) r.beacon = *id, id_ok = true; }
    else if (key == "SP") r.space = val;
    else if (key == "DB") r.distance = detail::integer(val);
    else if (key == "DR") r.duration = detail::integer(val);
    else if (key == "TM") r.tof = detail::integer(val);
    else if (key == "TS") r.time = detail::integer(val);
    if (end == line.size()) break;
  }
  if (!id_ok || r.version.empty()) return line_kind::garbage;
  out = r;
  return line_kind::reading;
}

/// Splits a byte stream into lines at CR or LF (CRLF gives one line and one empty line, dropped) and
/// parses them. Lines longer than `max_line` bytes are cut and counted as garbage (no unbounded buffer).
class line_parser {
public:
  explicit line_parser(std::size_t max_line = 512) : max_(max_line) {}
  /// Feeds bytes; readings go to `out`, replies to `replies` (when given).
  void feed(const char* data, std::size_t n, std::vector<reading>& out, std::vector<std::string>* replies = nullptr) {
    for (std::size_t i = 0; i < n; ++i) {
      const char c = data[i];
      if (c == '\r' || c == '\n') { finish(out, replies); continue; }
      if (buf_.size() >= max_) { overflow_ = true; continue; }
      buf_.push_back(c);
    }
  }
  void feed(const std::string& s, std::vector<reading>& out, std::vector<std::string>* replies = nullptr) { feed(s.data(), s.size(), out, replies); }
  const parse_stats& statistics() const { return st_; }

private:
  void finish(std::vector<reading>& out, std::vector<std::string>* replies) {
    if (overflow_) {
      ++st_.lines, ++st_.overlong, ++st_.garbage;
      buf_.clear(), overflow_ = false;
      return;
    }
    reading r;
    const line_kind k = parse_line(buf_, r);
    if (k != line_kind::empty) ++st_.lines;
    switch (k) {
      case line_kind::reading:
        ++st_.readings;
        st_.ranged += r.has_range();
        out.push_back(std::move(r));
        break;
      case line_kind::reply: ++st_.replies; if (replies) replies->push_back(detail::trim(buf_)); break;
      case line_kind::config: ++st_.config; break;
      case line_kind::garbage: ++st_.garbage; break;
      case line_kind::empty: break;
    }
    buf_.clear();
  }
  std::size_t max_;
  std::string buf_;
  bool overflow_ = false;
  parse_stats st_;
};

/// A host → Cricket command line: "G XX" or "P XX args", terminated by CR.
inline std::string command(char directive, const std::string& mnemonic, const std::string& args = "") {
  if ((directive != 'G' && directive != 'P') || mnemonic.size() != 2) return {};
  return std::string(1, directive) + " " + mnemonic + (args.empty() ? "" : " " + args) + "\r";
}

}  // namespace wsan::hw::cricket
