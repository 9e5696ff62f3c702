#pragma once
/// \file
/// A fixed set of evaluation threads for population-based searches: the calling thread and
/// `threads - 1` helpers that live as long as the pool (starting threads for every generation
/// costs about 5 % of a 100 x 500 design run). A batch of n items is shared out item by item;
/// which thread evaluates an item never changes its result, because each item's result goes to
/// its own slot and each item seeds its own random stream.

#include "search/run_control.hpp"

#include <barrier>
#include <functional>
#include <thread>
#include <vector>

namespace ms {

class WorkerPool {
public:
  /// threadCount(threads) threads. When the system refuses to start a thread, the pool works
  /// with the threads it has (at least the calling one).
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Threads that evaluate, the calling one included.
  int size() const { return static_cast<int>(m_helpers.size()) + 1; }

  /// Calls task(worker, item) for every item in [0, n), worker in [0, size()). With `control`,
  /// each item first waits while paused; once stop is set no further item starts and run()
  /// returns false (the batch is incomplete). Exceptions from task are rethrown here, after
  /// every thread has finished the batch.
  bool run(int n, const std::function<void(int worker, int item)>& task,
           const StopPause* control = nullptr);

private:
  void work(int worker);

  std::vector<std::thread> m_helpers;
  std::barrier<> m_begin, m_finish;
  bool m_quit = false;
  // The current batch, set by run() before the begin barrier.
  const std::function<void(int, int)>* m_task = nullptr;
  const StopPause* m_control = nullptr;
  int m_items = 0;
  std::atomic<int> m_next{0};
  std::atomic<bool> m_stopped{false};
  std::exception_ptr m_error;
  std::atomic<bool> m_failed{false};
};

/// The most evaluation threads a pool starts per hardware thread.
inline constexpr int kMaxThreadsPerCore = 4;

/// `threads` <= 0: the hardware threads (at least 1); otherwise `threads`, but at most
/// kMaxThreadsPerCore per hardware thread.
int threadCount(int threads);

} // namespace ms
