#pragma once
// The Workspace dock: samples the current robot's joint space in the background
// (workspace/workspace.hpp), shows the estimates with their 95 % intervals as they grow, draws
// the sampled cloud in the 3D view coloured by a chosen index (log scale, sections), stores the
// task region in the project (undoably), and exports the cloud and the table.

#include "ui/view3d/robot_scene.hpp" // CloudDisplay: the cloud layer's data
#include "workspace/workspace.hpp"

#include <QFutureWatcher>
#include <QTimer>
#include <QWidget>

#include <atomic>
#include <memory>
#include <optional>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSlider;
class QSpinBox;
class QTableWidget;

namespace ms {
namespace ui {

class ProjectDocument;

class WorkspacePanel : public QWidget {
  Q_OBJECT
public:
  explicit WorkspacePanel(ProjectDocument* doc, QWidget* parent = nullptr);
  ~WorkspacePanel() override; ///< stops a running analysis and waits for it

  /// Starts an analysis of the current robot with the panel's settings; false (and a message)
  /// when it cannot start: no robot, a bad region, a prismatic joint without limits, ...
  bool start();
  /// Asks a running analysis to stop; it ends within a few milliseconds with what it has.
  void stop();
  bool running() const;
  /// The latest estimates (a snapshot while running, the final result after), if any.
  const WorkspaceResult* result() const { return m_result.get(); }
  /// The region the panel's settings name now; nullopt for the whole workspace. Throws
  /// std::invalid_argument with the reason for a bad custom region.
  std::optional<WorkspaceRegion> chosenRegion() const;

  /// Writes the cloud (.csv or .vtp by the suffix) or the table (.csv, .md, .tex, else text).
  bool exportCloud(const QString& path, QString* error) const;
  bool exportTable(const QString& path, QString* error) const;

signals:
  void runningChanged(bool running);
  /// New estimates are shown (each snapshot and the final result).
  void updated();
  void message(const QString& text);
  /// Scene data for the 3D view (the main window routes it): the cloud as the panel's
  /// settings show it, or none; and, once per run, its first shown estimates to be framed.
  void cloudChanged(const ms::WorkspaceCloud& cloud, const ms::ui::CloudDisplay& display);
  void cloudCleared();
  void frameRequested();

private:
  struct Outcome {
    std::shared_ptr<const WorkspaceResult> result;
    QString error;
  };
  void showResult(std::shared_ptr<const WorkspaceResult> result);
  void redrawCloud();
  void updateSection();
  void updateRegionControls();
  void storeRegion();
  void clearRegion();

  ProjectDocument* m_doc;
  QSpinBox* m_samples = nullptr;
  QSpinBox* m_replicas = nullptr;
  QSpinBox* m_seed = nullptr;
  QComboBox* m_rows = nullptr;
  QComboBox* m_region = nullptr;
  QLineEdit* m_customRegion = nullptr;
  QPushButton* m_storeRegion = nullptr;
  QPushButton* m_clearRegion = nullptr;
  QPushButton* m_start = nullptr;
  QPushButton* m_stop = nullptr;
  QProgressBar* m_progress = nullptr;
  QLabel* m_status = nullptr;
  QTableWidget* m_table = nullptr;
  QCheckBox* m_show = nullptr;
  QComboBox* m_colourBy = nullptr;
  QCheckBox* m_log = nullptr;
  QComboBox* m_sectionAxis = nullptr;
  QSlider* m_sectionAt = nullptr;
  QLabel* m_sectionLabel = nullptr;
  QPushButton* m_exportCloud = nullptr;
  QPushButton* m_exportTable = nullptr;

  std::shared_ptr<const WorkspaceResult> m_result;
  std::shared_ptr<StopPause> m_control;
  std::shared_ptr<std::atomic<long>> m_done;
  long m_total = 0;
  quint64 m_generation = 0;
  quint64 m_framedGeneration = 0; ///< the run whose cloud the camera was last fitted to
  QTimer m_progressTimer;
  QFutureWatcher<Outcome> m_watcher;
};

} // namespace ui
} // namespace ms
