// wsan/run/thread_executor.hpp — an explore_executor on std::thread alone, for the explorer's parallel
// searches (explore_options::threads; proofs/explorer.md, "Every core") where oneTBB is not wanted, and
// for ThreadSanitizer, which sees std::thread but not TBB's uninstrumented scheduler (the .ci/run TSan
// stage runs the parallel explorer through this executor).
//
// Each call starts threads - 1 threads beside the calling one; they take task indices from one atomic
// counter (so the load balances like work sharing), and the worker index is the thread's number. The
// first exception a task throws is rethrown on the calling thread after every thread has stopped.
#pragma once

#include <algorithm>  // std::min
#include <atomic>     // std::atomic
#include <cstddef>    // std::size_t
#include <exception>  // std::exception_ptr
#include <functional> // std::function
#include <mutex>      // std::mutex
#include <stdexcept>  // std::invalid_argument
#include <thread>     // std::thread
#include <vector>     // std::vector

#include "wsan/run/explorer_model.hpp"  // explore_executor

namespace wsan {

/// An executor running on `threads` threads (the calling thread among them), started per call.
inline explore_executor thread_executor(unsigned threads) {
  if (threads == 0) throw std::invalid_argument("thread_executor: threads must be at least 1");
  return [threads](std::size_t tasks, const std::function<void(std::size_t, unsigned)>& task) {
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::exception_ptr first;
    std::mutex m;
    auto work = [&](unsigned w) {
      for (std::size_t i; !failed.load(std::memory_order_relaxed) && (i = next.fetch_add(1, std::memory_order_relaxed)) < tasks;) {
        try {
          task(i, w);
        } catch (...) {
          const std::lock_guard<std::mutex> lock(m);
          if (!first) first = std::current_exception();
          failed = true;
        }
      }
    };
    std::vector<std::thread> pool;
    const unsigned extra = unsigned(std::min<std::size_t>(threads - 1, tasks > 0 ? tasks - 1 : 0));
    pool.reserve(extra);
    for (unsigned w = 1; w <= extra; ++w) pool.emplace_back(work, w);
    work(0);
    for (auto& t : pool) t.join();
    if (first) std::rethrow_exception(first);
  };
}

}  // namespace wsan
