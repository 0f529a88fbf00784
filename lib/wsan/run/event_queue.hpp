// wsan/run/event_queue.hpp — the pending-event set of the discrete-event simulator.
//
// A min-queue on (time, sequence number) with FIFO order among equal times: the sequence number is
// assigned at push (or given by the caller, when several queues share one counter), so equal-time events
// come out in the order they were pushed. Times must be >= 0 and finite.
//
// Implementation: a calendar queue in three tiers, for the simulator's workload (most pushes land within
// a bounded delay after the last pop).
// - `near_`: a small binary heap of every event before the horizon t0 + cur·w;
// - the ring: B buckets of width w that slide with the horizon — bucket index j = floor((t − t0) / w) for
//   cur <= j < cur + B lives in slot j mod B (appends only, no ordering work). A slot holds one bucket
//   index at a time: all its events have the same j (same residue, inside a window of B);
// - `far_`: a binary heap of everything at or after the window's end; when the horizon reaches the
//   least of them, they move into the ring.
// When `near_` runs dry the next bucket is heapified into it. Bucket storage is pooled: fixed blocks of
// `block_entries` entries on a LIFO free list, so the block a refill just read (hot in cache) is the
// next one a push writes; the next bucket's first block is prefetched while this one is consumed.
// Refits (B and w chosen for ~`per_bucket` events a bucket over the bulk of the spread) happen when the
// queue runs dry of ring events, when it has grown to twice the ring's design load, or shrunk to 1/16.
// Order is exact whatever B and w are: a bucket index is monotone in t, the horizon only moves past a
// bucket after it is emptied into `near_`, and events are compared by the full (time, seq) key.
// Measured by bench queue_* (hold model) against std::priority_queue in the same run; the simulator's
// order is checked against a std::priority_queue reference (tests/test_drivers.cpp).
#pragma once

#include <algorithm>  // std::push_heap, std::pop_heap, std::make_heap, std::nth_element
#include <bit>        // std::bit_cast
#include <cmath>      // std::floor
#include <cstdint>    // std::uint64_t, std::uint32_t
#include <limits>     // std::numeric_limits
#include <memory>     // std::unique_ptr
#include <utility>    // std::move
#include <vector>     // std::vector

namespace wsan::detail {

// (time, seq) as one 128-bit unsigned key: the bit pattern of a non-negative double orders like the
// double, so one integer comparison replaces a two-field branch.
__extension__ typedef unsigned __int128 event_key;  // GCC/Clang extension; __extension__ keeps -Wpedantic quiet
inline event_key make_event_key(double time, std::uint64_t seq) noexcept {
  return (event_key(std::bit_cast<std::uint64_t>(time + 0.0)) << 64) | seq;  // + 0.0 folds -0 into +0
}
inline double event_key_time(event_key k) noexcept { return std::bit_cast<double>(static_cast<std::uint64_t>(k >> 64)); }
inline constexpr event_key no_event_key = ~event_key{0};

template <class Payload>
class event_queue {
public:
  event_queue() = default;
  event_queue(const event_queue&) = delete;
  event_queue& operator=(const event_queue&) = delete;

  bool empty() const noexcept { return size_ == 0; }
  std::size_t size() const noexcept { return size_; }
  /// Number of pushes so far (the next sequence number of push(time, p)).
  std::uint64_t pushed() const noexcept { return seq_; }

  /// Pre: time >= 0 and finite (callers check).
  void push(double time, Payload p) { push_keyed(make_event_key(time, seq_++), std::move(p)); }
  /// With a sequence number the caller assigns (several queues sharing one counter); keys must be unique.
  void push(double time, std::uint64_t seq, Payload p) { push_keyed(make_event_key(time, seq), std::move(p)); }

  /// Pre: !empty().
  double top_time() { return event_key_time(top_key()); }
  /// The least (time, seq) key; no_event_key when empty.
  event_key top_key() {
    if (size_ == 0) return no_event_key;
    refill();
    return near_.front().key;
  }

  /// Removes the least (time, seq) event; returns its payload and sets `time`. Pre: !empty().
  Payload pop(double& time) {
    refill();
    std::pop_heap(near_.begin(), near_.end(), later{});
    entry e = std::move(near_.back());
    near_.pop_back();
    --size_;
    time = event_key_time(e.key);
    return std::move(e.p);
  }

  static constexpr std::size_t per_bucket = 8;      ///< design load of a bucket at a refit
  static constexpr std::size_t block_entries = 8;   ///< entries per pooled storage block

private:
  struct entry {
    event_key key;
    Payload p;
  };
  struct later {
    bool operator()(const entry& a, const entry& b) const noexcept { return a.key > b.key; }
  };
  struct block { entry e[block_entries]; };
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  static constexpr std::size_t chunk_blocks = 1024;
  struct bucket { std::uint32_t head = none, tail = none, count = 0; };

  /// Bucket index of time t relative to the calendar origin (monotone in t).
  double bucket_of(double t) const noexcept { return std::floor((t - t0_) / width_); }

  void push_keyed(event_key k, Payload&& p) {
    place(entry{k, std::move(p)});
    ++size_;
    if (calendar_ && size_ > grow_at_) refit();
  }

  void place(entry&& e) {
    if (!calendar_) { to_far(std::move(e)); return; }
    const double j = bucket_of(event_key_time(e.key));
    if (j < double(cur_)) {
      near_.push_back(std::move(e));
      std::push_heap(near_.begin(), near_.end(), later{});
    } else if (j < double(cur_ + ring_.size())) {
      append(ring_[static_cast<std::size_t>(j) & mask_], std::move(e));
      ++in_ring_;
    } else {
      to_far(std::move(e));
    }
  }
  void to_far(entry&& e) {
    far_.push_back(std::move(e));
    std::push_heap(far_.begin(), far_.end(), later{});
  }

  block& block_at(std::uint32_t id) noexcept { return chunks_[id / chunk_blocks][id % chunk_blocks]; }
  std::uint32_t new_block() {
    if (free_ != none) {
      const std::uint32_t id = free_;
      free_ = next_[id];
      next_[id] = none;
      return id;
    }
    const auto id = static_cast<std::uint32_t>(next_.size());
    if (id % chunk_blocks == 0) chunks_.push_back(std::make_unique<block[]>(chunk_blocks));
    next_.push_back(none);
    return id;
  }
  void append(bucket& b, entry&& e) {
    const std::size_t slot = b.count % block_entries;
    if (slot == 0) {
      const std::uint32_t id = new_block();
      if (b.tail == none) b.head = id;
      else next_[b.tail] = id;
      b.tail = id;
    }
    block_at(b.tail).e[slot] = std::move(e);
    ++b.count;
  }
  /// Moves bucket b's events to the back of `out` and returns its blocks to the free list.
  void drain(bucket& b, std::vector<entry>& out) {
    std::uint32_t id = b.head;
    for (std::size_t left = b.count; left > 0;) {
      const std::size_t k = left < block_entries ? left : block_entries;
      block& blk = block_at(id);
      for (std::size_t i = 0; i < k; ++i) out.push_back(std::move(blk.e[i]));
      left -= k;
      const std::uint32_t nx = next_[id];
      next_[id] = free_;
      free_ = id;
      id = nx;
    }
    b = bucket{};
  }
  void prefetch(const bucket& b) noexcept {
    if (b.head == none) return;
    const char* p = reinterpret_cast<const char*>(&block_at(b.head));
    for (std::size_t off = 0; off < sizeof(block); off += 64) __builtin_prefetch(p + off);
  }

  /// Makes near_ non-empty. Pre: size_ > 0.
  void refill() {
    while (near_.empty()) {
      if (in_ring_ == 0) {  // only far events are left: move the horizon to them
        rebuild({});
        continue;
      }
      if (size_ * 16 < ring_.size() * per_bucket && ring_.size() > min_buckets) { refit(); continue; }
      bucket& b = ring_[cur_ & mask_];  // holds bucket index cur_ (or nothing)
      if (b.count) {
        in_ring_ -= b.count;
        drain(b, near_);
      }
      ++cur_;      // the horizon moves past bucket cur_ - 1: everything in it is now "near"
      pull_far();  // (after the drain: index cur_ - 1 + B shares the slot just emptied)
      prefetch(ring_[cur_ & mask_]);
      if (!near_.empty()) std::make_heap(near_.begin(), near_.end(), later{});
    }
  }
  /// Far events whose bucket has entered the window [cur_, cur_ + B) go to their ring slot.
  void pull_far() {
    const double end = double(cur_ + ring_.size());
    while (!far_.empty() && bucket_of(event_key_time(far_.front().key)) < end) {
      std::pop_heap(far_.begin(), far_.end(), later{});
      entry e = std::move(far_.back());
      far_.pop_back();
      const double j = bucket_of(event_key_time(e.key));
      if (j < double(cur_)) {  // cannot happen while the window slides one bucket at a time; kept exact anyway
        near_.push_back(std::move(e));
        std::push_heap(near_.begin(), near_.end(), later{});
      } else {
        append(ring_[static_cast<std::size_t>(j) & mask_], std::move(e));
        ++in_ring_;
      }
    }
  }

  /// Every event, refitted: B and w from the events' spread.
  void refit() {
    std::vector<entry> all;
    all.reserve(size_);
    for (auto& e : near_) all.push_back(std::move(e));
    near_.clear();
    for (auto& b : ring_)
      if (b.count) drain(b, all);
    in_ring_ = 0;
    rebuild(std::move(all));
  }
  /// Empty ring and near heap; `more` and far_ hold every event: fits the calendar to them and
  /// redistributes them.
  void rebuild(std::vector<entry> more) {
    for (auto& e : far_) more.push_back(std::move(e));
    far_.clear();
    const std::vector<entry>& ev = more;
    const std::size_t n = ev.size();
    if (n == 0) return;
    // The spread of the bulk: from the least time to the 90th percentile (robust to a few far outliers).
    double tmin = event_key_time(ev.front().key), tmax = tmin;
    for (const auto& e : ev) tmin = std::min(tmin, event_key_time(e.key)), tmax = std::max(tmax, event_key_time(e.key));
    double spread = tmax - tmin;
    if (n >= 32) {
      std::vector<double> ts(n);
      for (std::size_t i = 0; i < n; ++i) ts[i] = event_key_time(ev[i].key);
      const std::size_t q = n * 9 / 10;
      std::nth_element(ts.begin(), ts.begin() + std::ptrdiff_t(q), ts.end());
      if (ts[q] > tmin) spread = ts[q] - tmin;
    }
    std::size_t buckets = min_buckets;
    while (buckets * per_bucket < 2 * n && buckets < max_buckets) buckets *= 2;
    // Half the ring spans the bulk's spread (new events land after the current ones); a zero spread
    // (e.g. all events at one instant) gets a unit-wide ring, refitted when it runs dry.
    t0_ = tmin;
    width_ = spread > 0 ? 2 * spread / double(buckets) : 1.0;
    if (!(width_ > 0) || !std::isfinite(width_)) width_ = 1.0;  // spreads below the double resolution
    cur_ = 0;
    ring_.assign(buckets, bucket{});
    mask_ = buckets - 1;
    calendar_ = true;
    grow_at_ = std::max(2 * buckets * per_bucket, 2 * n);
    for (auto& e : more) place(std::move(e));
  }

  static constexpr std::size_t min_buckets = 64, max_buckets = std::size_t{1} << 22;
  std::vector<entry> near_, far_;
  std::vector<bucket> ring_;
  std::vector<std::unique_ptr<block[]>> chunks_;
  std::vector<std::uint32_t> next_;  ///< per block: the next block of its bucket, or of the free list
  std::uint32_t free_ = none;
  std::size_t in_ring_ = 0, size_ = 0, mask_ = 0, grow_at_ = std::numeric_limits<std::size_t>::max();
  std::size_t cur_ = 0;  ///< the first bucket index still in the ring (the horizon is t0_ + cur_·width_)
  double t0_ = 0, width_ = 1;
  bool calendar_ = false;  ///< false until the first refill: everything waits in far_
  std::uint64_t seq_ = 0;
};

}  // namespace wsan::detail
