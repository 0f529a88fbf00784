// wsan_hw/navigation.hpp — the single-UGV, single-destination potential-field navigation of the seed's
// Ch. 6 on the hardware stack: Cricket beacons on the ceiling are the actuator network, Cricket listeners
// on the Pioneer are the listener ring, the laptop runs the controller. Each phase actuates the triplet
// (A, B, C) of Algorithm 3's plan (by using only their readings, wsan_hw/lab.hpp); at every step the
// controller computes each listener's potential Σ d^m / a from the ranges to the active beacons
// (Eq. 3.3, equal amplitudes), and either stops (the centre listener is the least: a local
// minimum, Lemma 4.1) or turns towards the least listener and drives one step (15 cm). The data of the
// seed's Fig. 6.5 and 6.6 — the trajectory, the minima and every listener's potential — are logged.
#pragma once

#include <atomic>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "wsan/levels/level_assignment.hpp"
#include "wsan/core/topology.hpp"
#include "wsan/navigation/ugv_control.hpp"
#include "wsan_hw/cricket.hpp"
#include "wsan_hw/lab.hpp"
#include "wsan_hw/pioneer.hpp"

namespace wsan::hw {

struct hw_navigation_options {
  double step_m = 0.15;
  double exponent = 2;             ///< path-loss exponent m of Eq. 3.1
  int samples = 3;                 ///< fresh ranged readings averaged per (listener, active beacon) and step
  int reading_timeout_ms = 4000;   ///< waiting for them
  /// After the robot reports it stopped: readings that arrive this soon are discarded too. A reading
  /// belongs to a pose only if it was measured there; what arrives within a few milliseconds of the stop
  /// may have been measured in motion and still be on the serial line or in a USB buffer.
  int settle_ms = 150;
  std::size_t max_steps_per_phase = 80;
  const std::atomic<bool>* cancel = nullptr;
};

struct hw_step {
  std::size_t step = 0, phase = 0, chosen = 0;  ///< chosen: the least listener (the centre at a minimum)
  double x_mm = 0, y_mm = 0, heading_rad = 0;   ///< odometry
  std::vector<double> potential;                ///< per listener (NaN: no fresh readings)
};

struct hw_navigation_result {
  bool reached = false;
  std::string reason;
  std::size_t start_node = 0, phases = 0, steps = 0;
  std::vector<triplet> plan;
  std::vector<hw_step> log;
  std::vector<std::pair<double, double>> minima;  ///< odometry (mm) where each phase stopped
  cricket::parse_stats listener_stats;             ///< summed over the listeners
  std::size_t discarded_readings = 0;              ///< ranged readings read in motion or while settling, never used
};

class hw_navigator {
public:
  hw_navigator(const lab& L, pioneer_client& robot, std::vector<transport*> listeners, hw_navigation_options o)
      : L_(L), robot_(robot), ports_(std::move(listeners)), o_(o), parsers_(ports_.size()), fresh_(ports_.size()) {
    if (ports_.size() != L_.listeners.size())
      throw std::invalid_argument("hw navigate: " + std::to_string(ports_.size()) + " listener ports for the lab's " + std::to_string(L_.listeners.size()) + " listeners");
    if (!(o_.step_m > 0)) throw std::invalid_argument("hw navigate: step must be > 0");
    if (o_.settle_ms < 0) throw std::invalid_argument("hw navigate: settle_ms must be >= 0");
    // While the robot moves, the listener streams are read and dropped (see motion()).
    robot_.set_on_poll([this] {
      if (in_motion_) drain(false);
    });
  }
  ~hw_navigator() { robot_.set_on_poll({}); }
  hw_navigator(const hw_navigator&) = delete;
  hw_navigator& operator=(const hw_navigator&) = delete;

  /// Runs the mission. The result is built in place: if run() throws (cancelled, an I/O error), result()
  /// still holds everything measured up to the failure — the plan, every logged step, the minima and
  /// the listener statistics — so a caller can log a run that did not end normally.
  hw_navigation_result run() {
    r_ = {};
    hw_navigation_result& r = r_;
    // The network: unit-disk neighbour lists of the beacons; levels by BFS (Algorithm 1).
    std::vector<point> pos;
    for (const auto& b : L_.beacons) pos.emplace_back(b.x, b.y);
    const graph g = unit_disk_graph(pos, L_.rc);
    const auto lv = centralized_levels(g, std::vector<node_id>{node_id(L_.target)});
    // The start node: the lowest level heard within r_c by the centre listener (horizontal distance from
    // the measured range and the ceiling height), ties to the lowest id — no coordinates used.
    const std::size_t centre = L_.centre_listener();
    std::optional<std::size_t> p;
    for (int tries = 0; tries < 3 && !p; ++tries) {
      collect_all(1000);
      for (const auto& [node, d] : latest_[centre]) {
        const double horizontal = std::sqrt(std::max(0.0, d * d - L_.ceiling * L_.ceiling));
        if (horizontal <= L_.rc && lv[node] != unreached && (!p || lv[node] < lv[*p] || (lv[node] == lv[*p] && node < *p))) p = node;
      }
    }
    if (!p) { r.reason = "no_beacon_in_range"; return finish(r); }
    r.start_node = *p;
    r.plan = centralized_plan(g, lv, node_id(*p), assist_rule::common_neighbour);
    if (r.plan.empty()) { r.reached = true, r.reason = "reached"; return finish(r); }
    for (std::size_t phase = 0; phase < r.plan.size(); ++phase) {
      std::vector<std::size_t> active;
      for (node_id v : {r.plan[phase].a, r.plan[phase].b, r.plan[phase].c})
        if (v != no_node) active.push_back(v);
      bool minimum = false;
      for (std::size_t k = 0; k < o_.max_steps_per_phase && !minimum; ++k) {
        hw_step s;
        s.step = r.steps, s.phase = phase + 1;
        s.potential = potentials(active);
        s.x_mm = robot_.x_mm(), s.y_mm = robot_.y_mm(), s.heading_rad = robot_.heading_rad();
        std::optional<std::size_t> least;
        for (std::size_t i = 0; i < s.potential.size(); ++i)
          if (std::isfinite(s.potential[i]) && (!least || s.potential[i] < s.potential[*least])) least = i;
        if (!least || !std::isfinite(s.potential[centre])) { r.reason = "no_readings"; r.log.push_back(s); return finish(r); }
        s.chosen = *least;
        r.log.push_back(s);
        if (*least == centre) { minimum = true; break; }
        const double dir = robot_.heading_rad() + *L_.listeners[*least].angle_deg * detail::deg;
        motion([&] {
          robot_.turn_to(dir);
          robot_.move(o_.step_m * 1000);
        });
        ++r.steps;
      }
      if (!minimum) { r.reason = "no_minimum"; return finish(r); }
      r.minima.emplace_back(robot_.x_mm(), robot_.y_mm());
      ++r.phases;
    }
    r.reached = true;
    r.reason = "reached";
    return finish(r);
  }

  /// What the mission measured so far (after run() returned or threw), with the listener statistics.
  hw_navigation_result result() const {
    hw_navigation_result r = r_;
    add_stats(r);
    return r;
  }

private:
  void add_stats(hw_navigation_result& r) const {
    r.discarded_readings = discarded_;
    r.listener_stats = {};
    for (const auto& p : parsers_) {
      const auto& s = p.statistics();
      r.listener_stats.lines += s.lines, r.listener_stats.readings += s.readings, r.listener_stats.ranged += s.ranged;
      r.listener_stats.replies += s.replies, r.listener_stats.garbage += s.garbage, r.listener_stats.overlong += s.overlong;
    }
  }
  // The robot is at rest here (every motion waits for the stop); the caller's shutdown sends STOP once.
  hw_navigation_result finish(hw_navigation_result& r) {
    hw_navigation_result out = r;
    add_stats(out);
    return out;
  }
  /// Runs a motion of the robot (turn_to and move: they return once it reports it stopped) and settles.
  /// Decision (issue #19): a reading is used only for the pose the robot stopped at, so everything the
  /// listeners print from the start of the motion until `settle_ms` after the stop is read and dropped —
  /// during the motion through the client's poll hook (so the kernel buffers never fill with it), and
  /// after the stop by draining every port for settle_ms. Fresh samples are collected only after that.
  template <class F>
  void motion(F&& f) {
    in_motion_ = true;
    try {
      f();
    } catch (...) {
      in_motion_ = false;
      throw;
    }
    in_motion_ = false;
    const auto t0 = detail::clock::now();
    do {
      robot_.poll(5);
      drain(false);
    } while (detail::ms_since(t0) < o_.settle_ms);
    for (auto& f2 : fresh_) f2.clear();
  }
  /// Reads the robot and every listener for `ms` milliseconds.
  void collect_all(int ms) {
    const auto t0 = detail::clock::now();
    while (detail::ms_since(t0) < ms) pump();
  }
  void pump() {
    robot_.poll(5);
    drain(true);
  }
  /// Reads what every listener port holds; `keep`: record the readings as fresh, else count and drop them.
  void drain(bool keep) {
    for (std::size_t i = 0; i < ports_.size(); ++i) {
      std::uint8_t buf[1024];
      std::size_t n = 0;
      while ((n = ports_[i]->read_some(buf, sizeof buf, 0)) > 0) {
        std::vector<cricket::reading> rs;
        parsers_[i].feed(reinterpret_cast<const char*>(buf), n, rs);
        for (const auto& x : rs) {
          if (!x.distance) continue;  // RF without ultrasound: no range
          const auto node = L_.node_of(x.beacon);
          if (!node) continue;  // not one of the lab's beacons
          const double d = double(*x.distance) / 100;
          if (!keep) { ++discarded_; continue; }
          latest_[i][*node] = d;
          fresh_[i][*node].push_back(d);
        }
      }
    }
  }
  /// Fresh readings (after the last move) of every active beacon at every listener, averaged.
  std::vector<double> potentials(const std::vector<std::size_t>& active) {
    for (auto& f : fresh_) f.clear();
    const auto t0 = detail::clock::now();
    auto enough = [&] {
      for (std::size_t i = 0; i < ports_.size(); ++i)
        for (std::size_t v : active)
          if (fresh_[i][v].size() < std::size_t(o_.samples)) return false;
      return true;
    };
    while (!enough() && detail::ms_since(t0) < o_.reading_timeout_ms) pump();
    std::vector<double> out(ports_.size(), std::nan(""));
    for (std::size_t i = 0; i < ports_.size(); ++i) {
      double phi = 0;
      bool ok = true;
      for (std::size_t v : active) {
        const auto& xs = fresh_[i][v];
        if (xs.empty()) { ok = false; break; }
        double mean = 0;
        for (double x : xs) mean += x;
        mean /= double(xs.size());
        // Eq. 3.3: U = Σ d^m / a (the inverse of the received strengths). With the seed's m = 2 the 3-D
        // range gives Σ (h² + r²) = 3h² + Σ r²: the ceiling adds a constant and the minimum is the one in
        // the floor plane, so the measured range is used as it is. For m ≠ 2 it is projected onto the
        // floor with the lab's ceiling height first.
        const double d = o_.exponent == 2 ? mean : std::sqrt(std::max(mean * mean - L_.ceiling * L_.ceiling, 1e-6));
        phi += std::pow(d, o_.exponent);
      }
      if (ok) out[i] = phi;
    }
    return out;
  }

  const lab& L_;
  pioneer_client& robot_;
  std::vector<transport*> ports_;
  hw_navigation_options o_;
  std::vector<cricket::line_parser> parsers_;
  std::vector<std::map<std::size_t, std::vector<double>>> fresh_;  ///< ranges (m) since the last move
  std::map<std::size_t, std::map<std::size_t, double>> latest_;
  bool in_motion_ = false;
  std::size_t discarded_ = 0;
  hw_navigation_result r_;
};

}  // namespace wsan::hw
