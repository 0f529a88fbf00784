// wsan/run/event_queue.hpp — the pending-event set of the discrete-event simulator.
//
// A min-queue on (time, sequence number) with FIFO order among equal times: the sequence number is
// assigned at push (or reserved in blocks, for the simulator's broadcast streams), so equal-time events
// come out in the order they were pushed. Implementation: a 4-ary implicit heap (half the depth of a
// binary heap) over 128-bit keys kept apart from the payloads, so the four children of a node are one
// 64-byte run and the least of them is selected without branches. Times must be >= 0 and finite.
#pragma once

#include <bit>      // std::bit_cast
#include <cstdint>  // std::uint64_t
#include <utility>  // std::move
#include <vector>   // std::vector

namespace wsan::detail {

template <class Payload>
class event_queue {
public:
  bool empty() const noexcept { return keys_.empty(); }
  std::size_t size() const noexcept { return keys_.size(); }
  /// Number of pushes so far (the next sequence number).
  std::uint64_t pushed() const noexcept { return seq_; }

  void push(double time, Payload p) { push_at(time, seq_++, std::move(p)); }

  /// Reserves k consecutive sequence numbers and returns the first, for events pushed later by push_at.
  std::uint64_t reserve(std::size_t k) noexcept {
    const std::uint64_t s = seq_;
    seq_ += k;
    return s;
  }
  /// Pushes with a sequence number obtained from reserve(). Pre: time >= 0 and finite (checked by callers).
  void push_at(double time, std::uint64_t seq, Payload p) {
    keys_.push_back(make_key(time, seq));
    payloads_.push_back(std::move(p));
    sift_up(keys_.size() - 1);
  }

  /// Pre: !empty().
  double top_time() const noexcept { return time_of(keys_.front()); }

  /// Removes the least (time, seq) event; returns its payload and sets `time`. Pre: !empty().
  Payload pop(double& time) {
    time = time_of(keys_.front());
    Payload p = std::move(payloads_.front());
    const order_key last = keys_.back();
    Payload last_p = std::move(payloads_.back());
    keys_.pop_back();
    payloads_.pop_back();
    if (!keys_.empty()) sift_down_from_root(last, std::move(last_p));
    return p;
  }

private:
  // (time, seq) as one 128-bit unsigned key: the bit pattern of a non-negative double orders like the
  // double, so one integer comparison (branch-free, cmov) replaces a two-field unpredictable branch.
  __extension__ typedef unsigned __int128 order_key;  // GCC/Clang extension; __extension__ keeps -Wpedantic quiet
  static order_key make_key(double time, std::uint64_t seq) noexcept {
    return (order_key(std::bit_cast<std::uint64_t>(time + 0.0)) << 64) | seq;  // + 0.0 folds -0 into +0
  }
  static double time_of(order_key k) noexcept { return std::bit_cast<double>(static_cast<std::uint64_t>(k >> 64)); }

  void sift_up(std::size_t i) {
    const order_key k = keys_[i];
    Payload p = std::move(payloads_[i]);
    while (i > 0) {
      const std::size_t parent = (i - 1) / 4;
      if (!(k < keys_[parent])) break;
      keys_[i] = keys_[parent];
      payloads_[i] = std::move(payloads_[parent]);
      i = parent;
    }
    keys_[i] = k;
    payloads_[i] = std::move(p);
  }

  /// Places `k` (the former last key) starting from the root, moving the least child up each level.
  void sift_down_from_root(order_key k, Payload p) {
    const std::size_t n = keys_.size();
    const order_key* K = keys_.data();
    std::size_t i = 0;
    for (;;) {
      const std::size_t c = 4 * i + 1;
      if (c >= n) break;
      std::size_t m = c;
      if (c + 4 <= n) {  // full family: branch-free selection of the least of four
        const std::size_t m01 = K[c + 1] < K[c] ? c + 1 : c;
        const std::size_t m23 = K[c + 3] < K[c + 2] ? c + 3 : c + 2;
        m = K[m23] < K[m01] ? m23 : m01;
      } else {
        for (std::size_t j = c + 1; j < n; ++j) m = K[j] < K[m] ? j : m;
      }
      if (!(K[m] < k)) break;
      keys_[i] = K[m];
      payloads_[i] = std::move(payloads_[m]);
      i = m;
    }
    keys_[i] = k;
    payloads_[i] = std::move(p);
  }

  std::vector<order_key> keys_;
  std::vector<Payload> payloads_;
  std::uint64_t seq_ = 0;
};

}  // namespace wsan::detail
