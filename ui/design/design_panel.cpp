#include "ui/design/design_panel.hpp"
#include "ui/common/file_dialogs.hpp"

#include "design/design_fields.hpp"
#include "design/design_request.hpp"
#include "ik/ik_solver.hpp"
#include "io/drive_catalogue.hpp"
#include "io/structure_export.hpp"
#include "model/validation.hpp"
#include "ui/analysis/analysis_model.hpp"
#include "ui/design/design_plots.hpp"
#include "ui/design/design_tables.hpp"
#include "ui/design/run_history.hpp"
#include "ui/design/settings_form.hpp"
#include "ui/design/structure_tab.hpp"
#include "ui/common/live_plot.hpp"
#include "ui/common/project_document.hpp"
#include "ui/common/units.hpp"

#include <QCoreApplication>
#include <QCheckBox>
#include <QColor>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace ms {
namespace ui {

namespace {

/// The bundled drive catalogue, shared by every run that sizes drives.

constexpr int kShowEveryMilliseconds = 500; // the 3D view follows the best design at most 2/s


} // namespace

DesignPanel::DesignPanel(ProjectDocument* doc, QWidget* parent) : QWidget(parent), m_doc(doc) {
  setObjectName("designPanel");
  buildUi();
  connect(&m_controller, &DesignController::reports, this, &DesignPanel::appendReports);
  connect(&m_controller, &DesignController::finished, this, &DesignPanel::onFinished);
  connect(&m_controller, &DesignController::failed, this, [this](const QString& m) {
    m_status->setText(tr("The run failed: %1").arg(m));
    emit message(tr("Design run failed: %1").arg(m));
    updateButtons();
    emit runningChanged(false);
  });
  connect(doc, &ProjectDocument::projectReset, this, &DesignPanel::loadFromProject);
  connect(doc, &ProjectDocument::robotsChanged, this, &DesignPanel::fillTemplates);
  connect(doc, &ProjectDocument::designChanged, this, &DesignPanel::onDesignsChanged);
  connect(doc, &ProjectDocument::robotChanged, this, [this](int index) {
    if (m_controller.running()) return;
    const auto& robots = m_doc->project().robots;
    if (index >= 0 && index < static_cast<int>(robots.size()) &&
        QString::fromStdString(robots[static_cast<std::size_t>(index)].name) ==
            m_template->currentText()) {
      try {
        const DesignSettings shown = settings();
        fillSpace(robots[static_cast<std::size_t>(index)], shown.parameters, shown.choices);
      } catch (const std::exception&) {
        fillSpace(robots[static_cast<std::size_t>(index)], {});
      }
    }
  });
  loadFromProject();
}

DesignPanel::~DesignPanel() = default;

void DesignPanel::buildUi() {
  // --- settings ---
  m_template = new QComboBox(this);
  m_template->setObjectName("designTemplate");
  // The settings' editors come from the core's field table (SettingsForm).
  m_form = new SettingsForm(this);
  m_algorithm = m_form->choice("algorithm", "designAlgorithm");
  m_fitness = m_form->choice("fitness", "designFitness");
  m_fitness->setToolTip(tr("The thesis' fitness stops telling designs apart once QEP is 0; the "
                           "weighted form keeps rewarding the indices."));
  auto spin = [this](const char* name, int lo, int hi, int value) {
    auto* s = new QSpinBox(this);
    s->setObjectName(name);
    s->setRange(lo, hi);
    s->setValue(value);
    return s;
  };
  m_population = m_form->whole("population", "designPopulation");
  m_generations = m_form->whole("generations", "designGenerations");
  m_seed = m_form->whole("seed", "designSeed");
  m_threads = spin("designThreads", 0, 256, 0);
  m_threads->setSpecialValueText(tr("all cores"));
  m_seeded = m_form->check("seeded", "designSeeded");

  // Two columns of label and field, so the design space table gets the height.
  auto* form = new QGridLayout;
  const auto field = [&](int row, int column, const QString& label, QWidget* w) {
    auto* l = new QLabel(label, this);
    l->setBuddy(w);
    form->addWidget(l, row, 2 * column);
    form->addWidget(w, row, 2 * column + 1);
  };
  field(0, 0, tr("&Template:"), m_template);
  field(0, 1, tr("&Algorithm:"), m_algorithm);
  field(1, 0, tr("&Fitness:"), m_fitness);
  form->addWidget(m_seeded, 1, 2, 1, 2);
  field(2, 0, tr("&Population:"), m_population);
  field(2, 1, tr("&Generations:"), m_generations);
  field(3, 0, tr("S&eed:"), m_seed);
  field(3, 1, tr("T&hreads:"), m_threads);
  form->setColumnStretch(1, 1);
  form->setColumnStretch(3, 1);

  m_spaceModel = new DesignSpaceModel(this);
  m_space = new QTableView(this);
  m_space->setObjectName("designSpace");
  m_space->setModel(m_spaceModel);
  m_space->verticalHeader()->hide();
  m_space->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_indexModel = new IndexWeightsModel(this);
  m_indices = new QTableView(this);
  m_indices->setObjectName("designIndices");
  m_indices->setModel(m_indexModel);
  m_indices->setItemDelegateForColumn(IndexWeightsModel::Direction, new DirectionDelegate(m_indices));
  m_indices->verticalHeader()->hide();
  m_indices->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  for (auto* model : {static_cast<QAbstractItemModel*>(m_spaceModel),
                      static_cast<QAbstractItemModel*>(m_indexModel)})
    connect(model, SIGNAL(rejected(QString)), this, SLOT(showRejected(QString)));
  // The GCI over the workspace (or the task region) as one more term or objective.
  m_useGci = m_form->check("gci.use", "designUseGci");
  m_useGci->setToolTip(tr("Gosselin and Angeles' global conditioning index (the mean of 1/CN "
                          "over joint space, in the task region when the task has one): a term "
                          "of the weighted fitness and an objective of NSGA-II"));
  m_gciWeight = m_form->real("gci.weight", "designGciWeight");
  m_gciWeight->setMaximum(1000.0);
  m_gciWeight->setPrefix(tr("weight "));
  m_gciSamples = m_form->whole("gci.samples", "designGciSamples");
  m_gciSamples->setSuffix(tr(" samples"));
  m_gciSamples->setToolTip(tr("Joint-space samples per design"));
  auto* indexPage = new QWidget(this);
  auto* indexLayout = new QVBoxLayout(indexPage);
  indexLayout->setContentsMargins(0, 0, 0, 0);
  indexLayout->addWidget(m_indices, 1);
  auto* gciRow = new QHBoxLayout;
  gciRow->addWidget(m_useGci);
  gciRow->addWidget(m_gciWeight);
  gciRow->addWidget(m_gciSamples);
  gciRow->addStretch();
  indexLayout->addLayout(gciRow);
  // Path mode: the designs judged on the task's timed path.
  const auto checkBox = [this](const QString& text, const char* name, const QString& tip) {
    auto* box = new QCheckBox(text, this);
    box->setObjectName(name);
    box->setToolTip(tip);
    return box;
  };
  m_pathMode = m_form->check("path.use", "designPathMode");
  m_pathMode->setToolTip(tr("A feasible path (no branch jump, singularity or limit) becomes a "
                           "constraint of the weighted fitness or an objective of NSGA-II, and "
                           "the indices are the path's time means (the Trajectory dock shows "
                           "the path)"));
  m_pathStep = m_form->real("path.time_step", "designPathStep");
  m_pathStep->setPrefix(tr("time step "));
  m_pathStep->setSuffix(tr(" s"));
  // Path mode can size each design's drives (drive/sizing.hpp) from the bundled catalogue.
  m_sizeDrives = m_form->check("drives.use", "designSizeDrives");
  m_sizeDrives->setToolTip(tr("Path mode: each design's lightest drives from the bundled "
                             "catalogue that pass every check with a 20 % margin; their total "
                             "mass or worst utilisation becomes a term of the weighted fitness "
                             "or an objective of NSGA-II"));
  m_driveObjective = m_form->choice("drives.objective", "designDriveObjective");
  m_driveGenes = checkBox(tr("as genes"), "designDriveGenes",
                          tr("Each joint's motor and gearbox are genes of the search, checked on "
                             "the path, instead of the lightest pair sized for each design"));
  auto* pathRow = new QHBoxLayout;
  pathRow->addWidget(m_pathMode);
  pathRow->addWidget(m_pathStep);
  pathRow->addWidget(m_sizeDrives);
  pathRow->addWidget(m_driveObjective);
  pathRow->addWidget(m_driveGenes);
  pathRow->addStretch();
  indexLayout->addLayout(pathRow);
  auto* tables = new QTabWidget(this);
  tables->addTab(m_space, tr("Design space"));
  tables->addTab(indexPage, tr("Indices"));

  // Structure-free design: the search also chooses the number of joints, their types, twists
  // and which lengths are zero; its structures are listed best first.
  m_structureTab = new StructureTab(m_form, this);
  tables->addTab(m_structureTab, tr("Structure"));

  // Every run of the project: click to show one, tick to overlay its convergence.
  m_history = new RunHistory(this);
  tables->addTab(m_history, tr("Runs"));

  // --- run controls ---
  m_start = new QPushButton(tr("Start"), this);
  m_start->setObjectName("designStart");
  m_pause = new QPushButton(tr("Pause"), this);
  m_pause->setObjectName("designPause");
  m_stop = new QPushButton(tr("Stop"), this);
  m_stop->setObjectName("designStop");
  m_continue = new QPushButton(tr("Continue"), this);
  m_continue->setObjectName("designContinue");
  m_continue->setToolTip(tr("Continue the project's stopped EvoNorm run up to Generations"));
  m_add = new QPushButton(tr("Add Best Design to Project"), this);
  m_add->setObjectName("designAdd");
  m_progress = new QProgressBar(this);
  m_progress->setObjectName("designProgress");
  m_progress->setRange(0, 100);
  m_progress->setValue(0);
  m_status = new QLabel(tr("Choose a template robot and press Start."), this);
  m_status->setObjectName("designStatus");
  m_status->setWordWrap(true);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(m_start);
  buttons->addWidget(m_pause);
  buttons->addWidget(m_stop);
  buttons->addWidget(m_continue);

  auto* left = new QWidget(this);
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(0, 0, 0, 0);
  leftLayout->addLayout(form);
  leftLayout->addWidget(tables, 1);
  leftLayout->addLayout(buttons);
  leftLayout->addWidget(m_progress);
  leftLayout->addWidget(m_status);
  leftLayout->addWidget(m_add);

  // --- plots ---
  m_plots = new DesignPlots(this);

  auto* splitter = new QSplitter(this);
  splitter->addWidget(left);
  splitter->addWidget(m_plots);
  splitter->setStretchFactor(1, 3);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(splitter);

  connect(m_start, &QPushButton::clicked, this, [this] { startRun(); });
  connect(m_pause, &QPushButton::clicked, this, &DesignPanel::togglePause);
  connect(m_stop, &QPushButton::clicked, this, &DesignPanel::stopRun);
  connect(m_continue, &QPushButton::clicked, this, [this] { continueRun(); });
  connect(m_add, &QPushButton::clicked, this, [this] { addBestDesign(); });
  connect(m_structureTab, &StructureTab::newGenericArmRequested, this, [this] { newGenericArm(); });
  // The structure tab writes its choices into the design space table as they change.
  connect(m_structureTab, &StructureTab::changed, this, [this] { applyStructure(); });
  connect(m_structureTab, &StructureTab::addRequested, this, [this](int row) { addStructure(row); });
  connect(m_structureTab, &StructureTab::exportRequested, this, [this] {
    exportWithDialog(this, tr("Export Structure Table"), tableFileFilters(),
                     [this](const QString& path, QString* error) {
                       return exportStructures(path, error);
                     });
  });
  connect(m_structureTab, &StructureTab::structureSelected, this, [this](int row) {
    // The selected structure's best design in 3D.
    const std::optional<DesignRun> run = structureRun();
    const Robot* templ = run ? projectRobot(run->settings.templateRobot) : nullptr;
    if (!templ) return;
    try {
      Robot r = structureRobot(*run, static_cast<std::size_t>(row), *templ,
                               m_doc->project().robots);
      r.name = templ->name; // drawn over its template
      if (validate(r).empty()) emit designToShow(r);
    } catch (const std::exception&) {
    }
  });
  connect(m_history, &RunHistory::runChosen, this, [this](int index) {
    if (index != m_runIndex) showRun(index);
  });
  connect(m_history, &RunHistory::selectionChanged, this, &DesignPanel::updateButtons);
  connect(m_history, &RunHistory::overlaidChanged, this, &DesignPanel::setOverlaidRuns);
  connect(m_history, &RunHistory::compareRequested, this, &DesignPanel::compareRuns);
  connect(m_history, &RunHistory::deleteRequested, this, [this](const QList<int>& runs) {
    for (int i : runs) // the last first
      deleteRun(i);
  });
  connect(m_plots, &DesignPlots::frontPointClicked, this, &DesignPanel::selectParetoPoint);
  connect(m_plots, &DesignPlots::message, this, &DesignPanel::message);
  clearPlots();
  updateButtons();
}

const Robot* DesignPanel::projectRobot(const std::string& name) const {
  for (const Robot& r : m_doc->project().robots)
    if (r.name == name) return &r;
  return nullptr;
}

const Robot* DesignPanel::templateRobot() const {
  for (const Robot& r : m_doc->project().robots)
    if (QString::fromStdString(r.name) == m_template->currentText()) return &r;
  return nullptr;
}

void DesignPanel::fillTemplates() {
  const QString current = m_template->currentText();
  QSignalBlocker block(m_template);
  m_template->clear();
  for (const Robot& r : m_doc->project().robots)
    m_template->addItem(QString::fromStdString(r.name));
  const int found = m_template->findText(current);
  m_template->setCurrentIndex(found >= 0 ? found : (m_template->count() ? 0 : -1));
  if (found < 0)
    if (const Robot* r = templateRobot()) fillSpace(*r, {});
  updateButtons();
}

void DesignPanel::fillSpace(const Robot& templ, const std::vector<DesignParameter>& chosen,
                            const std::vector<DesignChoice>& choices) {
  m_spaceModel->setTemplate(templ, chosen, choices);
}

void DesignPanel::showRejected(const QString& reason) {
  m_status->setText(reason);
  emit message(reason);
}

DesignSettings DesignPanel::settings() const {
  DesignSettings s = m_form->read();
  s.templateRobot = m_template->currentText().toStdString();
  s.parameters = m_spaceModel->freeParameters();
  if (s.parameters.empty())
    throw std::invalid_argument(tr("design space: no quantity is free").toStdString());
  s.choices = m_spaceModel->choices();
  if (!s.choices.empty()) {
    s.prismaticLower = 0.0;
    s.prismaticUpper = m_structureTab->reach();
  }
  m_indexModel->apply(s);
  loadRunCatalogue(s.drives);
  // Drive choices have no row in the table: they follow the box, over the run's catalogue.
  if (s.drives.use && m_driveGenes->isChecked() && s.drives.catalogue)
    if (const Robot* templ = templateRobot()) setDriveChoices(s, *templ);
  return s;
}

void DesignPanel::setSettings(const DesignSettings& s) {
  {
    QSignalBlocker block(m_template);
    m_template->setCurrentIndex(m_template->findText(QString::fromStdString(s.templateRobot)));
  }
  m_form->write(s);
  if (const Robot* r = templateRobot()) fillSpace(*r, s.parameters, s.choices);
  m_indexModel->setSettings(s);
  m_driveGenes->setChecked(std::any_of(s.choices.begin(), s.choices.end(), [](const DesignChoice& c) {
    return c.kind == ChoiceKind::Drive;
  }));
  // The structure tab from the choices (without writing them back into the table).
  m_structureTab->show(s, templateRobot());
}

bool DesignPanel::applyStructure() {
  if (!m_structureTab->structureFree()) {
    m_spaceModel->setChoices({});
    return true;
  }
  try {
    m_spaceModel->setChoices(
        m_structureTab->choices(templateRobot(), m_spaceModel->freeParameters()));
    return true;
  } catch (const std::exception& e) {
    showRejected(QString::fromStdString(e.what()));
    return false;
  }
}

bool DesignPanel::newGenericArm() {
  if (m_controller.running()) return false;
  Robot r = genericArm(m_structureTab->mostJoints(), m_structureTab->reach());
  r.name = uniqueRobotName(r.name, m_doc->project().robots);
  m_doc->addRobot(r, tr("Add Generic Arm"));
  m_template->setCurrentIndex(m_template->findText(QString::fromStdString(r.name)));
  fillSpace(r, m_structureTab->genericSettings().parameters);
  m_structureTab->setStructureFree(true);
  applyStructure();
  if (m_fitness->currentData().toString() != "weighted") m_fitness->setCurrentIndex(1);
  emit message(tr("Added the generic arm '%1' as the design's template")
                   .arg(QString::fromStdString(r.name)));
  return true;
}

std::optional<DesignRun> DesignPanel::structureRun() const {
  if (m_controller.hasRun()) {
    DesignRun run = m_controller.snapshot();
    run.settings = m_controller.settings();
    run.structures = m_structureTab->structures();
    return run;
  }
  if (m_stored) return m_stored;
  return std::nullopt;
}

QTableWidget* DesignPanel::structuresTable() const {
  return m_structureTab->table();
}

QCheckBox* DesignPanel::structureFreeBox() const {
  return m_structureTab->freeBox();
}

void DesignPanel::fillStructures(const std::vector<StructureBest>& structures) {
  m_structureTab->fillStructures(structures);
}

bool DesignPanel::addStructure(int row) {
  const std::optional<DesignRun> run = structureRun();
  if (!run || row < 0 || row >= static_cast<int>(run->structures.size())) {
    m_status->setText(tr("There is no structure to add yet."));
    return false;
  }
  const Robot* templ = projectRobot(run->settings.templateRobot);
  if (!templ) {
    m_status->setText(tr("The run's template robot '%1' is no longer in the project.")
                          .arg(QString::fromStdString(run->settings.templateRobot)));
    return false;
  }
  Robot r;
  try {
    r = structureRobot(*run, static_cast<std::size_t>(row), *templ, m_doc->project().robots);
  } catch (const std::exception& e) {
    m_status->setText(QString::fromStdString(e.what()));
    return false;
  }
  m_doc->addRobot(r, tr("Add Structure"));
  emit message(tr("Added the robot '%1' to the project").arg(QString::fromStdString(r.name)));
  return true;
}

bool DesignPanel::exportStructures(const QString& path, QString* error) const {
  return writeExport(
      path,
      [&] {
        const std::optional<DesignRun> run = structureRun();
        if (!run || run->structures.empty()) throw std::invalid_argument("no structures yet");
        if (const Robot* templ = projectRobot(run->settings.templateRobot))
          return structureTable(*run, *templ, tableFormatOfSuffix(path));
        throw std::invalid_argument("the run's template is not in the project");
      },
      error);
}

namespace {

/// Whether two runs are the same run (as far as the panel needs to know after an undo).
bool sameRun(const DesignRun& a, const DesignRun& b) {
  return a.settings.algorithm == b.settings.algorithm && a.settings.seed == b.settings.seed &&
         a.settings.templateRobot == b.settings.templateRobot &&
         a.history.size() == b.history.size() && a.resultRobot == b.resultRobot &&
         (a.history.empty() || a.history.back().generation == b.history.back().generation);
}

} // namespace

void DesignPanel::loadFromProject() {
  if (m_controller.running()) return;
  m_controller.reset(); // the last run belonged to the previous project
  fillTemplates();
  m_overlaid.clear();
  m_runIndex = -1;
  m_stored.reset();
  fillRuns();
  const int runs = static_cast<int>(m_doc->designs().size());
  if (runs > 0) {
    showRun(runs - 1); // the latest
  } else {
    m_recorded = false;
    m_add->setText(tr("Add Best Design to Project"));
    clearPlots();
    if (const Robot* r = templateRobot()) fillSpace(*r, {});
    updateButtons();
  }
}

bool DesignPanel::showRun(int index) {
  const auto& runs = m_doc->designs();
  if (m_controller.running() || index < 0 || index >= static_cast<int>(runs.size())) return false;
  m_controller.reset(); // the panel now shows a run of the project, not the last one run here
  m_runIndex = index;
  m_stored = runs[static_cast<std::size_t>(index)];
  m_recorded = true;
  m_add->setText(tr("Add Best Design to Project"));
  clearPlots();
  try {
    if (!m_stored->settings.templateRobot.empty() &&
        m_template->findText(QString::fromStdString(m_stored->settings.templateRobot)) >= 0)
      setSettings(m_stored->settings);
    appendReports(QVector<GenerationReport>(m_stored->history.begin(), m_stored->history.end()));
    if (!m_stored->pareto.empty()) m_plots->setFront(m_stored->pareto);
    fillStructures(m_stored->structures);
    m_status->setText(
        m_stored->history.empty()
            ? tr("Run %1: settings only.").arg(index + 1)
            : tr("Run %1: %n generation(s)%2.", nullptr, generationsRun(m_stored->history))
                  .arg(index + 1)
                  .arg(m_stored->checkpoint ? tr("; Continue runs it further") : QString()));
  } catch (const std::exception& e) {
    m_stored.reset();
    m_runIndex = -1;
    m_status->setText(tr("Run %1 is not usable: %2")
                          .arg(index + 1)
                          .arg(QString::fromStdString(e.what())));
  }
  m_history->select(index);
  drawOverlays();
  updateButtons();
  return m_stored.has_value();
}

QTableWidget* DesignPanel::runsTable() const {
  return m_history->table();
}

void DesignPanel::fillRuns() {
  m_history->fill(m_doc->designs(), m_overlaid, m_runIndex);
}

void DesignPanel::onDesignsChanged() {
  const auto& runs = m_doc->designs();
  const int n = static_cast<int>(runs.size());
  m_overlaid.erase(std::remove_if(m_overlaid.begin(), m_overlaid.end(), [n](int i) { return i >= n; }),
                   m_overlaid.end());
  // An undo or a delete may have taken the shown run away or moved it.
  const bool shownIsThere =
      m_runIndex >= 0 && m_runIndex < n && m_stored &&
      sameRun(runs[static_cast<std::size_t>(m_runIndex)], *m_stored);
  if (!m_controller.running() && m_runIndex >= 0 && !shownIsThere) {
    m_runIndex = -1;
    fillRuns();
    if (n > 0)
      showRun(n - 1);
    else
      loadFromProject();
    return;
  }
  if (shownIsThere) m_stored = runs[static_cast<std::size_t>(m_runIndex)];
  if (m_controller.running() && m_runIndex >= n) m_runIndex = -1; // recorded anew next time
  fillRuns();
  drawOverlays();
  updateButtons();
}

bool DesignPanel::deleteRun(int index) {
  if (index < 0 || index >= static_cast<int>(m_doc->designs().size())) return false;
  if (m_controller.running() && index == m_runIndex) {
    m_status->setText(tr("Run %1 is running; stop it first.").arg(index + 1));
    return false;
  }
  const bool shown = index == m_runIndex;
  if (m_runIndex > index) --m_runIndex; // the shown run moves up
  if (shown) {
    m_runIndex = -1;
    m_stored.reset();
  }
  QList<int> overlaid;
  for (int i : m_overlaid)
    if (i != index) overlaid << (i > index ? i - 1 : i);
  m_overlaid = overlaid;
  m_doc->removeDesign(index, tr("Delete Design Run %1").arg(index + 1));
  emit message(tr("Deleted design run %1").arg(index + 1));
  return true;
}

void DesignPanel::compareRuns(const QList<int>& chosen) {
  QStringList names;
  for (int index : chosen) {
    if (index < 0 || index >= static_cast<int>(m_doc->designs().size())) continue;
    DesignRun run = m_doc->designs()[static_cast<std::size_t>(index)];
    const auto& robots = m_doc->project().robots;
    const auto named = [&robots](const std::string& name) {
      return !name.empty() && std::any_of(robots.begin(), robots.end(),
                                          [&](const Robot& r) { return r.name == name; });
    };
    if (!named(run.settings.templateRobot)) continue;
    names << QString::fromStdString(run.settings.templateRobot);
    if (!named(run.resultRobot) && run.bestDesign.size() > 0) {
      const Robot* templ = nullptr;
      for (const Robot& r : robots)
        if (r.name == run.settings.templateRobot) templ = &r;
      try {
        const Robot designed = designedRobot(run, *templ, robots);
        if (!validate(designed).empty()) continue;
        run.resultRobot = designed.name;
        m_doc->addRobotAndDesign(designed, index, run, tr("Add Designed Robot"));
      } catch (const std::exception& e) {
        emit message(tr("Run %1: %2").arg(index + 1).arg(QString::fromStdString(e.what())));
        continue;
      }
    }
    if (named(run.resultRobot)) names << QString::fromStdString(run.resultRobot);
  }
  names.removeDuplicates();
  if (names.isEmpty()) {
    m_status->setText(tr("The selected runs have no designed robot to compare."));
    return;
  }
  emit compareRobots(names);
}

void DesignPanel::setOverlaidRuns(const QList<int>& runs) {
  m_overlaid.clear();
  for (int i : runs)
    if (i >= 0 && i < static_cast<int>(m_doc->designs().size()) && !m_overlaid.contains(i))
      m_overlaid << i;
  fillRuns();
  drawOverlays();
}

void DesignPanel::drawOverlays() {
  std::vector<std::pair<QString, std::vector<GenerationReport>>> overlays;
  for (int i : m_overlaid)
    if (i != m_runIndex && i < static_cast<int>(m_doc->designs().size()))
      overlays.emplace_back(tr("run %1: best fitness").arg(i + 1),
                            m_doc->designs()[static_cast<std::size_t>(i)].history);
  m_plots->setOverlays(std::move(overlays));
}

void DesignPanel::clearPlots() {
  m_plots->clear(m_generations->value());
  m_progress->setValue(0);
  fillStructures({});
}

void DesignPanel::appendReports(const QVector<GenerationReport>& batch) {
  if (batch.isEmpty()) return;
  const GenerationReport& last = batch.back();
  const int total = last.generations > 0 ? last.generations : m_generations->value();
  const bool first = m_plots->plotted() == 0;
  m_plots->append(batch, total);
  if (first) m_add->setEnabled(true); // there is a best design from now on
  if (!last.structures.empty()) fillStructures(last.structures);
  m_progress->setValue(static_cast<int>(100.0 * (last.generation + 1) / std::max(1, total)));
  if (m_controller.running()) {
    updateStatus(last);
    showDesignThrottled(false);
  }
}

void DesignPanel::updateStatus(const GenerationReport& r) {
  const int done = r.generation + 1;
  const int total = r.generations > 0 ? r.generations : m_generations->value();
  // The time this run has been running (a continued run starts later than 0; pauses do not
  // count), over the generations it has done.
  const double perGeneration =
      m_controller.activeSeconds() / std::max(1, done - m_firstGeneration);
  const QString when = m_controller.paused()
                           ? tr("paused")
                           : tr("ETA %1 s").arg(perGeneration * (total - done), 0, 'f', 1);
  m_status->setText(tr("Generation %1 of %2 · best fitness %3 · QEP %4 · %5 of %6 waypoints · "
                       "%7 designs/s · %8")
                        .arg(done)
                        .arg(total)
                        .arg(r.bestFitness, 0, 'g', 4)
                        .arg(r.best.qep, 0, 'g', 3)
                        .arg(r.best.reached)
                        .arg(m_controller.task().waypoints.size())
                        .arg(m_controller.evaluationsPerSecond(), 0, 'f', 0)
                        .arg(when));
}

std::optional<QPointF> DesignPanel::highlightedParetoPoint() const {
  return m_plots->highlighted();
}

int DesignPanel::paretoPoints() const {
  return m_plots->frontPoints();
}

void DesignPanel::selectParetoPoint(int i) {
  if (!m_plots->choose(i, m_doc->project().task.waypoints.size())) return;
  m_add->setText(tr("Add the Selected Design to Project"));
  showDesignThrottled(true);
}

std::optional<DesignPanel::ShownDesign> DesignPanel::shownDesign() const {
  ShownDesign d;
  if (m_controller.hasRun()) {
    d.settings = m_controller.settings();
    d.templ = &m_controller.templateRobot();
    d.design = m_controller.bestDesign();
  } else if (m_stored) {
    d.settings = m_stored->settings;
    d.templ = projectRobot(d.settings.templateRobot);
    d.design = m_stored->bestDesign;
  }
  if (const int chosen = m_plots->chosen(); chosen >= 0)
    d.design = m_plots->front()[static_cast<std::size_t>(chosen)].design;
  if (!d.templ) return std::nullopt;
  d.space = d.settings.space(*d.templ);
  if (d.design.size() != d.space.size() || d.space.size() == 0) return std::nullopt;
  return d;
}

std::optional<Robot> DesignPanel::bestRobot() const {
  const std::optional<ShownDesign> d = shownDesign();
  if (!d) return std::nullopt;
  return d->space.robotAt(d->design);
}

void DesignPanel::showDesignThrottled(bool force) {
  if (!force && m_sinceShown.isValid() && m_sinceShown.elapsed() < kShowEveryMilliseconds) return;
  m_sinceShown.restart();
  if (const auto r = bestRobot(); r && validate(*r).empty()) emit designToShow(*r);
}

int DesignPanel::plottedGenerations() const {
  return m_plots->plotted();
}

bool DesignPanel::startRun() {
  const Robot* templ = templateRobot();
  if (!templ) {
    m_status->setText(tr("Choose a template robot first."));
    return false;
  }
  DesignSettings s;
  try {
    s = settings();
  } catch (const std::exception& e) {
    m_status->setText(QString::fromStdString(e.what()));
    return false;
  }
  if (!m_controller.start(s, *templ, m_doc->project().task, m_threads->value())) {
    m_status->setText(m_controller.lastError());
    return false;
  }
  m_firstGeneration = 0;
  m_stored.reset();
  m_runIndex = -1; // recorded as a new run after the project's others
  m_history->clearSelection();
  m_recorded = false;
  m_add->setText(tr("Add Best Design to Project"));
  clearPlots();
  m_status->setText(tr("Running…"));
  emit message(tr("Design run started: %1 from '%2', %3 x %4, seed %5")
                   .arg(m_algorithm->currentText(), m_template->currentText())
                   .arg(s.population)
                   .arg(s.generations)
                   .arg(s.seed));
  updateButtons();
  emit runningChanged(true);
  return true;
}

bool DesignPanel::continueRun() {
  if (!m_stored || !m_stored->checkpoint) {
    m_status->setText(tr("The project has no stopped EvoNorm run to continue."));
    return false;
  }
  const Robot* templ = projectRobot(m_stored->settings.templateRobot);
  if (!templ) {
    m_status->setText(tr("The run's template robot '%1' is no longer in the project.")
                          .arg(QString::fromStdString(m_stored->settings.templateRobot)));
    return false;
  }
  // A continued run keeps its settings (it has a checkpoint: this cannot refuse).
  DesignSettings s = resumedSettings(*m_stored, m_generations->value(), {});
  try {
    loadRunCatalogue(s.drives);
  } catch (const std::exception& e) {
    m_status->setText(tr("Cannot read the run's drive catalogue: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  if (!m_controller.start(s, *templ, m_doc->project().task, m_threads->value(),
                          m_stored->checkpoint)) {
    m_status->setText(m_controller.lastError());
    return false;
  }
  m_firstGeneration = generationsRun(m_stored->checkpoint->history);
  m_recorded = false;
  m_status->setText(tr("Continuing…"));
  emit message(tr("Design run continued to %1 generations").arg(s.generations));
  updateButtons();
  emit runningChanged(true);
  return true;
}

void DesignPanel::setUnits(const Units& units) {
  m_spaceModel->setUnits(units);
}

void DesignPanel::togglePause() {
  if (!m_controller.running()) return;
  if (m_controller.paused())
    m_controller.resume();
  else
    m_controller.pause();
  updateButtons();
  if (m_controller.hasRun()) updateStatus(m_controller.history().back());
}

void DesignPanel::stopRun() {
  m_controller.stop();
}

void DesignPanel::onFinished(bool stopped) {
  const DesignRun run = m_controller.snapshot();
  m_status->setText(
      (stopped
           ? tr("Stopped after %n generation(s). ", nullptr, generationsRun(run.history))
           : tr("Finished %n generation(s). ", nullptr, generationsRun(run.history))) +
      tr("Best fitness %1, QEP %2.").arg(run.bestFitness, 0, 'g', 4).arg(run.best.qep, 0, 'g', 3));
  emit message(m_status->text());
  recordRun();
  showDesignThrottled(true);
  updateButtons();
  emit runningChanged(false);
}

void DesignPanel::recordRun() {
  DesignRun run = m_controller.snapshot();
  if (run.history.empty()) return;
  if (m_stored && !m_stored->resultRobot.empty()) run.resultRobot = m_stored->resultRobot;
  // The panel knows the run as the project will hold it before the project tells it: its id
  // (kept by a continued run) unique among the project's runs.
  if (m_stored) run.id = m_stored->id;
  if (m_runIndex < 0) {
    run.id = uniqueRunId(run.id, m_doc->designs());
    m_runIndex = static_cast<int>(m_doc->designs().size());
  }
  m_stored = run;
  m_doc->setDesign(m_runIndex, run, tr("Record Design Run"));
  if (!m_controller.running()) m_recorded = true;
}

bool DesignPanel::addBestDesign() {
  const std::optional<ShownDesign> shown = shownDesign();
  if (!shown) {
    m_status->setText(tr("There is no design to add yet."));
    return false;
  }
  DesignRun run = m_controller.snapshot();
  if (run.history.empty() && m_stored) run = *m_stored;
  // As the CLI and campaigns make it: the best design's drives, sized on its path (a run that
  // sizes drives keeps them), the template's meshes dropped.
  const Robot r = designedRobotAt(shown->settings, shown->design, *shown->templ,
                                  m_doc->project().robots,
                                  m_plots->chosen() < 0 ? run.bestDrives
                                                       : std::vector<std::optional<Drive>>{});
  const std::string name = r.name;
  if (m_plots->chosen() < 0) run.resultRobot = name;
  if (run.history.empty()) {
    m_doc->addRobot(r, tr("Add Designed Robot"));
  } else {
    if (m_runIndex < 0) m_runIndex = static_cast<int>(m_doc->designs().size());
    if (!m_controller.running()) m_stored = run;
    m_doc->addRobotAndDesign(r, m_runIndex, run, tr("Add Designed Robot"));
  }
  emit message(tr("Added the robot '%1' to the project").arg(QString::fromStdString(name)));
  return true;
}

bool DesignPanel::finishBeforeClosing(bool ask) {
  if (!m_controller.running()) return true;
  if (ask) {
    const auto answer = QMessageBox::question(
        this, tr("Design run in progress"),
        tr("A design run is in progress. Stop it? The best design so far is kept in the project."),
        QMessageBox::Yes | QMessageBox::No);
    if (answer != QMessageBox::Yes) return false;
  }
  m_controller.stop();
  m_controller.wait(-1); // stop acts within one evaluation; a run never outlives its project
  return true;
}

void DesignPanel::updateButtons() {
  const bool running = m_controller.running();
  m_start->setEnabled(!running && m_template->count() > 0);
  m_pause->setEnabled(running);
  m_pause->setText(m_controller.paused() ? tr("Resume") : tr("Pause"));
  m_stop->setEnabled(running);
  m_continue->setEnabled(!running && m_stored && m_stored->checkpoint.has_value());
  m_add->setEnabled(m_controller.hasRun() || (m_stored && m_stored->bestDesign.size() > 0));
  m_threads->setEnabled(!running);
  for (QWidget* w : std::initializer_list<QWidget*>{
           m_template, m_algorithm, m_fitness, m_population, m_seed, m_seeded, m_space, m_indices,
           m_useGci, m_gciWeight, m_gciSamples, m_pathMode, m_pathStep, m_sizeDrives, m_driveGenes,
           m_driveObjective})
    w->setEnabled(!running);
  m_structureTab->setEditable(!running);
  m_generations->setEnabled(!running);
  m_history->updateButtons(running ? m_runIndex : -1);
}

bool DesignPanel::exportPlot(const QString& path, QString* error) const {
  return m_plots->exportPlot(path, error);
}

} // namespace ui
} // namespace ms
