#pragma once
/// \file
/// A run's per-generation history, kept to a bounded size however long the run.
///
/// The history holds the reports of the generations that are multiples of a stride s, and the
/// latest report. s is the smallest power of two for which that is at most kMaxHistoryKept
/// reports: a run of up to kMaxHistoryKept generations keeps every one; a longer run keeps
/// every second, then every fourth, ... generation, spread evenly over the whole run. Which
/// generations are kept depends only on how many have run, so two holders of the same reports
/// (a run and the window that plots it, a run and its continuation) keep the same ones.
///
/// `Report` has an `int generation` member; reports are appended in increasing generation order.

#include <cstddef>
#include <vector>

namespace ms {

/// At most this many reports are kept (the latest one included).
constexpr std::size_t kMaxHistoryKept = 2000;

/// The stride of the kept generations once generations 0 .. `last` have run (a power of two).
constexpr long historyStride(long last, std::size_t limit = kMaxHistoryKept) {
  long s = 1;
  // Multiples of s in [0, last], plus the latest when it is not one of them.
  while (last / s + 1 + (last % s != 0 ? 1 : 0) > static_cast<long>(limit))
    s *= 2;
  return s;
}

/// Appends `report` and drops what the stride no longer keeps (amortised O(1)).
template <class Report>
void appendThinned(std::vector<Report>& history, Report report,
                   std::size_t limit = kMaxHistoryKept) {
  const long s = historyStride(report.generation, limit);
  // The previous latest report stays only if it is on the stride.
  if (!history.empty() && history.back().generation % s != 0) history.pop_back();
  if (history.size() >= 2 && history[1].generation % s != 0) {
    // The stride has just doubled (the kept generations are the multiples of the old stride,
    // the first of them the old stride itself): keep the multiples of the new one.
    std::size_t kept = 0;
    for (Report& r : history)
      if (r.generation % s == 0) history[kept++] = std::move(r);
    history.resize(kept);
  }
  history.push_back(std::move(report));
}

/// How many generations the history covers (its latest report's generation + 1; 0 if empty).
template <class Report>
int generationsRun(const std::vector<Report>& history) {
  return history.empty() ? 0 : history.back().generation + 1;
}

} // namespace ms
