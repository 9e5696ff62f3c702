#pragma once
// The symbolic model of a robot (FK, Jacobian, M, G or tau) as LaTeX, C or text: generated with
// GiNaC on a worker thread, with progress and Cancel, shown and exported. Closing the dialog
// cancels a generation in progress.

#include "model/robot.hpp"

#include <QDialog>
#include <QFutureWatcher>
#include <QTimer>

#include <atomic>
#include <memory>

class QCheckBox;
class QComboBox;
class QLabel;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;

namespace ms {
namespace ui {

/// What a background generation produces: the model in all three formats.
struct SymbolicOutput {
  QString latex, c, text;
  QString error; ///< non-empty when generation failed
  bool cancelled = false;
  double seconds = 0.0;
  qulonglong terms = 0;
};

class SymbolicDialog : public QDialog {
  Q_OBJECT
public:
  explicit SymbolicDialog(const Robot& robot, QWidget* parent = nullptr);
  ~SymbolicDialog() override;

  /// Starts generating the chosen quantity; a running generation is cancelled first.
  void generate();
  void cancel();
  bool busy() const { return m_watcher.isRunning(); }
  /// The status line ("Generated in …", "Cancelled.", …).
  QString statusText() const;
  /// The text shown (in the chosen format).
  QString shownText() const;
  /// Chooses the quantity ("fk", "jacobian", "mass", "gravity", "tau") and format ("latex", "c",
  /// "text").
  void choose(const QString& what, const QString& format, bool symbolicConstants = false);
  /// Writes the shown text atomically; false (with the reason) on failure.
  bool exportTo(const QString& path, QString* error = nullptr) const;

signals:
  void generated(); ///< a generation ended (done, failed or cancelled)

protected:
  void closeEvent(QCloseEvent* event) override;

private:
  void onFinished();
  void showOutput();

  Robot m_robot;
  QComboBox* m_what;
  QComboBox* m_format;
  QCheckBox* m_constants;
  QPushButton* m_generate;
  QPushButton* m_cancel;
  QPushButton* m_export;
  QProgressBar* m_progress;
  QLabel* m_status;
  QPlainTextEdit* m_text;
  QTimer m_poll; ///< reads the worker's progress ten times a second
  std::shared_ptr<std::atomic<bool>> m_cancelFlag;
  std::shared_ptr<std::atomic<int>> m_permille;
  QFutureWatcher<std::shared_ptr<const SymbolicOutput>> m_watcher;
  std::shared_ptr<const SymbolicOutput> m_output;
};

} // namespace ui
} // namespace ms
