// tests/support/hole_worlds.hpp — the networks with coverage holes that test_holes.cpp and
// test_patching.cpp share.
#pragma once

#include <optional>
#include <vector>

#include "wsan/core/deployment.hpp"
#include "wsan/core/world.hpp"

namespace wsan::test {

/// A 9×9 grid (spacing 10, r_c 15: diagonals connected, so the complex is a triangulated disk) without
/// its central 3×3 block: exactly one hole.
inline world grid_without_central_block() {
  std::vector<point> pts;
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 9; ++x)
      if (!(x >= 3 && x <= 5 && y >= 3 && y <= 5)) pts.emplace_back(10.0 * x, 10.0 * y);
  return make_world(pts, {0, 0, 80, 80}, 15);
}

/// n uniform nodes in w×h (seeded) with disks of radius `hole_r` around `centres` emptied.
inline world carved(std::size_t n, double w, double h, double rc, std::vector<point> centres, double hole_r, std::uint64_t seed,
                    std::optional<double> rs = std::nullopt) {
  auto pts = deploy_uniform(n, w, h, seed);
  carve_holes(pts, centres, hole_r);
  return make_world(std::move(pts), {0, 0, w, h}, rc, std::nullopt, rs);
}

}  // namespace wsan::test
