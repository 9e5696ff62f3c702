#include "ui/design/design_controller.hpp"

#include "ui/common/problem_text.hpp"

#include <QThread>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

#include <exception>

namespace ms {
namespace ui {

namespace {
constexpr int kBatchMilliseconds = 50; // at most ~20 batches a second
} // namespace

DesignController::DesignController(QObject* parent) : QObject(parent) {
  qRegisterMetaType<ms::GenerationReport>();
  qRegisterMetaType<QVector<ms::GenerationReport>>();
  connect(this, &DesignController::batchReady, this, &DesignController::deliver,
          Qt::QueuedConnection);
}

DesignController::~DesignController() {
  if (m_thread) {
    m_service->stop();
    m_thread->wait();
    delete m_thread;
  }
}

bool DesignController::start(const DesignSettings& settings, const Robot& templ, const Task& task,
                             int threads, const std::optional<DesignCheckpoint>& resume) {
  m_error.clear();
  if (m_thread) {
    m_error = tr("A design run is already active.");
    return false;
  }
  DesignJob job;
  job.settings = settings;
  job.templ = templ;
  job.task = task;
  job.threads = threads;
  job.resume = resume;
  std::shared_ptr<DesignService> service;
  try {
    service = std::make_shared<DesignService>(std::move(job));
  } catch (const ValidationError& e) {
    m_error = problemsText(e.problems());
    return false;
  } catch (const std::exception& e) {
    m_error = QString::fromStdString(e.what());
    return false;
  }
  m_service = service;
  m_settings = settings;
  m_template = templ;
  m_task = task;
  m_history = resume ? resume->history : std::vector<GenerationReport>{};
  m_result.reset();
  m_workerError.clear();
  m_pending.clear();
  m_rate = 0.0;
  m_rateEvaluations = m_history.empty() ? 0 : m_history.back().evaluations;
  m_rateClock.start();
  m_runClock.start();
  m_pausedMs = 0;

  m_sinceBatch.start();
  m_thread = QThread::create([this, service]() {
    auto onGeneration = [this](const GenerationReport& r) {
      bool ready = false;
      {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_pending.push_back(r);
        if (m_sinceBatch.elapsed() >= kBatchMilliseconds || r.generation + 1 == r.generations) {
          m_sinceBatch.restart();
          ready = true;
        }
      }
      if (ready) emit batchReady();
    };
#ifdef __linux__
    // Below the UI in the scheduler: the evaluation threads the optimiser starts from here
    // inherit this nice value, so drawing the plots and the 3D view is never starved.
    setpriority(PRIO_PROCESS, static_cast<id_t>(::syscall(SYS_gettid)), 10);
#endif
    try {
      DesignRun run = service->run(onGeneration);
      std::lock_guard<std::mutex> lock(m_mutex);
      m_result = std::move(run);
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(m_mutex);
      m_workerError = QString::fromStdString(e.what());
    }
  });
  const quint64 serial = ++m_serial;
  connect(m_thread, &QThread::finished, this, [this, serial] {
    if (serial == m_serial) onThreadFinished(); // not a late signal of an earlier run
  });
  m_thread->start(QThread::LowPriority);
  return true;
}

void DesignController::pause() {
  if (!m_thread || !m_service || m_service->paused()) return;
  m_service->pause();
  m_pauseClock.start();
}

void DesignController::resume() {
  if (!m_service || !m_service->paused()) return;
  m_service->resume();
  m_pausedMs += m_pauseClock.elapsed();
  m_rateClock.restart(); // the rate counts from here, not over the pause
}

double DesignController::activeSeconds() const {
  if (!m_runClock.isValid()) return 0.0;
  const qint64 pausing = paused() && m_pauseClock.isValid() ? m_pauseClock.elapsed() : 0;
  return static_cast<double>(m_runClock.elapsed() - m_pausedMs - pausing) / 1000.0;
}

bool DesignController::paused() const {
  return m_thread && m_service && m_service->paused();
}

void DesignController::stop() {
  if (m_service) m_service->stop();
}

bool DesignController::wait(int ms) {
  if (!m_thread) return true;
  if (!m_thread->wait(QDeadlineTimer(ms))) return false;
  onThreadFinished();
  return true;
}

void DesignController::deliver() {
  QVector<GenerationReport> batch;
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    batch.swap(m_pending);
  }
  if (batch.isEmpty()) return;
  for (const GenerationReport& r : batch)
    appendToHistory(m_history, r);
  const double seconds = static_cast<double>(m_rateClock.restart()) / 1000.0;
  const long evaluations = batch.back().evaluations;
  if (seconds > 0) m_rate = static_cast<double>(evaluations - m_rateEvaluations) / seconds;
  m_rateEvaluations = evaluations;
  emit reports(batch);
}

void DesignController::onThreadFinished() {
  if (!m_thread) return; // already handled (wait() and the finished signal both come here)
  m_thread->wait();
  m_thread->deleteLater();
  m_thread = nullptr;
  deliver(); // the last reports, before finished()
  QString error;
  bool stopped = false;
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    error = m_workerError;
    if (m_result) stopped = m_result->stopped;
  }
  if (!error.isEmpty())
    emit failed(error);
  else
    emit finished(stopped);
}

Eigen::VectorXd DesignController::bestDesign() const {
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_result) return m_result->bestDesign;
  }
  return m_history.empty() ? Eigen::VectorXd() : m_history.back().bestDesign;
}

void DesignController::reset() {
  if (m_thread) return;
  m_history.clear();
  m_service.reset();
  m_template = Robot{};
  m_task = Task{};
  m_settings = DesignSettings{};
  std::lock_guard<std::mutex> lock(m_mutex);
  m_result.reset();
  m_pending.clear();
}

DesignRun DesignController::snapshot() const {
  if (!m_service) {
    DesignRun run;
    run.settings = m_settings;
    return run;
  }
  return m_service->snapshot();
}

} // namespace ui
} // namespace ms
