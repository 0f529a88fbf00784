// wsan/present/trace_files.hpp — the run files the command line writes, read back (for `wsan render`, `wsan view`
// and user scripts): `wsan navigate --trace` (CSV step,x,y), `wsan allocate --trace` (JSON ugvs[].path),
// `wsan navigate --triplets` (CSV) and `wsan holes --out` (JSON cycles). Every error is a
// std::runtime_error naming the file, the line and the field; nothing else is thrown (fuzzed:
// tests/fuzz/fuzz_trace.cpp).
#pragma once

#include <cmath>      // std::isfinite, std::floor
#include <cstdlib>    // std::strtod
#include <sstream>    // std::istringstream, std::ostringstream, std::stringstream
#include <stdexcept>  // std::runtime_error
#include <string>     // std::string
#include <vector>     // std::vector

#include <nlohmann/json.hpp>

#include "wsan/core/geometry.hpp"
#include "wsan/core/topology.hpp"     // node_id
#include "wsan/navigation/ugv_control.hpp"  // triplet
#include "wsan/detail/input_file.hpp"
#include "wsan/detail/strict_json.hpp"

namespace wsan {

/// The whole of a user-named input file (regular file or pipe, at most detail::max_input_bytes).
inline std::string read_text_file(const std::string& path) { return detail::read_input_file<std::runtime_error>(path); }

namespace detail {
inline std::vector<std::string> split_fields(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, sep)) out.push_back(cell);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

inline double number_at(const std::string& s, const std::string& where) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) throw std::runtime_error(where + ": expected a finite number, got \"" + s + "\"");
  return v;
}

/// Calls row(where, cells) for every non-empty data line of a CSV whose header starts with `header`;
/// `where` is "path:line". Throws naming the line when the header is wrong or a row has not `fields` cells.
template <class Row>
void csv_rows(const std::string& text, const std::string& path, const std::string& header, const std::string& what, std::size_t fields, Row&& row) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  if (line.rfind(header, 0) != 0) throw std::runtime_error(path + ":1: expected the header \"" + header + "...\" of " + what);
  for (std::size_t k = 2; std::getline(in, line); ++k) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto c = split_fields(line, ',');
    const std::string where = path + ":" + std::to_string(k);
    if (c.size() != fields) throw std::runtime_error(where + ": expected " + std::to_string(fields) + " fields, got " + std::to_string(c.size()));
    row(where, c);
  }
}
}  // namespace detail

/// `wsan navigate --trace` (step,x,y) or `wsan allocate --trace` (JSON, one path per UGV), as text.
inline std::vector<std::vector<point>> parse_trajectories(const std::string& text, const std::string& path) {
  std::vector<std::vector<point>> out;
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '{') {
    const nlohmann::json j = detail::parse_strict_json<std::runtime_error>(text, path);
    try {
      for (const auto& u : j.at("ugvs")) {
        std::vector<point> p;
        for (const auto& q : u.at("path")) p.emplace_back(q.at(0).get<double>(), q.at(1).get<double>());
        out.push_back(std::move(p));
      }
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(path + ": expected an allocate trace (ugvs[].path[[x, y]]): " + e.what());
    }
    return out;
  }
  out.emplace_back();
  detail::csv_rows(text, path, "step,x,y", "a navigate trace", 3, [&](const std::string& where, const std::vector<std::string>& c) {
    out.back().emplace_back(detail::number_at(c[1], where + ": x"), detail::number_at(c[2], where + ": y"));
  });
  return out;
}

/// `wsan navigate --triplets` (phase,A,B,C,level_A,level_B,level_C,stop_x,stop_y), as text; node ids
/// must be < n.
inline void parse_triplets(const std::string& text, const std::string& path, std::size_t n, std::vector<triplet>& out, std::vector<point>& stops) {
  detail::csv_rows(text, path, "phase,A,B,C", "a navigate triplets file", 9, [&](const std::string& where, const std::vector<std::string>& c) {
    auto id = [&](const std::string& s, const char* col) {
      if (s == "none") return no_node;
      const double v = detail::number_at(s, where + ": " + col);
      if (v < 0 || v >= double(n) || v != std::floor(v)) throw std::runtime_error(where + ": " + col + ": node " + s + " is not in the scenario");
      return node_id(v);
    };
    out.push_back({id(c[1], "A"), id(c[2], "B"), id(c[3], "C")});
    if (!c[7].empty()) stops.emplace_back(detail::number_at(c[7], where + ": stop_x"), detail::number_at(c[8], where + ": stop_y"));
  });
}

/// `wsan holes --out` (cycles of node ids < n), as text.
inline std::vector<std::vector<node_id>> parse_holes(const std::string& text, const std::string& path, std::size_t n) {
  const nlohmann::json j = detail::parse_strict_json<std::runtime_error>(text, path);
  try {
    std::vector<std::vector<node_id>> out;
    if (!j.is_object() || !j.contains("cycles") || !j["cycles"].is_array())
      throw std::runtime_error(path + ": expected an object with \"cycles\": [[node ids], ...] (the output of wsan holes --out)");
    for (const auto& c : j["cycles"]) {
      if (!c.is_array()) throw std::runtime_error(path + ": cycles: expected an array of node ids, got " + detail::json_excerpt(c));
      out.emplace_back();
      for (const auto& v : c) {
        if (!v.is_number_integer()) throw std::runtime_error(path + ": cycles: expected integer node ids, got " + detail::json_excerpt(v));
        const auto id = v.get<std::int64_t>();
        if (id < 0 || std::uint64_t(id) >= n) throw std::runtime_error(path + ": cycles: node " + std::to_string(id) + " is not in the scenario");
        out.back().push_back(node_id(id));
      }
    }
    return out;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": expected the output of wsan holes --out (cycles): " + e.what());
  }
}

}  // namespace wsan
