#include "search/worker_pool.hpp"

#include <system_error>

namespace ms {

int threadCount(int threads) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (threads <= 0) return cores;
  // More evaluation threads than a few per core only cost memory (8 MiB of stack each).
  return std::min(threads, kMaxThreadsPerCore * cores);
}

WorkerPool::WorkerPool(int threads)
    : m_begin(threadCount(threads)), m_finish(threadCount(threads)) {
  const int wanted = threadCount(threads);
  for (int t = 1; t < wanted; ++t) {
    try {
      m_helpers.emplace_back([this, t] {
        for (;;) {
          m_begin.arrive_and_wait();
          if (m_quit) return;
          work(t);
          m_finish.arrive_and_wait();
        }
      });
    } catch (const std::system_error&) {
      // No more threads (a process or memory limit): the barriers expect `wanted` threads, so
      // the ones that could not start are dropped from both, once each.
      for (int missing = t; missing < wanted; ++missing) {
        m_begin.arrive_and_drop();
        m_finish.arrive_and_drop();
      }
      break;
    }
  }
}

WorkerPool::~WorkerPool() {
  if (m_helpers.empty()) return;
  m_quit = true;
  m_begin.arrive_and_wait();
  for (std::thread& t : m_helpers)
    t.join();
}

void WorkerPool::work(int worker) {
  for (int i = m_next++; i < m_items; i = m_next++) {
    if (m_failed.load()) return;
    if (m_control && !m_control->waitWhilePaused()) {
      m_stopped = true;
      return;
    }
    try {
      (*m_task)(worker, i);
    } catch (...) {
      if (!m_failed.exchange(true)) m_error = std::current_exception();
      return;
    }
  }
}

bool WorkerPool::run(int n, const std::function<void(int, int)>& task, const StopPause* control) {
  m_task = &task;
  m_control = control;
  m_items = n;
  m_next = 0;
  m_stopped = false;
  m_failed = false;
  m_error = nullptr;
  if (!m_helpers.empty()) m_begin.arrive_and_wait();
  work(0);
  if (!m_helpers.empty()) m_finish.arrive_and_wait();
  m_task = nullptr;
  if (m_error) std::rethrow_exception(m_error);
  return !m_stopped.load();
}

} // namespace ms
