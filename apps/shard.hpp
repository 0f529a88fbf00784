// Shards of a campaign (`wsan prove --shard I/N`, `wsan report --shard I/N`): the spec and its parser,
// shared by the commands that split their work (docs/cluster.md).
#pragma once
#include <cstdint>
#include <string>

#include "commands.hpp"

namespace wsan::cli {

struct shard_spec {
  std::uint64_t index = 0, count = 1;
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/// "I/N" with 0 <= I < N <= 10⁶; anything else is a usage error naming the text.
inline shard_spec parse_shard(const std::string& s) {
  const std::string what = "--shard: expected I/N with 0 <= I < N <= 1000000, got \"" + s.substr(0, 100) + "\"";
  const auto slash = s.find('/');
  auto number = [&](const std::string& t) -> std::uint64_t {
    if (t.empty() || t.size() > 7 || t.find_first_not_of("0123456789") != std::string::npos) throw usage_error(what);
    return std::stoull(t);
  };
  if (slash == std::string::npos) throw usage_error(what);
  const shard_spec r{number(s.substr(0, slash)), number(s.substr(slash + 1))};
  if (r.count < 1 || r.count > 1'000'000 || r.index >= r.count) throw usage_error(what);
  return r;
}

}  // namespace wsan::cli
