#include "io/design_json_detail.hpp"
#include "io/drive_json_detail.hpp"

#include "design/design_fields.hpp"

#include <algorithm>

#include <cstdio>
#include <limits>
#include <tuple>
#include <stdexcept>

namespace ms {
namespace io {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

json vec(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i)
    a.push_back(jsonNumber(v(i)));
  return a;
}

/// A design vector: finite numbers.
Eigen::VectorXd readVector(const Node& node) {
  const std::size_t n = node.arraySize();
  Eigen::VectorXd v(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i)
    v(static_cast<Eigen::Index>(i)) = node.at(i).number();
  return v;
}

/// Per-criterion values as an array in table order: all of them, or the thesis' six that files
/// written before the table grew hold (the others are then left as they are).
void readIndexArray(const Node& node, PerIndex<double>& out) {
  const std::size_t n = node.arraySize();
  if (n != kIndexCount && n != kThesisIndexCount)
    node.fail("expected " + std::to_string(kIndexCount) + " index values (or " +
              std::to_string(kThesisIndexCount) + ", as files before CN_F and 1/CN)");
  for (std::size_t k = 0; k < n; ++k)
    out[k] = node.at(k).numberOrNull(kNaN);
}

json evaluationJson(const DesignEvaluation& e) {
  json idx = json::object();
  for (const Criterion& c : criteria())
    idx[std::string(c.name)] = jsonNumber(e.indices[slot(c.id)]);
  json out{{"qep", jsonNumber(e.qep)}, {"reached", e.reached}, {"indices", idx}};
  if (e.gci) out["gci"] = jsonNumber(*e.gci);
  if (e.pathEvents) out["path_events"] = *e.pathEvents;
  if (e.joints > 0) {
    out["joints"] = e.joints;
    out["closed_form"] = e.closedForm;
  }
  if (e.drives)
    out["drives"] = {{"mass", jsonNumber(e.drives->mass)},
                     {"utilisation", jsonNumber(e.drives->utilisation)},
                     {"failures", e.drives->failures}};
  return out;
}

/// Reads evaluationJson()'s object; the indices may also be an array in table order, as
/// checkpoints written before were (six values then, the thesis' indices). A criterion that a
/// file written before it existed does not name is undefined (NaN); the thesis' six are always
/// there.
DesignEvaluation readEvaluation(const Node& node) {
  node.requireObject({"qep", "reached", "indices", "gci", "path_events", "drives", "joints",
                      "closed_form"});
  DesignEvaluation e;
  if (node.has("joints")) e.joints = static_cast<int>(node.key("joints").integer(1, kMaxJoints));
  if (node.has("closed_form")) e.closedForm = node.key("closed_form").boolean();
  if (node.has("drives")) {
    const Node d = node.key("drives");
    d.requireObject({"mass", "utilisation", "failures"});
    e.drives = PathDriveOutcome{d.need("mass").numberOrNull(kNaN),
                                d.need("utilisation").numberOrNull(kNaN),
                                static_cast<int>(d.need("failures").integer(0, kMaxJoints))};
  }
  if (node.has("path_events")) e.pathEvents = static_cast<int>(node.key("path_events").integer(0, kUnplannablePath));
  if (node.has("gci")) e.gci = node.key("gci").numberOrNull(kNaN);
  e.qep = node.need("qep").numberOrNull(kInf);
  e.reached = static_cast<int>(node.need("reached").integer(0, 1 << 30));
  const Node idx = node.need("indices");
  e.indices.fill(kNaN);
  if (idx.raw().is_array()) {
    readIndexArray(idx, e.indices);
  } else {
    static const std::vector<std::string_view> names = [] {
      std::vector<std::string_view> n;
      for (const Criterion& c : criteria())
        n.push_back(c.name); // the table's own storage: no copy per evaluation read
      return n;
    }();
    idx.requireObject(names);
    for (const Criterion& c : criteria())
      if (c.thesis || idx.has(std::string(c.name)))
        e.indices[slot(c.id)] = idx.need(std::string(c.name)).numberOrNull(kNaN);
  }
  return e;
}

json reportJson(const GenerationReport& r) {
  return {{"generation", r.generation},
          {"generations", r.generations},
          {"best_fitness", jsonNumber(r.bestFitness)},
          {"best", evaluationJson(r.best)},
          {"mean_fitness", jsonNumber(r.meanFitness)},
          {"spread", jsonNumber(r.spread)},
          {"evaluations", r.evaluations},
          {"seconds", jsonNumber(r.seconds)},
          {"best_design", vec(r.bestDesign)}};
}

GenerationReport readReport(const Node& node) {
  node.requireObject({"generation", "generations", "best_fitness", "best", "mean_fitness",
                      "spread", "evaluations", "seconds", "best_design"});
  GenerationReport g;
  g.generation = static_cast<int>(node.need("generation").integer(0, 1 << 30));
  if (node.has("generations"))
    g.generations = static_cast<int>(node.key("generations").integer(0, 1 << 30));
  g.bestFitness = node.need("best_fitness").numberOrNull(kInf);
  g.best = readEvaluation(node.need("best"));
  g.meanFitness = node.need("mean_fitness").numberOrNull(kNaN);
  g.spread = node.need("spread").numberOrNull(kNaN);
  g.evaluations = static_cast<long>(node.need("evaluations").integer(0, 1LL << 62));
  g.seconds = node.need("seconds").numberOrNull(0.0);
  g.bestDesign = readVector(node.need("best_design"));
  return g;
}

json structuresJson(const std::vector<StructureBest>& list) {
  json out = json::array();
  for (const StructureBest& b : list)
    out.push_back({{"key", b.key},
                   {"family", b.family},
                   {"joints", b.joints},
                   {"evaluations", b.evaluations},
                   {"fitness", jsonNumber(b.fitness)},
                   {"design", vec(b.design)},
                   {"evaluation", evaluationJson(b.evaluation)}});
  return out;
}

std::vector<StructureBest> readStructures(const Node& node) {
  std::vector<StructureBest> out;
  for (std::size_t i = 0, n = node.arraySize(); i < n; ++i) {
    const Node x = node.at(i);
    x.requireObject({"key", "family", "joints", "evaluations", "fitness", "design", "evaluation"});
    StructureBest b;
    b.key = x.need("key").string();
    b.family = x.stringOr("family", "");
    b.joints = static_cast<int>(x.need("joints").integer(1, kMaxJoints));
    b.evaluations = static_cast<long>(x.need("evaluations").integer(0, 1LL << 62));
    b.fitness = x.need("fitness").numberOrNull(kInf);
    b.design = readVector(x.need("design"));
    b.evaluation = readEvaluation(x.need("evaluation"));
    out.push_back(std::move(b));
  }
  return out;
}

/// The checkpoint as JSON; `withHistory` false leaves out the reports, which a design run
/// stores once beside it.
/// The checksum of a checkpoint's JSON (without its "checksum"): FNV-1a over its compact text,
/// which is the same after a round trip through the file (sorted keys, the shortest text of each
/// double). An edited or damaged checkpoint would continue a run that never was.
std::string checkpointChecksum(json doc) {
  doc.erase("checksum");
  char text[20];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(fnv1a(doc.dump())));
  return text;
}

json checkpointJson(const DesignCheckpoint& c, bool withHistory) {
  json pop = json::array();
  for (const Eigen::VectorXd& x : c.evonorm.population)
    pop.push_back(vec(x));
  json evoHistory = json::array();
  for (const EvoNormGeneration& g : c.evonorm.history)
    evoHistory.push_back({g.generation, jsonNumber(g.bestValue), jsonNumber(g.generationBest),
                          jsonNumber(g.generationMean)});
  json best = json::array();
  for (double x : c.bestSoFar)
    best.push_back(jsonNumber(x));
  json doc = {{"evonorm",
               {{"population", pop},
                {"generation", c.evonorm.generation},
                {"rng", c.evonorm.rng},
                {"best", vec(c.evonorm.best)},
                {"best_value", jsonNumber(c.evonorm.bestValue)},
                {"history", evoHistory}}},
              {"best_so_far", best},
              {"have_best_so_far", c.haveBestSoFar},
              {"best_design", vec(c.bestDesign)},
              {"best_fitness", jsonNumber(c.bestFitness)},
              {"best", evaluationJson(c.best)},
              {"evaluations", c.evaluations}};
  if (!c.structures.empty()) doc["structures"] = structuresJson(c.structures);
  if (withHistory) {
    json history = json::array();
    for (const GenerationReport& r : c.history)
      history.push_back(reportJson(r));
    doc["history"] = history;
  }
  doc["checksum"] = checkpointChecksum(doc);
  return doc;
}

/// Reads checkpointJson(); without a "history" key the reports are `history` (a run's own).
DesignCheckpoint readCheckpoint(const Node& node, const std::vector<GenerationReport>& history) {
  node.requireObject({"evonorm", "best_so_far", "have_best_so_far", "best_design", "best_fitness",
                      "best", "evaluations", "history", "structures", "checksum"});
  // Files written before checkpoints had a checksum are read as they are.
  if (node.has("checksum") && node.key("checksum").string() != checkpointChecksum(node.raw()))
    node.key("checksum").fail("does not match the checkpoint: it was edited or damaged, and a "
                              "checkpoint continues a run exactly only as it was written");
  DesignCheckpoint c;
  if (node.has("structures")) c.structures = readStructures(node.key("structures"));
  const Node e = node.need("evonorm");
  e.requireObject({"population", "generation", "rng", "best", "best_value", "history"});
  const Node pop = e.need("population");
  for (std::size_t i = 0, n = pop.arraySize(); i < n; ++i)
    c.evonorm.population.push_back(readVector(pop.at(i)));
  c.evonorm.generation = static_cast<int>(e.need("generation").integer(0, 1 << 30));
  c.evonorm.rng = e.need("rng").string();
  c.evonorm.best = readVector(e.need("best"));
  c.evonorm.bestValue = e.need("best_value").numberOrNull(kInf);
  const Node h = e.need("history");
  for (std::size_t i = 0, n = h.arraySize(); i < n; ++i) {
    const Node g = h.at(i);
    if (g.arraySize() != 4) g.fail("expected [generation, best, generation best, mean]");
    c.evonorm.history.push_back({static_cast<int>(g.at(0).integer(0, 1 << 30)),
                                 g.at(1).numberOrNull(kInf), g.at(2).numberOrNull(kInf),
                                 g.at(3).numberOrNull(kNaN)});
  }
  c.bestSoFar.fill(kNaN);
  readIndexArray(node.need("best_so_far"), c.bestSoFar);
  c.haveBestSoFar = node.need("have_best_so_far").boolean();
  if (node.has("history")) {
    const Node reports = node.key("history");
    for (std::size_t i = 0, n = reports.arraySize(); i < n; ++i)
      c.history.push_back(readReport(reports.at(i)));
  } else {
    c.history = history;
  }
  c.bestDesign = readVector(node.need("best_design"));
  c.bestFitness = node.need("best_fitness").numberOrNull(kInf);
  c.best = readEvaluation(node.need("best"));
  c.evaluations = static_cast<long>(node.need("evaluations").integer(0, 1LL << 62));
  return c;
}

std::string dump(const json& j) {
  return j.dump(-1, ' ', false, json::error_handler_t::strict);
}

/// Runs `read` on the parsed text with the path `root`, turning every error into
/// std::invalid_argument "root.path: message".
template <typename Read>
auto parseWith(const std::string& text, const std::string& root, Read read) {
  try {
    const json doc = parseJson(text, root);
    const std::string where;
    return read(Node(doc, root, where));
  } catch (const ProjectError& e) {
    throw std::invalid_argument(e.what());
  }
}

/// Whether the run's JSON has the object `group` of settings fields ("" the run's own): a
/// switch's group when it is on; the structure's when there is a choice or a structure term.
bool groupActive(std::string_view group, const DesignSettings& s) {
  if (group.empty()) return true;
  if (group == "structure") return !s.choices.empty() || s.structure.any();
  for (const SettingsField& f : settingsFields())
    if (f.group == group && f.form == FieldForm::Presence) return std::get<bool>(f.get(s));
  return true;
}

/// The keys of the fields in `group` (the names of the groups themselves for "").
std::vector<std::string_view> fieldKeys(std::string_view group) {
  std::vector<std::string_view> out;
  const auto add = [&](std::string_view k) {
    if (!k.empty() && std::find(out.begin(), out.end(), k) == out.end()) out.push_back(k);
  };
  for (const SettingsField& f : settingsFields()) {
    if (f.group == group) add(f.key);
    if (group.empty()) add(f.group);
  }
  return out;
}

/// Writes every settings field into `doc` (the table's forms, SettingsField).
void writeFields(json& doc, const DesignSettings& s) {
  const std::vector<SettingsField>& fields = settingsFields();
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const SettingsField& f = fields[i];
    if (!groupActive(f.group, s)) continue;
    json& object = f.group.empty() ? doc : doc[std::string(f.group)];
    if (object.is_null()) object = json::object();
    const std::string key(f.key);
    switch (f.form) {
    case FieldForm::Plain: object[key] = fieldJson(f, f.get(s)); break;
    case FieldForm::Presence:
      if (!key.empty()) object[key] = true;
      break;
    case FieldForm::NullWhenOff:
      object[key] = std::get<bool>(settingsField(f.switchOf)->get(s)) ? fieldJson(f, f.get(s))
                                                                      : json(nullptr);
      break;
    case FieldForm::NullWhenEmpty: {
      const std::string text = std::get<std::string>(f.get(s));
      object[key] = text.empty() ? json(nullptr) : json(text);
      break;
    }
    case FieldForm::PairFirst:
      object[key] = {fieldJson(f, f.get(s)), fieldJson(fields[i + 1], fields[i + 1].get(s))};
      break;
    case FieldForm::PairSecond:
    case FieldForm::Implied: break;
    }
  }
}

/// Reads every settings field that `node` (a run's object) has into `s`; a group's object is
/// checked for unknown keys, `extra` naming the keys it may hold besides its fields'.
void readFields(const Node& node, DesignSettings& s,
                const std::vector<std::pair<std::string_view, std::string_view>>& extra) {
  std::vector<std::string> checked;
  const std::vector<SettingsField>& fields = settingsFields();
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const SettingsField& f = fields[i];
    const std::string group(f.group), key(f.key);
    if (!group.empty() && !node.has(group)) continue;
    const Node object = group.empty() ? node : node.key(group);
    if (!group.empty() && std::find(checked.begin(), checked.end(), group) == checked.end()) {
      std::vector<std::string_view> keys = fieldKeys(f.group);
      for (const auto& [g, k] : extra)
        if (g == f.group) keys.push_back(k);
      object.requireObject(keys);
      checked.push_back(group);
    }
    switch (f.form) {
    case FieldForm::Plain:
      if (object.has(key)) f.set(s, readField(f, object.key(key)));
      break;
    case FieldForm::Presence:
      f.set(s, key.empty() || !object.has(key) ? true : object.key(key).boolean());
      break;
    case FieldForm::NullWhenOff:
      if (!object.has(key) || object.key(key).raw().is_null()) break;
      f.set(s, readField(f, object.key(key)));
      settingsField(f.switchOf)->set(s, true);
      break;
    case FieldForm::NullWhenEmpty:
      if (object.has(key) && !object.key(key).raw().is_null())
        f.set(s, readField(f, object.key(key)));
      break;
    case FieldForm::PairFirst:
      if (object.has(key)) {
        const Node pair = object.key(key);
        if (pair.arraySize() != 2) pair.fail("expected [lower, upper]");
        f.set(s, readField(f, pair.at(0)));
        fields[i + 1].set(s, readField(fields[i + 1], pair.at(1)));
      }
      break;
    case FieldForm::PairSecond:
    case FieldForm::Implied: break;
    }
  }
}

} // namespace

json fieldJson(const SettingsField& f, const FieldValue& v) {
  switch (f.kind) {
  case FieldKind::Flag: return std::get<bool>(v);
  case FieldKind::Integer: return std::get<std::uint64_t>(v);
  case FieldKind::Real: return jsonNumber(std::get<double>(v));
  case FieldKind::Word:
  case FieldKind::Text: return std::get<std::string>(v);
  }
  return nullptr;
}

FieldValue readField(const SettingsField& f, const Node& n) {
  FieldValue v;
  switch (f.kind) {
  case FieldKind::Flag: v = n.boolean(); break;
  case FieldKind::Integer: v = static_cast<std::uint64_t>(n.unsignedInteger()); break;
  case FieldKind::Real: v = n.number(); break;
  case FieldKind::Word:
  case FieldKind::Text: v = n.string(); break;
  }
  if (const auto problem = fieldProblem(f, v)) n.fail(*problem);
  return v;
}

json designRunJson(const DesignRun& r) {
  const DesignSettings& s = r.settings;
  json parameters = json::array();
  for (const DesignParameter& p : s.parameters)
    parameters.push_back(
        {{"name", p.name()}, {"lower", jsonNumber(p.lower)}, {"upper", jsonNumber(p.upper)}});
  json indices = json::array();
  for (std::size_t k = 0; k < kIndexCount; ++k)
    indices.push_back({{"index", std::string(indexName(kAllIndices[k]))},
                       {"use", s.useIndex[k]},
                       {"weight", jsonNumber(s.weights[k])},
                       {"better", std::string(betterName(s.directions[k]))}});
  json history = json::array();
  for (const GenerationReport& g : r.history)
    history.push_back(reportJson(g));
  json pareto = json::array();
  for (const ParetoPoint& p : r.pareto) {
    json objectives = json::array();
    for (double f : p.objectives)
      objectives.push_back(jsonNumber(f));
    pareto.push_back({{"design", vec(p.design)},
                      {"objectives", objectives},
                      {"evaluation", evaluationJson(p.evaluation)}});
  }
  json doc = {{"id", r.id},
              {"parameters", parameters},
              {"indices", indices},
              {"result", r.resultRobot},
              {"stopped", r.stopped},
              {"best_fitness", jsonNumber(r.bestFitness)},
              {"best", evaluationJson(r.best)},
              {"best_design", vec(r.bestDesign)},
              {"history", history},
              {"pareto_front", pareto}};
  writeFields(doc, s);
  if (doc.contains("structure")) {
    json choices = json::array();
    for (const DesignChoice& c : s.choices) {
      json values = json::array();
      for (double v : c.values) {
        if (c.kind == ChoiceKind::Type) values.push_back(v > 0.5 ? "prismatic" : "revolute");
        else if (std::isnan(v)) values.push_back("free");
        else values.push_back(jsonNumber(v));
      }
      choices.push_back({{"name", c.name()}, {"values", values}});
    }
    doc["structure"]["choices"] = std::move(choices);
  }
  if (!r.structures.empty()) doc["structures"] = structuresJson(r.structures);
  if (!r.bestDrives.empty()) {
    json drives = json::array();
    for (const auto& d : r.bestDrives)
      drives.push_back(d ? driveJson(*d) : json(nullptr));
    doc["best_drives"] = std::move(drives);
  }
  // The checkpoint's reports are the run's history: stored once.
  if (r.checkpoint) doc["checkpoint"] = checkpointJson(*r.checkpoint, false);
  return doc;
}

DesignRun readDesignRun(const Node& node) {
  std::vector<std::string_view> keys = fieldKeys("");
  for (const char* k : {"id", "parameters", "indices", "result", "stopped", "best_fitness", "best",
                        "best_design", "history", "pareto_front", "checkpoint", "best_drives",
                        "structures"})
    keys.push_back(k);
  node.requireObject(keys);
  DesignRun r;
  DesignSettings& s = r.settings;
  readFields(node, s, {{"structure", "choices"}});
  if (node.has("parameters")) {
    const Node ps = node.key("parameters");
    for (std::size_t i = 0, n = ps.arraySize(); i < n; ++i) {
      const Node p = ps.at(i);
      p.requireObject({"name", "lower", "upper"});
      try {
        s.parameters.push_back(parseDesignParameter(p.need("name").string(),
                                                    p.need("lower").number(),
                                                    p.need("upper").number()));
      } catch (const std::invalid_argument& e) {
        p.fail(e.what());
      }
    }
  }
  if (node.has("indices")) {
    const Node list = node.key("indices");
    for (std::size_t i = 0, n = list.arraySize(); i < n; ++i) {
      const Node x = list.at(i);
      x.requireObject({"index", "use", "weight", "better"});
      const Node indexNode = x.need("index");
      const std::string name = indexNode.string();
      const auto index = indexFromName(name);
      if (!index) indexNode.fail("'" + name + "' is not a criterion (" + indexNameList() + ")");
      const auto k = static_cast<std::size_t>(*index);
      s.useIndex[k] = x.has("use") ? x.key("use").boolean() : true;
      s.weights[k] = x.numberOr("weight", 1.0);
      if (s.weights[k] < 0.0) x.key("weight").fail("the weight must not be negative");
      if (x.has("better")) {
        const Node b = x.key("better");
        const std::string better = b.string();
        const auto direction = betterFromName(better);
        if (!direction) b.fail("must be lower or higher, not '" + better + "'");
        s.directions[k] = *direction;
      }
    }
  }
  if (node.has("structure")) {
    const Node st = node.key("structure");
    if (st.has("choices")) {
      const Node list = st.key("choices");
      for (std::size_t i = 0, n = list.arraySize(); i < n; ++i) {
        const Node c = list.at(i);
        c.requireObject({"name", "values"});
        const Node vs = c.need("values");
        std::vector<double> values;
        std::vector<std::string> words;
        for (std::size_t j = 0, m = vs.arraySize(); j < m; ++j) {
          const Node v = vs.at(j);
          if (v.raw().is_string()) {
            const std::string w = v.string();
            if (w == "free") values.push_back(kNaN);
            else if (w == "revolute") values.push_back(0.0);
            else if (w == "prismatic") values.push_back(1.0);
            else v.fail("must be a number, \"free\", \"revolute\" or \"prismatic\", not \"" + w + "\"");
            words.push_back(w);
          } else {
            values.push_back(v.number());
            words.emplace_back();
          }
        }
        try {
          DesignChoice choice = parseDesignChoice(c.need("name").string(), values);
          for (std::size_t j = 0; j < words.size(); ++j) {
            const bool typeWord = words[j] == "revolute" || words[j] == "prismatic";
            if ((choice.kind == ChoiceKind::Type) != typeWord)
              vs.at(j).fail(choice.kind == ChoiceKind::Type
                                ? "a type is \"revolute\" or \"prismatic\""
                                : "must be a number or \"free\"");
          }
          s.choices.push_back(std::move(choice));
        } catch (const std::invalid_argument& e) {
          c.key("name").fail(e.what());
        }
      }
    }
  }
  if (node.has("structures")) r.structures = readStructures(node.key("structures"));
  if (node.has("best_drives")) {
    const Node d = node.key("best_drives");
    for (std::size_t i = 0, n = d.arraySize(); i < n; ++i)
      r.bestDrives.push_back(d.at(i).raw().is_null() ? std::optional<Drive>{}
                                                     : std::optional<Drive>{readDrive(d.at(i))});
  }
  r.id = node.has("id") ? node.key("id").string() : designRunId(s);
  r.resultRobot = node.stringOr("result", "");
  if (node.has("stopped")) r.stopped = node.key("stopped").boolean();
  if (node.has("best_fitness")) r.bestFitness = node.key("best_fitness").numberOrNull(kInf);
  if (node.has("best")) r.best = readEvaluation(node.key("best"));
  if (node.has("best_design")) r.bestDesign = readVector(node.key("best_design"));
  if (node.has("history")) {
    const Node h = node.key("history");
    for (std::size_t i = 0, n = h.arraySize(); i < n; ++i)
      r.history.push_back(readReport(h.at(i)));
  }
  if (node.has("pareto_front")) {
    const Node front = node.key("pareto_front");
    for (std::size_t i = 0, n = front.arraySize(); i < n; ++i) {
      const Node p = front.at(i);
      p.requireObject({"design", "objectives", "evaluation"});
      ParetoPoint point;
      point.design = readVector(p.need("design"));
      const Node f = p.need("objectives");
      for (std::size_t j = 0, m = f.arraySize(); j < m; ++j)
        point.objectives.push_back(f.at(j).numberOrNull(kInf));
      point.evaluation = readEvaluation(p.need("evaluation"));
      r.pareto.push_back(std::move(point));
    }
  }
  if (node.has("checkpoint")) {
    if (!canContinue(s.algorithm))
      node.key("checkpoint")
          .fail("only EvoNorm runs have a checkpoint, not " +
                std::string(algorithmTitle(s.algorithm)) + " runs");
    r.checkpoint = readCheckpoint(node.key("checkpoint"), r.history);
  }
  return r;
}

} // namespace io

std::string designRunToJson(const DesignRun& run) {
  return io::dump(io::designRunJson(run));
}

DesignRun designRunFromJson(const std::string& text) {
  return io::parseWith(text, "design", [](const io::Node& n) { return io::readDesignRun(n); });
}

std::string reportToJson(const GenerationReport& report) {
  return io::dump(io::reportJson(report));
}

std::string checkpointToJson(const DesignCheckpoint& c) {
  return io::dump(io::checkpointJson(c, true));
}

DesignCheckpoint checkpointFromJson(const std::string& text) {
  return io::parseWith(text, "checkpoint",
                       [](const io::Node& n) { return io::readCheckpoint(n, {}); });
}

} // namespace ms
