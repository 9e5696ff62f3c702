#include "ui/window/file_actions.hpp"

#include "ui/common/file_dialogs.hpp"
#include "ui/common/project_document.hpp"

#include "io/atomic_file.hpp"
#include "io/project_file.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QStandardPaths>

#include <algorithm>
#include <csignal>
#include <cstdio>

namespace ms {
namespace ui {
namespace {

constexpr int kMaxRecent = 8;

/// A string as JSON text (quotes and backslashes escaped), and back ("" for anything else).
std::string jsonString(const QString& text) {
  const QByteArray array = QJsonDocument(QJsonArray{text}).toJson(QJsonDocument::Compact);
  return array.mid(1, array.size() - 2).toStdString(); // without the brackets
}

QString fromJsonString(const std::string& json) {
  const QJsonDocument d = QJsonDocument::fromJson(QByteArray::fromStdString("[" + json + "]"));
  return d.isArray() && !d.array().isEmpty() ? d.array().first().toString() : QString();
}

} // namespace

FileActions::FileActions(ProjectDocument* doc, QWidget* window, Hooks hooks)
    : QObject(window), m_doc(doc), m_window(window), m_hooks(std::move(hooks)) {
  m_autosaveTimer.setInterval(60 * 1000);
  connect(&m_autosaveTimer, &QTimer::timeout, this, &FileActions::autosave);
  m_autosaveTimer.start();
}

void FileActions::setRecentMenu(QMenu* menu) {
  m_recentMenu = menu;
  updateRecentMenu();
}

void FileActions::newProject() {
  m_hooks.finishRun(false);
  Project p;
  try {
    QFile f(":/presets/thesis-a-angular-3dof.json");
    if (f.open(QIODevice::ReadOnly)) p = parseProject(f.readAll().toStdString(), "preset");
  } catch (const std::exception&) {
  }
  m_doc->reset(std::move(p), QString());
}

namespace {

/// One name per file, however it was named (relative, through "..", a symbolic link).
QString canonical(const QString& path) {
  const QFileInfo info(path);
  const QString c = info.canonicalFilePath();
  return c.isEmpty() ? info.absoluteFilePath() : c;
}

} // namespace

bool FileActions::openFile(const QString& path) {
  // The menus ask first (maybeSave); any other way here still never leaves a run behind that
  // would write into the next project.
  m_hooks.finishRun(false);
  // Read before loading: loading shows the first robot, and that is remembered at once.
  const QString shown =
      QSettings().value("currentRobots").toMap().value(canonical(path)).toString();
  try {
    m_doc->load(path);
  } catch (const std::exception& e) {
    if (m_batch)
      std::fprintf(stderr, "manipulator-studio: cannot open %s: %s\n", qPrintable(path), e.what());
    else
      QMessageBox::warning(m_window, tr("Cannot open project"), QString::fromStdString(e.what()));
    m_hooks.log(tr("Open failed: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  const auto& robots = m_doc->project().robots;
  for (int i = 0; i < static_cast<int>(robots.size()); ++i)
    if (QString::fromStdString(robots[static_cast<std::size_t>(i)].name) == shown)
      m_doc->setCurrentRobot(i);
  addRecent(path);
  rememberCurrentRobot();
  m_hooks.log(tr("Opened %1").arg(path));
  return true;
}

void FileActions::open() {
  if (!maybeSave()) return;
  const QString path = QFileDialog::getOpenFileName(m_window, tr("Open Project"), QString(),
                                                    tr("Manipulator Studio projects (*.json)"));
  if (!path.isEmpty()) openFile(path);
}

bool FileActions::saveTo(const QString& path) {
  // Another program (or another window) may have written the file since it was opened.
  if (path == m_doc->filePath() && m_doc->changedOnDisk() &&
      QMessageBox::warning(m_window, tr("File changed on disk"),
                           tr("%1 was changed on disk since it was opened here (by another "
                              "program or window). Overwrite those changes?")
                               .arg(path),
                           QMessageBox::Save | QMessageBox::Cancel,
                           QMessageBox::Cancel) != QMessageBox::Save) {
    m_hooks.log(tr("Not saved: %1 changed on disk").arg(path));
    return false;
  }
  // Saving during a design run writes the run so far, with the state to continue it.
  m_hooks.recordRun();
  try {
    m_doc->save(path);
  } catch (const std::exception& e) {
    QMessageBox::warning(
        m_window, tr("Cannot save project"),
        tr("%1\n\nThe previous file was not changed.").arg(QString::fromStdString(e.what())));
    m_hooks.log(tr("Save failed: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  QFile::remove(autosavePath());
  addRecent(path);
  rememberCurrentRobot();
  m_hooks.log(tr("Saved %1").arg(path));
  return true;
}

bool FileActions::save() {
  return m_doc->filePath().isEmpty() ? saveAs() : saveTo(m_doc->filePath());
}

bool FileActions::saveAs() {
  const QString path = saveFileName(m_window, tr("Save Project"), m_doc->filePath(),
                                    tr("Manipulator Studio projects (*.json)"));
  if (path.isEmpty()) return false;
  return saveTo(path);
}

void FileActions::revert() {
  if (m_doc->filePath().isEmpty()) return;
  if (QMessageBox::question(m_window, tr("Revert"), tr("Discard all changes since the last save?")) ==
      QMessageBox::Yes)
    openFile(m_doc->filePath());
}

bool FileActions::maybeSave() {
  // A running design run is stopped first (its best design goes into the project).
  if (!m_hooks.finishRun(true)) return false;
  if (!m_doc->isModified()) return true;
  const auto answer = QMessageBox::warning(
      m_window, tr("Unsaved changes"), tr("The project has unsaved changes. Save them?"),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Save) return save();
  return answer == QMessageBox::Discard;
}

void FileActions::rememberCurrentRobot() {
  const Robot* robot = m_doc->robot();
  if (m_doc->filePath().isEmpty() || !robot) return;
  // The robot each recent file showed last, so that reopening it shows that robot again.
  QSettings s;
  QVariantMap chosen = s.value("currentRobots").toMap();
  chosen[canonical(m_doc->filePath())] = QString::fromStdString(robot->name);
  const QStringList recent = s.value("recentFiles").toStringList();
  for (auto it = chosen.begin(); it != chosen.end();)
    it = recent.contains(it.key()) || it.key() == canonical(m_doc->filePath()) ? std::next(it)
                                                                              : chosen.erase(it);
  s.setValue("currentRobots", chosen);
}

void FileActions::addRecent(const QString& path) {
  QSettings s;
  QStringList recent = s.value("recentFiles").toStringList();
  const QString file = canonical(path);
  recent.erase(std::remove_if(recent.begin(), recent.end(),
                              [&](const QString& r) { return canonical(r) == file; }),
               recent.end());
  recent.prepend(file);
  while (recent.size() > kMaxRecent)
    recent.removeLast();
  s.setValue("recentFiles", recent);
  updateRecentMenu();
}

void FileActions::updateRecentMenu() {
  if (!m_recentMenu) return;
  m_recentMenu->clear();
  const QStringList recent = QSettings().value("recentFiles").toStringList();
  for (const QString& path : recent)
    m_recentMenu->addAction(path, this, [this, path] {
      if (maybeSave()) openFile(path);
    });
  m_recentMenu->setEnabled(!recent.isEmpty());
}

QString FileActions::autosavePath() {
  // One autosave per running instance, so that one instance never deletes another's.
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  QDir().mkpath(dir);
  return dir + QStringLiteral("/autosave-%1.json").arg(QCoreApplication::applicationPid());
}

QStringList FileActions::orphanedAutosaves() {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  QStringList out;
  const QFileInfoList files =
      QDir(dir).entryInfoList({"autosave-*.json", "autosave.json"}, QDir::Files, QDir::Time);
  for (const QFileInfo& f : files) {
    bool ok = false;
    const qint64 pid = f.completeBaseName().mid(9).toLongLong(&ok); // "autosave-<pid>"
    // Ours, or that of an instance that still runs, is not an orphan.
    if (ok && (pid == QCoreApplication::applicationPid() || ::kill(static_cast<pid_t>(pid), 0) == 0))
      continue;
    out << f.absoluteFilePath();
  }
  return out; // newest first
}

void FileActions::autosave() {
  if (!m_doc->isModified()) return;
  try {
    Project p = m_doc->project();
    // The project's file, absolute (an unknown top-level key holds JSON text).
    p.extra["autosave_of"] = jsonString(
        m_doc->filePath().isEmpty() ? QString() : QFileInfo(m_doc->filePath()).absoluteFilePath());
    writeFileAtomically(autosavePath().toStdString(), serializeProject(p));
  } catch (const std::exception& e) {
    m_hooks.log(tr("Autosave failed: %1").arg(QString::fromStdString(e.what())));
  }
}

bool FileActions::offerRecovery() {
  const QStringList orphans = orphanedAutosaves();
  if (orphans.isEmpty()) return false;
  const QString path = orphans.front();
  bool recovered = false;
  if (QMessageBox::question(m_window, tr("Recover"),
                            tr("Manipulator Studio did not close cleanly last time. Recover the "
                               "autosaved project?")) == QMessageBox::Yes) {
    try {
      Project p = loadProject(path.toStdString());
      // The project's own file, so that the recovered work saves back there.
      QString of;
      if (const auto it = p.extra.find("autosave_of"); it != p.extra.end()) {
        of = fromJsonString(it->second);
        p.extra.erase(it);
      }
      m_doc->resetRecovered(std::move(p), of);
      recovered = true;
      m_hooks.log(of.isEmpty() ? tr("Recovered the autosaved project; save it under a name.")
                       : tr("Recovered the autosaved changes of %1; save to keep them.").arg(of));
    } catch (const std::exception& e) {
      QMessageBox::warning(m_window, tr("Recover"), QString::fromStdString(e.what()));
    }
  }
  for (const QString& orphan : orphans)
    QFile::remove(orphan);
  return recovered;
}

} // namespace ui
} // namespace ms
