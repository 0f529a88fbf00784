// wsan/run/event_queue.hpp — the pending-event set of the discrete-event simulator.
//
// A min-queue on (time, sequence number) with FIFO order among equal times: the sequence number is
// assigned at push, so equal-time events come out in the order they were pushed. Times must be >= 0 and
// finite.
//
// Implementation: a calendar queue in three tiers, for the simulator's workload (every push is at or after
// the last pop, most within a bounded delay). `near_` is a small binary heap of everything before the
// horizon; `ring_` holds B buckets of width w after it, a window fixed at each rebuild (appends only,
// no ordering work); `far_` holds everything after the window, unsorted. When `near_` runs dry the next bucket is heapified into it; when the ring is empty too,
// it is rebuilt from `far_` with B and w fitted to what is there. Each event is moved O(1) times and
// every heap operation is on one bucket's worth of events. Measured by bench queue_* (hold model: pop,
// push at +uniform(0.5,1.5)) against std::priority_queue in the same run.
// Order is exact whatever B and w are: an event's bucket index floor((t - t0) / w) is monotone in t.
#pragma once

#include <algorithm>  // std::push_heap, std::pop_heap, std::make_heap, std::min_element, std::minmax_element
#include <bit>        // std::bit_cast
#include <cmath>      // std::floor
#include <cstdint>    // std::uint64_t
#include <utility>    // std::move
#include <vector>     // std::vector

namespace wsan::detail {

template <class Payload>
class event_queue {
public:
  bool empty() const noexcept { return size_ == 0; }
  std::size_t size() const noexcept { return size_; }
  /// Number of pushes so far (the next sequence number).
  std::uint64_t pushed() const noexcept { return seq_; }

  /// Pre: time >= 0 and finite (callers check).
  void push(double time, Payload p) {
    place(entry{make_key(time, seq_++), std::move(p)});
    ++size_;
  }

  /// Pre: !empty().
  double top_time() {
    refill();
    return time_of(near_.front().key);
  }

  /// Removes the least (time, seq) event; returns its payload and sets `time`. Pre: !empty().
  Payload pop(double& time) {
    refill();
    std::pop_heap(near_.begin(), near_.end(), later{});
    entry e = std::move(near_.back());
    near_.pop_back();
    --size_;
    time = time_of(e.key);
    return std::move(e.p);
  }

private:
  // (time, seq) as one 128-bit unsigned key: the bit pattern of a non-negative double orders like the
  // double, so one integer comparison replaces a two-field branch.
  __extension__ typedef unsigned __int128 order_key;  // GCC/Clang extension; __extension__ keeps -Wpedantic quiet
  static order_key make_key(double time, std::uint64_t seq) noexcept {
    return (order_key(std::bit_cast<std::uint64_t>(time + 0.0)) << 64) | seq;  // + 0.0 folds -0 into +0
  }
  static double time_of(order_key k) noexcept { return std::bit_cast<double>(static_cast<std::uint64_t>(k >> 64)); }

  struct entry {
    order_key key;
    Payload p;
  };
  struct later {
    bool operator()(const entry& a, const entry& b) const noexcept { return a.key > b.key; }
  };

  /// Bucket index of time t relative to the calendar origin (monotone in t); huge values mean "far".
  double bucket_of(double t) const noexcept { return std::floor((t - t0_) / width_); }

  void place(entry e) {
    if (!calendar_) { far_.push_back(std::move(e)); return; }
    const double j = bucket_of(time_of(e.key));
    if (j < double(cur_)) {
      near_.push_back(std::move(e));
      std::push_heap(near_.begin(), near_.end(), later{});
    } else if (j < double(ring_.size())) {  // the ring's window is fixed at rebuild: buckets 0..B-1
      ring_[static_cast<std::size_t>(j)].push_back(std::move(e));
      ++in_ring_;
    } else {
      far_.push_back(std::move(e));
    }
  }

  /// Makes near_ non-empty. Pre: size_ > 0.
  void refill() {
    while (near_.empty()) {
      if (in_ring_ == 0) { rebuild(); continue; }
      auto& b = ring_[cur_];  // cur_ < B: the ring still holds events
      ++cur_;  // the horizon moves past this bucket: everything in it is now "near"
      if (b.empty()) continue;
      in_ring_ -= b.size();
      near_.swap(b);  // b takes near_'s (empty) storage, keeping both capacities in use
      std::make_heap(near_.begin(), near_.end(), later{});
    }
  }

  /// Empty ring and near heap: fits the calendar to the events in far_ and redistributes them.
  void rebuild() {
    const auto [lo, hi] = std::minmax_element(far_.begin(), far_.end(), [](const entry& a, const entry& b) { return a.key < b.key; });
    const double tmin = time_of(lo->key), tmax = time_of(hi->key);
    std::size_t buckets = 64;
    while (buckets < far_.size() / 2 && buckets < (std::size_t{1} << 20)) buckets *= 2;
    t0_ = tmin;
    // The ring spans twice the current spread (new events land after the current ones); a zero spread
    // (e.g. all start events at t = 0) gets a unit-wide ring, refitted at the next rebuild.
    const double span = tmax > tmin ? 2 * (tmax - tmin) : 1.0;
    width_ = span / double(buckets);
    if (!(width_ > 0)) width_ = 1.0;  // degenerate spreads below the double resolution
    cur_ = 0;
    if (ring_.size() != buckets) ring_.assign(buckets, {});
    calendar_ = true;
    std::vector<entry> pending;
    pending.swap(far_);
    for (auto& e : pending) {
      const double j = bucket_of(time_of(e.key));
      if (j < double(buckets)) { ring_[static_cast<std::size_t>(j)].push_back(std::move(e)); ++in_ring_; }
      else far_.push_back(std::move(e));
    }
  }

  std::vector<entry> near_, far_;
  std::vector<std::vector<entry>> ring_;
  std::size_t in_ring_ = 0, size_ = 0;
  std::size_t cur_ = 0;  ///< the first bucket still in the ring (the horizon is t0_ + cur_·width_)
  double t0_ = 0, width_ = 1;
  bool calendar_ = false;  ///< false until the first rebuild: everything waits in far_
  std::uint64_t seq_ = 0;
};

}  // namespace wsan::detail
