#include "ui/analysis/analysis_runner.hpp"
#include "ui/analysis/analysis_settings.hpp"

#include <QtConcurrent/QtConcurrent>

namespace ms {
namespace ui {

AnalysisRunner::AnalysisRunner(QObject* parent) : QObject(parent) {
  connect(&m_watcher, &QFutureWatcher<std::shared_ptr<const AnalysisResult>>::finished, this,
          [this] {
            const auto result = m_watcher.result();
            if (m_pendingRequest) {
              launch(); // a newer edit arrived meanwhile: this result is stale
              return;
            }
            if (result->generation == m_generation) emit finished(result);
          });
}

AnalysisRunner::~AnalysisRunner() {
  *m_cancel = true; // an analysis of many waypoints stops within one instead of running to its end
  m_watcher.waitForFinished();
}

bool AnalysisRunner::busy() const {
  return m_watcher.isRunning() || m_pendingRequest;
}

void AnalysisRunner::request(const Robot& robot, const Task& task) {
  ++m_generation;
  m_pendingRobot = robot;
  m_pendingTask = task;
  m_pendingRequest = true;
  if (!m_watcher.isRunning()) launch();
  else *m_cancel = true; // the running analysis is stale: the finished handler launches this one
}

void AnalysisRunner::launch() {
  m_pendingRequest = false;
  auto job = std::make_shared<AnalysisResult>();
  job->generation = m_generation;
  job->robot = m_pendingRobot;
  job->task = m_pendingTask;
  emit started();
  m_cancel = std::make_shared<std::atomic<bool>>(false);
  AnalysisOptions options = windowAnalysisOptions();
  options.cancel = m_cancel.get();
  m_watcher.setFuture(QtConcurrent::run([job, options, cancel = m_cancel]() -> std::shared_ptr<const AnalysisResult> {
    try {
      if (!job->task.waypoints.empty())
        job->analysis = analyzeTask(job->robot, job->task, options);
    } catch (const std::exception& e) {
      job->error = QString::fromStdString(e.what());
    }
    return job;
  }));
}

} // namespace ui
} // namespace ms
