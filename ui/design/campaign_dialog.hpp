#pragma once
// A design campaign's jobs (core/campaign): opened from a campaign folder, whose states it
// reads again on Refresh and every few seconds while jobs are unfinished, or from a merged
// summary folder. Each job's state, progress and best design's values in a sortable table, the
// best finished value of each column in bold; the chosen finished jobs' designs go into the
// project and the Comparison dock (MainWindow does that on addRequested()).

#include "campaign/campaign_merge.hpp"

#include <QDialog>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

class QLabel;
class QPushButton;
class QTableWidget;
class QTimer;

namespace ms {
namespace ui {

class CampaignDialog : public QDialog {
  Q_OBJECT
public:
  explicit CampaignDialog(QWidget* parent = nullptr);

  /// Opens a campaign folder (with manifest.json) or a merged summary folder (with
  /// summary.json); false with `error` saying why when it is neither or cannot be read.
  bool open(const QString& folder, QString* error);
  /// Reads a campaign folder's job states again (nothing for a summary).
  void refresh();

  const CampaignSummary& summary() const { return m_summary; }
  /// The counts line above the table ("300 jobs: 280 finished, ...").
  QString statusText() const;
  /// Selects the rows of these jobs (the others unselected).
  void selectJobs(const QStringList& jobs);

  /// A finished job's designed robot, named after the job, and the task it was designed for.
  struct Chosen {
    Robot robot;
    std::optional<Task> task;
  };
  /// The selected finished jobs' designs, in table order.
  std::vector<Chosen> chosenDesigns() const;

signals:
  /// "Add to Project and Compare" was pressed with chosenDesigns() not empty.
  void addRequested();

private:
  void fill();
  void updateButtons();

  QString m_folder;
  bool m_live = false; // a campaign folder (true) or a summary (false)
  CampaignPlan m_plan;
  CampaignSummary m_summary;
  QLabel* m_status = nullptr;
  QTableWidget* m_table = nullptr;
  QPushButton* m_refresh = nullptr;
  QPushButton* m_add = nullptr;
  QTimer* m_timer = nullptr;
};

} // namespace ui
} // namespace ms
