#pragma once
/// \file
/// Stop and pause flags shared between the thread that runs a search and the threads that
/// steer it (a user interface, a signal handler). Searches look at them between evaluations.

#include <atomic>
#include <chrono>
#include <thread>

namespace ms {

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
