// Resource and memory-safety limits on hostile input (issue #20, "Memory safety"): graphs whose
// neighbour lists would overflow 32-bit offsets are refused, coverage grids are sized before any
// conversion, and JSON nested deeper than detail::max_json_depth is refused before it is parsed.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdint>
#include <fstream>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include "wsan/holes/coverage.hpp"
#include "wsan/detail/input_file.hpp"
#include "wsan/detail/json_depth.hpp"
#include "wsan/detail/memory_budget.hpp"
#include "wsan/detail/strict_json.hpp"
#include "wsan/core/obstacles.hpp"
#include "wsan/core/scenario.hpp"
#include "wsan/core/topology.hpp"
#include "wsan/present/trace_files.hpp"
#include "wsan/core/world.hpp"

using namespace wsan;

TEST(InputLimits, NeighbourListOffsetsRefuseToWrap) {
  // Degrees whose sum passes 2^32 - 1: refused with a message, where the old code wrapped and wrote past
  // the end of the adjacency array (65 537 nodes at one point: a heap overflow under ASan).
  std::vector<std::uint32_t> off(3, 0);
  off[1] = std::numeric_limits<std::uint32_t>::max(), off[2] = 1;
  try {
    detail::degrees_to_offsets(off, "unit_disk_graph");
    FAIL() << "wrapped";
  } catch (const std::length_error& e) {
    EXPECT_NE(std::string(e.what()).find("more than 4 294 967 295 neighbour-list entries"), std::string::npos) << e.what();
  }
  std::vector<std::uint32_t> fine{0, 3, 4, 0};
  detail::degrees_to_offsets(fine, "x");
  EXPECT_EQ(fine, (std::vector<std::uint32_t>{0, 3, 7, 7}));
}

TEST(InputLimitsSlow, SixtyFiveThousandNodesAtOnePointAreRefusedNotOverflowed) {
  // The issue's reproducer (`wsan deploy --nodes 66000 --width 1 --height 1 --rc 10`): 65 537 nodes that
  // all hear each other need 65 537 · 65 536 > 2^32 entries.
  const std::vector<point> pts(65'537, point(0.5, 0.5));
  EXPECT_THROW((void)unit_disk_graph(pts, 10.0), std::length_error);
}

TEST(InputLimits, CoverageGridsAreSizedBeforeAnyConversion) {
  world w = make_world({point(0, 0), point(1, 0), point(0, 1)}, rectangle{0, 0, 1, 1}, 1.2);
  // --step 1e-18: about 10^37 cells; the old code converted that double to size_t (undefined).
  try {
    (void)coverage_ground_truth(w, 1e-18);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("exceeds the limit"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)coverage_ground_truth(w, std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW((void)coverage_ground_truth(w, -1), std::invalid_argument);
  w.rs = 1e-300;  // "rs": 1e-300 with --allow-small-rs: the default step is rs / 20
  EXPECT_THROW((void)coverage_ground_truth(w), std::invalid_argument);
  w.rs = 0.7;
  EXPECT_NO_THROW((void)coverage_ground_truth(w));
}

namespace {
std::string nested(std::size_t depth, const std::string& inner = "1") { return std::string(depth, '[') + inner + std::string(depth, ']'); }
}  // namespace

TEST(InputLimits, DeepJsonIsRefusedBeforeItIsParsed) {
  EXPECT_EQ(detail::json_depth_exceeded(nested(detail::max_json_depth)), std::string::npos);
  EXPECT_EQ(detail::json_depth_exceeded(nested(detail::max_json_depth + 1)), detail::max_json_depth);
  // Brackets inside strings do not count, escaped quotes do not end a string.
  EXPECT_EQ(detail::json_depth_exceeded("[\"" + std::string(1000, '[') + "\\\"" + std::string(1000, '{') + "\"]"), std::string::npos);
  // The issue's three routes, at ~130 000 levels: a scenario's documentation key, an id value, a holes file.
  const std::string deep = nested(130'000);
  for (const std::string& text : {"{\"meta\": " + deep + "}", "{\"nodes\": [{\"id\": " + deep + "}]}"}) {
    try {
      (void)parse_scenario(text, "deep.json");
      FAIL() << "accepted";
    } catch (const scenario_error& e) {
      EXPECT_NE(std::string(e.what()).find("deep.json: JSON nested deeper than 256 levels"), std::string::npos) << e.what();
    }
  }
  try {
    (void)parse_holes("{\"cycles\": " + deep + "}", "holes.json", 10);
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("holes.json: JSON nested deeper"), std::string::npos) << e.what();
  }
}

// ---- Files: the atomic writer in a shared directory ---------------------------------------------------

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "wsan/detail/atomic_file.hpp"

TEST(AtomicFile, NeverFollowsAPlantedSymlinkAndReplacesALinkAtTheFinalName) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("wsan_atomic_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path victim = dir / "victim.txt";
  { std::ofstream(victim) << "precious\n"; }
  auto read = [](const fs::path& p) { std::ifstream in(p); std::stringstream s; s << in.rdbuf(); return s.str(); };
  // The issue's attack: the old temporary name "<out>.tmp.<pid>" planted as a link to the victim.
  const fs::path out = dir / "x.csv";
  fs::create_symlink(victim, dir / ("x.csv.tmp." + std::to_string(::getpid())));
  detail::write_file_atomically(out.string(), [](std::ostream& o) { o << "result\n"; });
  EXPECT_EQ(read(victim), "precious\n");
  EXPECT_EQ(read(out), "result\n");
  // A link at the final name is replaced by the file, not written through.
  const fs::path linked = dir / "y.csv";
  fs::create_symlink(victim, linked);
  detail::write_file_atomically(linked.string(), [](std::ostream& o) { o << "other\n"; });
  EXPECT_FALSE(fs::is_symlink(linked));
  EXPECT_EQ(read(linked), "other\n");
  EXPECT_EQ(read(victim), "precious\n");
  // A failed write leaves neither the file nor a temporary.
  EXPECT_THROW(detail::write_file_atomically((dir / "z.csv").string(), [](std::ostream&) { throw std::runtime_error("boom"); }), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "z.csv"));
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename().string().find("z.csv.tmp."), std::string::npos) << e.path();
  // Permissions as an ordinary create (0666 less the umask), not mkstemp's 0600.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  EXPECT_EQ(static_cast<mode_t>(fs::status(out).permissions()) & 0777, 0666 & ~mask);
  fs::remove_all(dir);
}

// ---- issue #20, items 4, 5, 7, 13, 15: the strict JSON reader, input files, memory estimates, obstacles

TEST(StrictJson, DuplicateKeysAreRefusedWithTheirPath) {
  auto message = [](const std::string& text) {
    try {
      (void)detail::parse_strict_json<std::runtime_error>(text, "f.json");
      return std::string("accepted");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
  };
  EXPECT_EQ(message(R"({"a":1,"b":[{"x":1},{"x":2,"y":3,"x":4}]})"), "f.json: duplicate key \"x\" in the object at /b/1");
  EXPECT_EQ(message(R"({"a":1,"a":2})"), "f.json: duplicate key \"a\" in the object at the top level");
  EXPECT_EQ(message(R"({"":1,"":2})"), "f.json: duplicate key \"\" in the object at the top level");  // an empty key is a key
  EXPECT_EQ(message(R"({"m":{"n":[[0,{"k":1,"k":1}]]}})"), "f.json: duplicate key \"k\" in the object at /m/n/0/1");
  // more than 16 keys: the set takes over from the list, and still finds the repeat
  std::string many = "{";
  for (int i = 0; i < 40; ++i) many += "\"k" + std::to_string(i) + "\":" + std::to_string(i) + ",";
  EXPECT_EQ(message(many + "\"k3\":0}"), "f.json: duplicate key \"k3\" in the object at the top level");
  EXPECT_EQ(message(many + "\"k40\":0}"), "accepted");
  // the same key in sibling objects is no duplicate; nor is a key that equals a value
  EXPECT_EQ(message(R"([{"x":1},{"x":1},{"y":"x","x":0}])"), "accepted");
  EXPECT_NE(message("{\"a\":1e999}").find("f.json: not valid JSON"), std::string::npos);
  EXPECT_NE(message("{\"a\":1} trailing").find("f.json: not valid JSON"), std::string::npos);
  EXPECT_NE(message("").find("f.json: not valid JSON"), std::string::npos);
}

TEST(StrictJson, BuildsTheSameValueAsAPlainParse) {
  // the SAX wrapper forwards every event: the value is nlohmann's own, for every kind of JSON value
  const std::string text = R"({"n":null,"t":true,"f":false,"i":-3,"u":18446744073709551615,"d":0.25,"s":"é\"",
                               "a":[[],{},[1,[2,{"q":[3]}]]],"o":{"p":{"r":[]}}})";
  EXPECT_EQ(detail::parse_strict_json<std::runtime_error>(text, "x"), nlohmann::json::parse(text));
}

TEST(StrictJsonSlow, AMillionNodeObjectsLoadAsOneScenario) {
  // The callback parser rescanned the parent array at the end of every object (quadratic: 200 000 nodes
  // took 29 s). Only the result is checked here; the time is in wsan_bench's scenario_load/1000000.
  std::string text = R"({"width":1000,"height":1000,"rc":1.2,"targets":[0],"nodes":[)";
  const std::size_t n = 1'000'000;
  for (std::size_t i = 0; i < n; ++i)
    text += "{\"id\":" + std::to_string(i) + ",\"x\":" + std::to_string(i % 1000) + ".5,\"y\":" + std::to_string(i / 1000) + ".5}" + (i + 1 < n ? "," : "");
  text += "]}";
  const scenario sc = parse_scenario(text, "million.json");
  EXPECT_EQ(sc.w.num_nodes(), n);
  EXPECT_EQ(sc.w.comm.num_edges(), 2 * 999 * 1000u);  // a 1000 × 1000 grid of unit spacing, r_c = 1.2: 4-neighbours
}

TEST(InputFiles, OnlyFilesAndPipesAreReadAndTheSizeIsCapped) {
  auto message = [](const std::string& path, std::uint64_t cap = detail::max_input_bytes) {
    try {
      return "read " + std::to_string(detail::read_input_file<std::runtime_error>(path, cap).size());
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
  };
  EXPECT_EQ(message("/dev/zero"), "/dev/zero: is a character device, not a file wsan can read");
  EXPECT_EQ(message("/"), "/: is a directory, not a file wsan can read");
  EXPECT_NE(message("/no/such/file").find("/no/such/file: cannot open for reading"), std::string::npos);
  const std::string f = ::testing::TempDir() + "wsan_input_cap.txt";
  { std::ofstream(f) << std::string(5000, 'x'); }
  EXPECT_EQ(message(f), "read 5000");
  EXPECT_EQ(message(f, 4999), f + ": 5000 bytes, larger than the input limit of 0 MiB");
  // a pipe has no size in advance: cut off while reading
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  std::thread writer([&] {
    const std::string chunk(1 << 16, 'y');
    for (int i = 0; i < 64; ++i)
      if (::write(fds[1], chunk.data(), chunk.size()) < 0) break;  // EPIPE once the reader gives up
    ::close(fds[1]);
  });
  ::signal(SIGPIPE, SIG_IGN);
  EXPECT_EQ(message("/dev/fd/" + std::to_string(fds[0]), std::uint64_t{1} << 20), "/dev/fd/" + std::to_string(fds[0]) + ": more than the input limit of 1 MiB");
  ::close(fds[0]);
  writer.join();
  EXPECT_THROW((void)load_scenario("/dev/zero"), scenario_error);
}

TEST(MemoryBudget, SizesBeyondMemoryAreRefusedBeforeAllocation) {
  EXPECT_NO_THROW(detail::require_memory<std::runtime_error>("small", 1e6));
  try {
    detail::require_memory<std::runtime_error>("--nodes 1e12", 4e14);
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("--nodes 1e12 needs about 3.81e+08 MiB, more than the"), std::string::npos) << e.what();
  }
  // the issue's 40-byte file that asked for 26 GB
  try {
    (void)parse_scenario(R"({"nodes": 1000000000, "edges": [[0,1]], "targets": [0]})", "huge.json");
    FAIL() << "accepted";
  } catch (const scenario_error& e) {
    EXPECT_NE(std::string(e.what()).find("huge.json: nodes: 1000000000 nodes needs about"), std::string::npos) << e.what();
  }
}

TEST(Obstacles, IdenticalAndNestedObstaclesOverlapTouchingOnesDoNot) {
  const convex_polygon sq{{1, 1}, {2, 1}, {2, 2}, {1, 2}}, big{{1, 1}, {3, 1}, {3, 3}, {1, 3}}, right{{2, 1}, {3, 1}, {3, 2}, {2, 2}};
  EXPECT_TRUE(overlap(sq, sq));    // identical: every edge lies on the other's boundary
  EXPECT_TRUE(overlap(big, sq));   // nested, sharing two edges
  EXPECT_TRUE(overlap(sq, big));
  EXPECT_FALSE(overlap(sq, right));  // one shared edge, disjoint interiors: touching is allowed
  const convex_polygon crossing{{1.5, 0}, {1.6, 0}, {1.6, 3}, {1.5, 3}};
  EXPECT_TRUE(overlap(sq, crossing));  // no vertex of either inside the other
}

TEST(Obstacles, ScenarioValidationFindsEveryClassAmongManyObstacles) {
  // 20 000 small squares on a grid (the pairwise test took 6 s): accepted; then one repeated, one nested,
  // one around a node, and one with a vertex beyond the coordinate limit are each refused by name.
  auto scenario_with = [](const nlohmann::json& obstacles) {
    nlohmann::json j{{"width", 1000}, {"height", 1000}, {"rc", 3}, {"targets", {0}},
                     {"nodes", {{{"id", 0}, {"x", 0.5}, {"y", 0.5}}, {{"id", 1}, {"x", 2.5}, {"y", 0.5}}}}};
    j["obstacles"] = obstacles;
    try {
      (void)parse_scenario(j.dump(), "o.json");
      return std::string("accepted");
    } catch (const scenario_error& e) {
      return std::string(e.what());
    }
  };
  nlohmann::json many = nlohmann::json::array();
  for (int i = 0; i < 200; ++i)
    for (int k = 1; k <= 100; ++k) {
      const double x = 5.0 * i, y = 5.0 * k;
      many.push_back({{x, y}, {x + 2, y}, {x + 2, y + 2}, {x, y + 2}});
    }
  EXPECT_EQ(scenario_with(many), "accepted");
  auto with = [&](const nlohmann::json& extra) {
    nlohmann::json m = many;
    m.push_back(extra);
    return scenario_with(m);
  };
  EXPECT_EQ(with(many[7777]), "o.json: obstacles[20000]: overlaps obstacles[7777] (obstacles must be disjoint)");
  EXPECT_EQ(with(nlohmann::json{{500, 250}, {501, 250}, {501, 251}, {500, 251}}), "o.json: obstacles[20000]: overlaps obstacles[10049] (obstacles must be disjoint)");
  EXPECT_EQ(with(nlohmann::json{{2, 0}, {3, 0}, {3, 1}, {2, 1}}), "o.json: obstacles[20000]: node 1 lies inside the obstacle (no node is deployed inside one)");
  EXPECT_NE(with(nlohmann::json{{0, 0}, {1e155, 0}, {0, 1}}).find("o.json: obstacles[20000][1][0]: magnitude at most 1e12"), std::string::npos);
}

TEST(TraceFiles, AHolesFileMustHoldCyclesOfNodeIds) {
  auto message = [](const std::string& text) {
    try {
      return std::to_string(parse_holes(text, "h.json", 10).size()) + " cycles";
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
  };
  EXPECT_EQ(message(R"({"cycles":[[0,1,2],[3,4,5,6]]})"), "2 cycles");
  EXPECT_NE(message(R"({"cycles": 5})").find("h.json: expected an object with \"cycles\""), std::string::npos);  // was read as one cycle
  EXPECT_NE(message(R"({"cycles": [5]})").find("h.json: cycles: expected an array of node ids, got 5"), std::string::npos);
  EXPECT_NE(message(R"([1,2])").find("expected an object"), std::string::npos);
  // a long bad value is cut in the message (a 50 MB value was echoed whole)
  const std::string long_bad = "{\"cycles\":[[\"" + std::string(100000, 'z') + "\"]]}";
  EXPECT_LT(message(long_bad).size(), 300u);
}

TEST(InputLimitsSlow, SpatialBuildRefusesTooManyEntriesBeforeAllocatingThem) {
  // The same 65 537 coincident nodes through spatial_unit_disk_graph: its one-pass builder sizes the
  // adjacency by an upper bound, so it must count exactly and refuse before writing (it once would have
  // filled 17 GB first).
  const std::vector<point> pts(65'537, point(0.5, 0.5));
  try {
    (void)spatial_unit_disk_graph(pts, 10.0);
    FAIL() << "accepted";
  } catch (const std::length_error& e) {
    EXPECT_NE(std::string(e.what()).find("more than 4 294 967 295 neighbour-list entries"), std::string::npos) << e.what();
  }
  // just below the limit in entries, but refused by a memory limit, by name
  const std::vector<point> fewer(40'000, point(0.5, 0.5));
  ::setenv("WSAN_MEMORY_LIMIT_MIB", "1000", 1);
  try {
    (void)spatial_unit_disk_graph(fewer, 10.0);
    ::unsetenv("WSAN_MEMORY_LIMIT_MIB");
    FAIL() << "accepted";
  } catch (const std::length_error& e) {
    ::unsetenv("WSAN_MEMORY_LIMIT_MIB");
    EXPECT_NE(std::string(e.what()).find("neighbour-list entries (40000 nodes) needs about"), std::string::npos) << e.what();
  }
}
