#pragma once
// Re-runs the task analysis of the current robot in the background after every edit. The UI
// thread never waits: each run works on copies, and a result that is no longer the latest
// request is dropped (latest edit wins).

#include "analysis/task_analysis.hpp"

#include <QFutureWatcher>
#include <QObject>

#include <atomic>
#include <memory>

namespace ms {
namespace ui {

struct AnalysisResult {
  quint64 generation = 0;
  Robot robot;
  Task task;
  TaskAnalysis analysis;
  QString error; ///< non-empty when the analysis could not run (invalid model, ...)
};

class AnalysisRunner : public QObject {
  Q_OBJECT
public:
  explicit AnalysisRunner(QObject* parent = nullptr);
  ~AnalysisRunner() override;

  /// Starts an analysis of robot on task; a running one is left to finish and its result dropped.
  void request(const Robot& robot, const Task& task);
  bool busy() const;
  quint64 latest() const { return m_generation; }

signals:
  void started();
  void finished(const std::shared_ptr<const ms::ui::AnalysisResult>& result);

private:
  void launch();

  quint64 m_generation = 0;
  bool m_pendingRequest = false;
  Robot m_pendingRobot;
  Task m_pendingTask;
  QFutureWatcher<std::shared_ptr<const AnalysisResult>> m_watcher;
  /// The running analysis' cancel flag (kept alive by the job that reads it).
  std::shared_ptr<std::atomic<bool>> m_cancel = std::make_shared<std::atomic<bool>>(false);
};

} // namespace ui
} // namespace ms
