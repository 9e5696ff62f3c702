#pragma once
/// \file
/// Stop and pause flags shared between the thread that runs a search and the threads that
/// steer it (a user interface, a signal handler). Searches look at them between evaluations.

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

namespace ms {

/// Thrown by a computation (task analysis, trajectory planning) whose cancel flag was raised:
/// its caller no longer wants the answer (a window closing, a newer edit).
class Cancelled : public std::runtime_error {
public:
  Cancelled() : std::runtime_error("cancelled") {}
};

/// Throws Cancelled when `flag` is set (a null flag never is).
inline void throwIfCancelled(const std::atomic<bool>* flag) {
  if (flag && flag->load(std::memory_order_relaxed)) throw Cancelled();
}

struct StopPause {
  std::atomic<bool> stop{false};
  std::atomic<bool> pause{false};

  /// Blocks while paused (polling every 5 ms); returns false when the search is to stop.
  bool waitWhilePaused() const {
    while (pause.load() && !stop.load())
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return !stop.load();
  }
};

} // namespace ms
