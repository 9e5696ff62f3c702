#include "ui/design_controller.hpp"

#include "analysis/task_analysis.hpp"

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
    m_control->stop = true;
    m_control->pause = false;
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
  const DesignSpace space = settings.space(templ);
  try {
    requireAlgorithmName(settings.algorithm);
    requireRunnable(space, task);
    if (resume && settings.algorithm != "evonorm")
      throw std::invalid_argument("only EvoNorm runs can be continued");
    if (resume && static_cast<int>(resume->history.size()) >= settings.generations)
      throw std::invalid_argument("the run already has " + std::to_string(resume->history.size()) +
                                  " generations; raise Generations to continue it");
  } catch (const std::exception& e) {
    m_error = QString::fromStdString(e.what());
    return false;
  }
  m_settings = settings;
  m_template = templ;
  m_task = task;
  m_history = resume ? resume->history : std::vector<GenerationReport>{};
  m_resumedFrom = resume;
  m_result.reset();
  m_workerError.clear();
  m_pending.clear();
  m_rate = 0.0;
  m_rateEvaluations = m_history.empty() ? 0 : m_history.back().evaluations;
  m_rateClock.start();
  m_control = std::make_unique<RunControl>();
  m_control->keepCheckpoint = settings.algorithm == "evonorm";

  DesignOptions options = settings.options();
  options.threads = threads;
  RunControl* control = m_control.get();
  m_sinceBatch.start();
  m_thread = QThread::create([this, space, task, options, control, resume,
                              algorithm = settings.algorithm]() mutable {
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
      // Mixed translation and rotation rows need a characteristic length: the template's
      // (the one the analysis uses), as the command line does.
      for (const Waypoint& w : task.waypoints)
        if (needsCharacteristicLength(w.constrained)) {
          options.characteristicLength = analyzeTask(space.robot, task).characteristicLength;
          break;
        }
      DesignResult result =
          algorithm == "nsga2"   ? optimizeDesignNsga2(space, task, options, onGeneration, control)
          : algorithm == "cmaes" ? optimizeDesignCmaes(space, task, options, onGeneration, control)
                                 : optimizeDesign(space, task, options, onGeneration, control,
                                                  resume ? &*resume : nullptr);
      std::lock_guard<std::mutex> lock(m_mutex);
      m_result = std::move(result);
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
  if (m_control) m_control->pause = true;
}

void DesignController::resume() {
  if (m_control) m_control->pause = false;
}

bool DesignController::paused() const {
  return m_thread && m_control && m_control->pause.load();
}

void DesignController::stop() {
  if (!m_control) return;
  m_control->stop = true;
  m_control->pause = false;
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
    m_history.push_back(r);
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
  m_resumedFrom.reset();
  m_control.reset();
  m_template = Robot{};
  m_task = Task{};
  m_settings = DesignSettings{};
  std::lock_guard<std::mutex> lock(m_mutex);
  m_result.reset();
  m_pending.clear();
}

DesignRun DesignController::snapshot() const {
  DesignRun run;
  run.settings = m_settings;
  run.settings.parameters = m_settings.space(m_template).parameters;
  run.history = m_history;
  std::lock_guard<std::mutex> lock(m_mutex);
  if (m_result) {
    run.stopped = m_result->stopped;
    run.bestFitness = m_result->bestFitness;
    run.best = m_result->best;
    run.bestDesign = m_result->bestDesign;
    run.history = m_result->history;
    run.pareto = m_result->pareto;
    if (m_settings.algorithm == "evonorm") run.checkpoint = m_result->checkpoint;
  } else {
    run.stopped = true; // not finished (yet)
    if (!m_history.empty()) {
      run.bestFitness = m_history.back().bestFitness;
      run.best = m_history.back().best;
      run.bestDesign = m_history.back().bestDesign;
      run.pareto = m_history.back().pareto;
    }
    if (m_control && m_control->keepCheckpoint) {
      // The checkpoint may be a generation or two ahead of the reports received: the run is
      // written as the checkpoint has it, so that it continues exactly.
      std::optional<DesignCheckpoint> latest = m_control->latestCheckpoint();
      if (!latest) latest = m_resumedFrom;
      if (latest) {
        run.history = latest->history;
        run.bestFitness = latest->bestFitness;
        run.best = latest->best;
        run.bestDesign = latest->bestDesign;
        run.checkpoint = std::move(latest);
      }
    }
  }
  return run;
}

} // namespace ui
} // namespace ms
