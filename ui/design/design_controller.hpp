#pragma once
// Runs the core's design service (design/design_service.hpp) on a worker QThread and reports to
// the UI thread. The core calls back once per generation on the worker; the controller forwards
// the reports in batches as queued signals, at most every 50 ms, so the UI thread never does
// more than draw them. Pause and Stop act within one evaluation for every algorithm; the best
// design is never lost.

#include "design/design_service.hpp"

#include <QElapsedTimer>
#include <QObject>
#include <QVector>

#include <memory>
#include <mutex>
#include <optional>

class QThread;

namespace ms {
namespace ui {

class DesignController : public QObject {
  Q_OBJECT
public:
  explicit DesignController(QObject* parent = nullptr);
  /// Stops a running run and waits for its thread.
  ~DesignController() override;

  /// Starts a run of `settings` from `templ` on `task`; `resume` (EvoNorm) continues a run from
  /// its checkpoint up to settings.generations. Returns false, with the reason in lastError(),
  /// when a run is active or the input cannot be optimised.
  bool start(const DesignSettings& settings, const Robot& templ, const Task& task, int threads,
             const std::optional<DesignCheckpoint>& resume = std::nullopt);
  void pause();
  void resume();
  /// Asks the run to stop; finished() follows within about one individual's evaluation.
  void stop();
  /// Waits up to `ms` for the worker to end; true when no run is active afterwards.
  bool wait(int ms);

  bool running() const { return m_thread != nullptr; }
  bool paused() const;
  QString lastError() const { return m_error; }
  /// Designs evaluated per second, over the last batch of reports (a pause not counted).
  double evaluationsPerSecond() const { return m_rate; }
  /// Seconds this run has been running, its pauses not counted.
  double activeSeconds() const;

  /// The run so far (or the finished run): settings, the reports received, the best design
  /// and, for EvoNorm, the checkpoint of the last finished generation.
  DesignRun snapshot() const;
  /// Reports received so far (UI side), oldest first.
  const std::vector<GenerationReport>& history() const { return m_history; }
  bool hasRun() const { return !m_history.empty(); }
  /// The best design so far (empty before the first report).
  Eigen::VectorXd bestDesign() const;
  const DesignSettings& settings() const { return m_settings; }
  /// Forgets the last run (not while one is active).
  void reset();
  /// The template and task of the current (or last) run.
  const Robot& templateRobot() const { return m_template; }
  const Task& task() const { return m_task; }

signals:
  /// Reports of generations finished since the last batch, oldest first (queued).
  void reports(const QVector<ms::GenerationReport>& batch);
  /// The run ended: completed, or stopped when `stopped`. snapshot() holds the result.
  void finished(bool stopped);
  /// The run could not go on (an exception in the core); the reports so far are kept.
  void failed(const QString& message);

  /// Internal: a batch is waiting (emitted on the worker thread).
  void batchReady();

private:
  void deliver();
  void onThreadFinished();

  DesignSettings m_settings;
  Robot m_template;
  Task m_task;
  QThread* m_thread = nullptr;
  quint64 m_serial = 0; // of the current run
  std::shared_ptr<DesignService> m_service; // of the current (or last) run
  QString m_error;

  mutable std::mutex m_mutex; // guards m_pending, m_result, m_workerError
  QVector<GenerationReport> m_pending;
  std::optional<DesignRun> m_result;
  QString m_workerError;
  QElapsedTimer m_sinceBatch; // worker side: time since the last batchReady

  std::vector<GenerationReport> m_history; // UI side: every report received
  double m_rate = 0.0;
  long m_rateEvaluations = 0;
  QElapsedTimer m_rateClock;
  QElapsedTimer m_runClock;   // since start()
  QElapsedTimer m_pauseClock; // since the current pause began
  qint64 m_pausedMs = 0;      // in pauses that have ended
};

} // namespace ui
} // namespace ms

Q_DECLARE_METATYPE(ms::GenerationReport)
