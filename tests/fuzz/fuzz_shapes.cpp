// libFuzzer target: structure-aware inputs for every JSON reader (scenario, lab, holes, trajectories,
// counterexample-style documents). The plain targets cap inputs at 64 KB, which cannot reach the classes
// issue #20 found: nesting 130 000 deep, node counts of 10^9, ids at 2^63 and 2^64, a million repeated
// objects (2^15 here: the timing class is the benchmark), coordinates near 1e155. Here a short input is a recipe that expands into such a document:
//   byte 0: the shape; bytes 1-8: a 64-bit parameter (depth, count, id or repetitions); the rest: a
//   fragment spliced into the document (a value, a node body or raw doubles).
// Every reader must refuse what it cannot use with its own exception type; a crash, a sanitizer report,
// an out-of-memory, a hang or any other exception is a bug. WSAN_MEMORY_LIMIT_MIB keeps the estimates of
// wsan/detail/memory_budget.hpp under the fuzzer's RSS limit.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "wsan/core/scenario.hpp"
#include "wsan/present/trace_files.hpp"
#include "wsan_hw/lab.hpp"

namespace {
std::string number_text(double v) {  // JSON has no nan or inf: those become numbers that overflow
  if (std::isnan(v)) return "1e999";
  if (std::isinf(v)) return v > 0 ? "1e999" : "-1e999";
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string expand(const std::uint8_t* data, std::size_t size) {
  if (size < 9) return std::string(reinterpret_cast<const char*>(data), size);
  const std::uint8_t shape = data[0];
  std::uint64_t k = 0;
  std::memcpy(&k, data + 1, 8);
  const std::string frag(reinterpret_cast<const char*>(data + 9), size - 9);
  const std::string head = R"("width":100,"height":100,"rc":10,"targets":[0],)";
  switch (shape % 8) {
    case 0: {  // nesting: a documentation value k % 2^18 levels deep, arrays or (top bit set) objects
      const std::size_t d = std::size_t(k % (1u << 18));
      std::string s = "{" + head + R"("nodes":[{"id":0,"x":1,"y":1}],"meta":)";
      for (std::size_t i = 0; i < d; ++i) s += (k >> 63) ? "{\"a\":" : "[";
      s += frag.empty() ? "0" : frag;
      s.append(d, (k >> 63) ? '}' : ']');
      return s + "}";
    }
    case 1:  // a node count: any 64-bit value, signed or not
      return R"({"nodes":)" + ((k >> 63) ? std::to_string(std::int64_t(k)) : std::to_string(k)) + R"(,"edges":[[0,1]],"targets":[0]})";
    case 2: {  // repetition: up to 2^15 node objects (the fragment inside each), ids 0..n-1 (more would pass libFuzzer's timeout under ASan)
      const std::size_t n = std::size_t(k % (1u << 15));
      // one node per unit cell of a 1000-wide field and r_c = 1.5: a sparse graph, so the time goes to reading
      std::string s = R"({"width":1000,"height":1000,"rc":1.5,"targets":[0],"nodes":[)";
      for (std::size_t i = 0; i < n; ++i)
        s += (i ? ",{\"id\":" : "{\"id\":") + std::to_string(i) + ",\"x\":" + std::to_string(i % 1000) + ",\"y\":" + std::to_string(i / 1000) +
             (frag.empty() ? "" : "," + frag) + "}";
      return s + "]}";
    }
    case 3:  // ids and node references near the edges of the integer types
      return "{" + head + R"("nodes":[{"id":0,"x":1,"y":1},{"id":)" + std::to_string(k) + R"(,"x":2,"y":2}],"dead":[)" +
             std::to_string(std::int64_t(k)) + "]}";
    case 4: {  // raw doubles for every number of a positioned scenario with an obstacle
      double v[12] = {};
      std::memcpy(v, frag.data(), std::min(frag.size(), sizeof v));
      return R"({"width":)" + number_text(v[0]) + R"(,"height":)" + number_text(v[1]) + R"(,"rc":)" + number_text(v[2]) +
             R"(,"targets":[0],"nodes":[{"id":0,"x":)" + number_text(v[3]) + R"(,"y":)" + number_text(v[4]) + R"(}],"obstacles":[[[)" +
             number_text(v[5]) + "," + number_text(v[6]) + "],[" + number_text(v[7]) + "," + number_text(v[8]) + "],[" + number_text(v[9]) + "," +
             number_text(v[10]) + "]]],\"ugvs\":[{\"id\":\"u\",\"x\":" + number_text(v[11]) + ",\"y\":1}]}";
    }
    case 5: {  // many obstacles (the validation used to be quadratic): k % 4096 copies of one polygon shifted
      const std::size_t n = std::size_t(k % 4096);
      std::string s = "{" + head + R"("nodes":[{"id":0,"x":0.5,"y":0.5}],"obstacles":[)";
      for (std::size_t i = 0; i < n; ++i) {
        const double x = double(i % 64) * (1 + double(frag.size() % 3)), y = 2 + double(i / 64);
        s += std::string(i ? "," : "") + "[[" + number_text(x) + "," + number_text(y) + "],[" + number_text(x + 1) + "," + number_text(y) + "],[" +
             number_text(x + 1) + "," + number_text(y + 1) + "]]";
      }
      return s + "]}";
    }
    case 6: {  // holes and trajectory files with many cycles or points
      const std::size_t n = std::size_t(k % (1u << 16));
      std::string s = R"({"cycles":[)";
      for (std::size_t i = 0; i < n; ++i) s += std::string(i ? "," : "") + "[" + std::to_string(i % 7) + "," + (frag.empty() ? "1" : frag) + "]";
      return s + "]}";
    }
    default: {  // duplicate keys at depth k % 64 under a long path
      std::string s;
      const std::size_t d = std::size_t(k % 64);
      for (std::size_t i = 0; i < d; ++i) s += "{\"p\":[";
      s += "{\"x\":1,\"x\":" + (frag.empty() ? std::string("2") : frag) + "}";
      for (std::size_t i = 0; i < d; ++i) s += "]}";
      return s;
    }
  }
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  setenv("WSAN_MEMORY_LIMIT_MIB", "512", 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;  // the recipes make the size; the fragment need not be large
  const std::string text = expand(data, size);
  try {
    (void)wsan::parse_scenario(text, "<fuzz>");
  } catch (const wsan::scenario_error&) {
  } catch (const std::invalid_argument&) {
  }
  try {
    (void)wsan::hw::parse_lab(text, "<fuzz>");
  } catch (const wsan::hw::lab_error&) {
  }
  try {
    (void)wsan::parse_holes(text, "<fuzz>", 8);
  } catch (const std::runtime_error&) {
  }
  try {
    (void)wsan::parse_trajectories(text, "<fuzz>");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
