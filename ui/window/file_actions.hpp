#pragma once
// The main window's file actions: new, open, save, save as, revert, the recent files (and the
// robot each showed last), the per-instance autosave and the recovery of an instance that did
// not end cleanly. They act on the window's ProjectDocument; the window gives the hooks of
// what else must happen (a running design run finishes or is recorded first) and where
// messages go.

#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <functional>

class QMenu;
class QWidget;

namespace ms {
namespace ui {

class ProjectDocument;

class FileActions : public QObject {
  Q_OBJECT
public:
  struct Hooks {
    /// A running design run ends before the project changes: asking the user when `ask` (false:
    /// the user keeps it running, and the action stops).
    std::function<bool(bool ask)> finishRun;
    /// Saving during a design run records the run so far first.
    std::function<void()> recordRun;
    std::function<void(const QString&)> log;
  };

  /// `window` parents the dialogs; the autosave timer starts (each minute).
  FileActions(ProjectDocument* doc, QWidget* window, Hooks hooks);

  void newProject();
  /// Opens a project file; on failure shows why and keeps the current project.
  bool openFile(const QString& path);
  void open();
  /// Saves to path; on failure shows why (the previous file is untouched).
  bool saveTo(const QString& path);
  bool save();
  bool saveAs();
  void revert();
  /// Before the project is closed: finishes a running run and offers to save; false to cancel.
  bool maybeSave();

  /// Batch use (a screenshot from the command line): what would be a message box goes to
  /// stderr instead, so that nothing waits for a click.
  void setBatch(bool batch) { m_batch = batch; }

  /// The File menu's Open Recent, filled now and as files are opened and saved.
  void setRecentMenu(QMenu* menu);
  /// Remembers the robot the current file shows, so that reopening it shows it again.
  void rememberCurrentRobot();

  /// Where the autosave of the current session goes.
  static QString autosavePath();
  /// Autosaves of instances that no longer run, newest first.
  static QStringList orphanedAutosaves();
  /// Writes the autosave now if the project has unsaved changes.
  void autosave();
  /// Offers to recover the newest autosave left by an instance that did not end cleanly (each
  /// running instance has its own); the recovered work is tied to its file again and marked
  /// modified. Removes the orphaned autosaves. True when something was recovered.
  bool offerRecovery();

private:
  void addRecent(const QString& path);
  void updateRecentMenu();

  ProjectDocument* m_doc;
  QWidget* m_window;
  Hooks m_hooks;
  QMenu* m_recentMenu = nullptr;
  bool m_batch = false;
  QTimer m_autosaveTimer;
};

} // namespace ui
} // namespace ms
