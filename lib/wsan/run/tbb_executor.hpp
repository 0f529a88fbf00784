// wsan/run/tbb_executor.hpp — an explore_executor on oneTBB, for the explorer's parallel breadth-first
// search (explore_options::threads; proofs/explorer.md, "Every core").
//
// Opt-in: include it in the translation unit that configures the explorer and link oneTBB (CMake
// `find_package(TBB)`, target TBB::tbb; Debian libtbb-dev). The tasks run in a task arena of exactly
// `threads` slots, so the worker index (the slot) is below `threads`; TBB's work stealing balances chunks
// whose states have very different numbers of successors.
#pragma once

#include <cstddef>     // std::size_t
#include <functional>  // std::function
#include <memory>      // std::shared_ptr
#include <stdexcept>   // std::invalid_argument

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "wsan/run/explorer_model.hpp"  // explore_executor

namespace wsan {

/// An executor running on `threads` threads (the calling thread among them).
inline explore_executor tbb_executor(unsigned threads) {
  if (threads == 0) throw std::invalid_argument("tbb_executor: threads must be at least 1");
  auto arena = std::make_shared<tbb::task_arena>(int(threads));
  return [arena, threads](std::size_t tasks, const std::function<void(std::size_t, unsigned)>& task) {
    arena->execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tasks), [&](const tbb::blocked_range<std::size_t>& range) {
        const int slot = tbb::this_task_arena::current_thread_index();
        if (slot < 0 || unsigned(slot) >= threads) throw std::logic_error("tbb_executor: a task ran outside the arena's slots");
        for (std::size_t i = range.begin(); i != range.end(); ++i) task(i, unsigned(slot));
      });
    });
  };
}

}  // namespace wsan
