#include "campaign/campaign_merge.hpp"

#include "design/algorithms.hpp"
#include "io/atomic_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <thread>

#include <unistd.h>

namespace ms {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
double numberOf(const json& j) { return j.is_number() ? j.get<double>() : kNaN; }

/// The objectives a run's Pareto front is over: fronts of runs with the same key are comparable.
std::string objectivesKey(const DesignSettings& s) {
  std::ostringstream k;
  for (std::size_t i = 0; i < kIndexCount; ++i)
    k << (s.useIndex[i] ? (s.directions[i] == Better::Lower ? 'l' : 'h') : '-');
  k << (s.gci.use ? "g" : "") << (s.path.use ? "p" : "") << (s.drives.use ? "d" : "")
    << (s.structure.joints ? "j" : "") << (s.structure.closedForm ? "c" : "");
  return k.str();
}

std::string fitnessKey(const DesignSettings& s) { // fitnessKind()
  std::ostringstream k;
  k.precision(17);
  const bool front = algorithmInfo(s.algorithm).multiObjective;
  k << (front ? "front " : s.fitness == FitnessForm::Thesis ? "thesis " : "weighted ")
    << objectivesKey(s);
  if (!front && s.fitness == FitnessForm::Weighted) {
    for (std::size_t i = 0; i < kIndexCount; ++i)
      if (s.useIndex[i]) k << ' ' << s.weights[i];
    k << " g" << (s.gci.use ? s.gci.weight : 0.0) << " d" << (s.drives.use ? s.drives.weight : 0.0)
      << " j" << (s.structure.joints ? s.structure.jointsWeight : 0.0) << " c"
      << (s.structure.closedForm ? s.structure.closedFormWeight : 0.0);
  }
  return k.str();
}

bool dominates(const std::vector<double>& a, const std::vector<double>& b) {
  bool better = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] > b[i]) return false;
    better = better || a[i] < b[i];
  }
  return better;
}

} // namespace

std::string fitnessKind(const DesignSettings& settings) { return fitnessKey(settings); }

std::size_t CampaignSummary::count(JobState state) const {
  return static_cast<std::size_t>(
      std::count_if(rows.begin(), rows.end(), [&](const CampaignRow& r) { return r.state == state; }));
}

namespace {

/// One job's row from its files (job names are unique, so each designed robot is named after
/// its job).
CampaignRow jobRow(const fs::path& dir, const CampaignPlan& plan, const CampaignJob& job) {
  JobStatus status = jobStatus(dir, job);
  CampaignRow r;
  r.index = job.index;
  r.job = job.name;
  r.labels = job.labels;
  r.state = status.state;
  r.message = status.message;
  r.generationsDone = status.generationsDone;
  r.generations = status.generations;
  r.seconds = status.seconds;
  r.evaluations = status.evaluations;
  r.task = job.input.task;
  r.waypoints = static_cast<int>(job.input.task.waypoints.size());
  if (status.result) {
    const DesignRun& run = *status.result;
    r.reached = run.best.reached;
    r.qep = run.best.qep;
    r.fitness = run.bestFitness;
    r.indices = run.best.indices;
    r.fitnessKind = fitnessKey(run.settings);
    const std::vector<DesignParameter>& ps = run.settings.parameters;
    for (std::size_t k = 0; k < ps.size() && static_cast<Eigen::Index>(k) < run.bestDesign.size(); ++k)
      r.designedValues.emplace_back(ps[k].name(), run.bestDesign(static_cast<Eigen::Index>(k)));
    if (status.resultProject)
      for (const Robot& robot : status.resultProject->robots)
        if (!run.resultRobot.empty() && robot.name == run.resultRobot) {
          Robot designed = robot;
          designed.name = job.name;
          std::string labels;
          for (const auto& [axis, value] : job.labels)
            labels += (labels.empty() ? "" : ", ") + axis + " " + value;
          designed.description = "Campaign " + plan.name + ", job " + job.name + " (" + labels +
                                 "): " + robot.description;
          r.designed = std::move(designed);
        }
    r.run = *status.result;
  }
  return r;
}

} // namespace

CampaignSummary summarizeCampaign(const fs::path& dir, const CampaignPlan& plan) {
  CampaignSummary s;
  s.campaign = plan.name;
  for (const CampaignJob& job : plan.jobs)
    s.rows.push_back(jobRow(dir, plan, job));
  if (!s.rows.empty())
    for (std::size_t a = 0; a < s.rows.front().labels.size(); ++a) {
      bool varies = false;
      for (const CampaignRow& r : s.rows)
        varies = varies || r.labels[a].second != s.rows.front().labels[a].second;
      if (varies) s.varying.push_back(s.rows.front().labels[a].first);
    }
  return s;
}

std::size_t refreshSummary(CampaignSummary& summary, const fs::path& dir,
                           const CampaignPlan& plan) {
  if (summary.rows.size() != plan.jobs.size()) {
    summary = summarizeCampaign(dir, plan);
    return plan.jobs.size();
  }
  std::size_t read = 0;
  for (std::size_t i = 0; i < plan.jobs.size(); ++i)
    if (summary.rows[i].state != JobState::Finished) {
      summary.rows[i] = jobRow(dir, plan, plan.jobs[i]);
      ++read;
    }
  return read;
}

namespace {

std::string labelOf(const CampaignRow& r, const std::string& axis) {
  for (const auto& [a, v] : r.labels)
    if (a == axis) return v;
  return std::string();
}

} // namespace

std::vector<RowBests> rowBests(const CampaignSummary& s) {
  std::vector<RowBests> best(s.rows.size());
  // Marks the rows whose `value` (NaN: none; smaller is better) is the least of their group's
  // finished rows.
  const auto mark = [&](auto value, auto group, auto flag) {
    std::map<std::string, double> least;
    for (const CampaignRow& r : s.rows) {
      const double v = value(r);
      if (r.state != JobState::Finished || std::isnan(v)) continue;
      auto [it, fresh] = least.emplace(group(r), v);
      if (!fresh) it->second = std::min(it->second, v);
    }
    for (std::size_t i = 0; i < s.rows.size(); ++i) {
      const CampaignRow& r = s.rows[i];
      const double v = value(r);
      const auto it = least.find(group(r));
      flag(best[i]) = r.state == JobState::Finished && !std::isnan(v) && it != least.end() &&
                      v == it->second;
    }
  };
  const auto all = [](const CampaignRow&) { return std::string(); };
  mark([](const CampaignRow& r) { return -static_cast<double>(r.reached); }, all,
       [](RowBests& b) -> bool& { return b.reached; });
  mark([](const CampaignRow& r) { return r.qep; }, all, [](RowBests& b) -> bool& { return b.qep; });
  // Fitness values compare only where they mean the same (fitnessKey()).
  mark([](const CampaignRow& r) { return r.fitness; },
       [](const CampaignRow& r) { return r.fitnessKind.empty() ? labelOf(r, "fitness") : r.fitnessKind; },
       [](RowBests& b) -> bool& { return b.fitness; });
  // An index mean is over the reached waypoints: only runs that reach every waypoint compete
  // (a run that reached 7 of 9 was marked best on two indices).
  for (std::size_t k = 0; k < kIndexCount; ++k) {
    const double sign = indexDirection(kAllIndices[k]) == Better::Lower ? 1.0 : -1.0;
    mark([&](const CampaignRow& r) { return r.reached == r.waypoints ? sign * r.indices[k] : kNaN; },
         all, [k](RowBests& b) -> bool& { return b.indices[k]; });
  }
  return best;
}

namespace {

/// The free quantities of the finished runs, in the order they first appear.
std::vector<std::string> designedNames(const CampaignSummary& s) {
  std::vector<std::string> names;
  for (const CampaignRow& r : s.rows)
    if (r.state == JobState::Finished)
      for (const auto& [name, value] : r.designedValues)
        if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  return names;
}

} // namespace

std::string summaryTable(const CampaignSummary& s, TableFormat format) {
  std::vector<std::string> header{"job"};
  for (const std::string& axis : s.varying)
    header.push_back(axis);
  const std::size_t first = header.size();
  header.insert(header.end(), {"reached", "QEP", "fitness"});
  for (Index i : kAllIndices)
    header.push_back(std::string(indexName(i)));
  // The designed parameters, after the results: empty where a run does not design one.
  const std::vector<std::string> designed = designedNames(s);
  header.insert(header.end(), designed.begin(), designed.end());

  const std::vector<RowBests> bests = rowBests(s);
  std::vector<std::vector<std::string>> rows;
  std::vector<std::vector<bool>> best;
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    const CampaignRow& r = s.rows[i];
    if (r.state != JobState::Finished) continue;
    std::vector<std::string> row{r.job};
    for (const std::string& axis : s.varying)
      row.push_back(labelOf(r, axis));
    row.push_back(std::to_string(r.reached) + "/" + std::to_string(r.waypoints));
    row.push_back(formatNumber(r.qep));
    row.push_back(formatNumber(r.fitness));
    for (double v : r.indices)
      row.push_back(formatNumber(v));
    const auto& values = r.designedValues;
    for (const std::string& name : designed) {
      const auto it = std::find_if(values.begin(), values.end(),
                                   [&](const auto& v) { return v.first == name; });
      row.push_back(it == values.end() ? std::string() : formatNumber(it->second));
    }
    rows.push_back(std::move(row));
    std::vector<bool> marks(first, false);
    marks.insert(marks.end(), {bests[i].reached, bests[i].qep, bests[i].fitness});
    marks.insert(marks.end(), bests[i].indices.begin(), bests[i].indices.end());
    best.push_back(std::move(marks));
  }
  return markedTable(header, rows, best, format, static_cast<int>(first),
                     "(* best of the finished runs in that column: fitness among runs whose "
                     "fitness means the same, indices among runs that reach every waypoint)");
}

bool hasSeedMeans(const CampaignSummary& s) {
  return std::find(s.varying.begin(), s.varying.end(), "seed") != s.varying.end();
}

std::string seedMeansTable(const CampaignSummary& s, TableFormat format) {
  // Groups: the finished rows with the same labels but the seed, in the order they first appear.
  std::vector<std::string> axes;
  for (const std::string& a : s.varying)
    if (a != "seed") axes.push_back(a);
  std::vector<std::vector<std::string>> keys;
  std::vector<std::vector<const CampaignRow*>> groups;
  std::map<std::vector<std::string>, std::size_t> groupOf; // a key's group (10,000 jobs)
  for (const CampaignRow& r : s.rows) {
    if (r.state != JobState::Finished) continue;
    std::vector<std::string> key;
    for (const std::string& a : axes)
      key.push_back(labelOf(r, a));
    const auto [it, fresh] = groupOf.emplace(key, keys.size());
    if (fresh) {
      keys.push_back(std::move(key));
      groups.emplace_back();
    }
    groups[it->second].push_back(&r);
  }
  std::vector<std::string> header = axes;
  header.insert(header.end(), {"runs", "reached all", "QEP", "fitness"});
  for (Index i : kAllIndices)
    header.push_back(std::string(indexName(i)));
  std::vector<std::vector<std::string>> rows;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto& rs = groups[g];
    // The mean of the defined values ("undefined" when none is); QEP and fitness over every
    // run, the indices over the runs that reach every waypoint, as the summary marks them.
    const auto mean = [&](auto value, bool reachedOnly) {
      double sum = 0.0;
      int count = 0;
      for (const CampaignRow* r : rs) {
        const double v = value(*r);
        if (std::isnan(v) || (reachedOnly && r->reached != r->waypoints)) continue;
        sum += v;
        ++count;
      }
      return count > 0 ? sum / count : kNaN;
    };
    int all = 0;
    for (const CampaignRow* r : rs)
      all += r->reached == r->waypoints;
    std::vector<std::string> row = keys[g];
    row.push_back(std::to_string(rs.size()));
    row.push_back(std::to_string(all));
    row.push_back(formatNumber(mean([](const CampaignRow& r) { return r.qep; }, false)));
    // A fitness mean only where the group's fitness values mean the same.
    bool oneMeaning = true;
    for (const CampaignRow* r : rs)
      oneMeaning = oneMeaning && r->fitnessKind == rs.front()->fitnessKind &&
                   labelOf(*r, "fitness") == labelOf(*rs.front(), "fitness");
    row.push_back(oneMeaning ? formatNumber(mean([](const CampaignRow& r) { return r.fitness; }, false))
                             : std::string("mixed"));
    for (std::size_t k = 0; k < kIndexCount; ++k)
      row.push_back(formatNumber(mean([k](const CampaignRow& r) { return r.indices[k]; }, true)));
    rows.push_back(std::move(row));
  }
  return plainTable(header, rows, format, static_cast<int>(axes.size()));
}

std::string paretoUnionCsv(const CampaignSummary& s) {
  struct Point {
    const CampaignRow* row;
    std::size_t index;
    const ParetoPoint* point;
    std::string key;
  };
  std::vector<Point> points;
  for (const CampaignRow& r : s.rows)
    if (r.state == JobState::Finished && r.run)
      for (std::size_t i = 0; i < r.run->pareto.size(); ++i)
        points.push_back({&r, i, &r.run->pareto[i], objectivesKey(r.run->settings)});
  std::size_t objectives = 0;
  for (const Point& p : points)
    objectives = std::max(objectives, p.point->objectives.size());
  std::ostringstream out;
  out << "job,point,objectives";
  for (std::size_t k = 0; k < objectives; ++k)
    out << ",f" << k + 1;
  out << ",qep,reached";
  for (Index i : kAllIndices)
    out << "," << indexName(i);
  out << ",non_dominated\n";
  for (const Point& p : points) {
    bool dominated = false;
    for (const Point& q : points)
      dominated = dominated || (q.key == p.key &&
                                q.point->objectives.size() == p.point->objectives.size() &&
                                dominates(q.point->objectives, p.point->objectives));
    out << csvField(p.row->job) << "," << p.index << "," << p.key;
    for (std::size_t k = 0; k < objectives; ++k)
      out << "," << (k < p.point->objectives.size() ? formatNumber(p.point->objectives[k], 17) : "");
    out << "," << formatNumber(p.point->evaluation.qep, 17) << "," << p.point->evaluation.reached;
    for (double v : p.point->evaluation.indices)
      out << "," << formatNumber(v, 17);
    out << "," << (dominated ? 0 : 1) << "\n";
  }
  return out.str();
}

Project bestDesignsProject(const CampaignSummary& s) {
  Project p;
  bool haveTask = false;
  for (const CampaignRow& r : s.rows) {
    if (!r.designed) continue;
    p.robots.push_back(*r.designed);
    if (!haveTask && r.task) {
      p.task = *r.task;
      haveTask = true;
    }
  }
  return p;
}

std::string summaryToJson(const CampaignSummary& s) {
  json rows = json::array();
  for (const CampaignRow& r : s.rows) {
    json labels = json::object();
    for (const auto& [axis, value] : r.labels)
      labels[axis] = value;
    json indices = json::object();
    for (std::size_t k = 0; k < kIndexCount; ++k)
      indices[std::string(indexName(kAllIndices[k]))] = number(r.indices[k]);
    json row{{"index", r.index},
             {"job", r.job},
             {"labels", labels},
             {"state", std::string(jobStateName(r.state))},
             {"generations_done", r.generationsDone},
             {"generations", r.generations}};
    if (!r.message.empty()) row["message"] = r.message;
    if (r.state == JobState::Finished)
      row.update(json{{"reached", r.reached},
                      {"waypoints", r.waypoints},
                      {"qep", number(r.qep)},
                      {"fitness", number(r.fitness)},
                      {"indices", indices}});
    if (!r.fitnessKind.empty()) row["fitness_kind"] = r.fitnessKind;
    if (!r.designedValues.empty()) {
      json designed = json::array();
      for (const auto& [name, value] : r.designedValues)
        designed.push_back(json{{"name", name}, {"value", number(value)}});
      row["designed"] = std::move(designed);
    }
    if (r.designed) row["robot"] = r.designed->name;
    rows.push_back(std::move(row));
  }
  json varying = s.varying;
  const json doc{{"format", "manipulator-studio-campaign-summary"},
                 {"campaign", s.campaign},
                 {"varying", varying},
                 {"rows", rows}};
  return doc.dump(2) + "\n";
}

CampaignSummary summaryFromJson(const std::string& text, const std::string& sourceName) {
  CampaignSummary s;
  try {
    const json doc = json::parse(text);
    if (doc.at("format").get<std::string>() != "manipulator-studio-campaign-summary")
      throw std::invalid_argument("format: is not \"manipulator-studio-campaign-summary\"");
    s.campaign = doc.at("campaign").get<std::string>();
    s.varying = doc.at("varying").get<std::vector<std::string>>();
    for (const json& row : doc.at("rows")) {
      CampaignRow r;
      r.index = row.at("index").get<std::size_t>();
      r.job = row.at("job").get<std::string>();
      for (const char* axis : kCampaignAxes)
        if (row.at("labels").contains(axis))
          r.labels.emplace_back(axis, row.at("labels").at(axis).get<std::string>());
      const std::string state = row.at("state").get<std::string>();
      for (JobState st : {JobState::Pending, JobState::Running, JobState::Interrupted,
                          JobState::Finished, JobState::Failed})
        if (jobStateName(st) == state) r.state = st;
      r.message = row.value("message", "");
      r.generationsDone = row.at("generations_done").get<int>();
      r.generations = row.at("generations").get<int>();
      if (r.state == JobState::Finished) {
        r.reached = row.at("reached").get<int>();
        r.waypoints = row.at("waypoints").get<int>();
        r.qep = numberOf(row.at("qep"));
        r.fitness = numberOf(row.at("fitness"));
        // A summary merged before a criterion existed does not name it: undefined.
        const auto& indices = row.at("indices");
        for (const Criterion& c : criteria())
          r.indices[slot(c.id)] = indices.contains(c.name) ? numberOf(indices.at(std::string(c.name)))
                                                           : std::numeric_limits<double>::quiet_NaN();
        // Older summaries have neither: then the label stands for the kind, and no columns.
        r.fitnessKind = row.value("fitness_kind", "");
        if (row.contains("designed"))
          for (const json& d : row.at("designed"))
            r.designedValues.emplace_back(d.at("name").get<std::string>(), numberOf(d.at("value")));
      }
      if (row.contains("robot")) {
        Robot placeholder;
        placeholder.name = row.at("robot").get<std::string>();
        r.designed = placeholder; // the robot itself comes from best-designs.json
      }
      s.rows.push_back(std::move(r));
    }
  } catch (const std::exception& e) {
    throw ProjectError(sourceName, "", std::string("not a campaign summary: ") + e.what());
  }
  return s;
}

void writeSummary(const CampaignSummary& s, const fs::path& out, WriteMode mode) {
  const fs::path absolute = fs::absolute(out).lexically_normal();
  auto refuseWhatIsThere = [&] {
    if (!fs::exists(absolute) || fs::is_empty(absolute)) return;
    if (!fs::exists(absolute / "summary.json"))
      throw std::runtime_error(out.string() + ": exists and holds other files than a summary; "
                                              "merge into a new or empty folder");
    if (mode == WriteMode::NoReplace)
      throw FileExistsError(out.string() + ": holds a merged summary already; give --force to "
                                           "replace it");
  };
  refuseWhatIsThere();
  const fs::path parent = absolute.parent_path();
  fs::create_directories(parent);
  // This process and thread: two merges, in two processes or two threads, never share a name.
  const std::string tag = std::to_string(::getpid()) + "-" +
                          std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id()));
  const fs::path partial = parent / (absolute.filename().string() + ".partial-" + tag);
  const fs::path replaced = parent / (absolute.filename().string() + ".replaced-" + tag);
  std::error_code ignored;
  fs::remove_all(partial, ignored);
  try {
    fs::create_directories(partial);
    writeFileAtomically(partial / "summary.csv", summaryTable(s, TableFormat::Csv));
    writeFileAtomically(partial / "summary.md", summaryTable(s, TableFormat::Markdown));
    writeFileAtomically(partial / "summary.tex", summaryTable(s, TableFormat::Latex));
    writeFileAtomically(partial / "summary.txt", summaryTable(s, TableFormat::Text));
    writeFileAtomically(partial / "summary.json", summaryToJson(s));
    const bool fronts = std::any_of(s.rows.begin(), s.rows.end(), [](const CampaignRow& r) {
      return r.run && !r.run->pareto.empty();
    });
    if (fronts) writeFileAtomically(partial / "pareto.csv", paretoUnionCsv(s));
    if (hasSeedMeans(s)) {
      writeFileAtomically(partial / "means.csv", seedMeansTable(s, TableFormat::Csv));
      writeFileAtomically(partial / "means.md", seedMeansTable(s, TableFormat::Markdown));
      writeFileAtomically(partial / "means.tex", seedMeansTable(s, TableFormat::Latex));
      writeFileAtomically(partial / "means.txt", seedMeansTable(s, TableFormat::Text));
    }
    saveProject(bestDesignsProject(s), partial / "best-designs.json", WriteMode::NoReplace);
    // Another merge may have written the folder while this one wrote its files: look again.
    refuseWhatIsThere();
    // Without Replace the rename alone decides (it fails on a folder another merge filled
    // since the look above); with it, the earlier summary is moved aside first.
    const bool replacing =
        mode == WriteMode::Replace && fs::exists(absolute) && !fs::is_empty(absolute);
    if (replacing) fs::rename(absolute, replaced); // the earlier summary, removed below
    std::error_code ec;
    fs::rename(partial, absolute, ec); // replaces an empty folder, never a full one
    if (ec)
      throw std::runtime_error(out.string() + ": another merge wrote this folder meanwhile (" +
                               ec.message() + "); it holds that merge's summary");
    if (replacing) fs::remove_all(replaced, ignored);
  } catch (...) {
    fs::remove_all(partial, ignored);
    fs::remove_all(replaced, ignored);
    throw;
  }
}

CampaignSummary readSummary(const fs::path& out) {
  CampaignSummary s = summaryFromJson(readCampaignFile(out / "summary.json"), (out / "summary.json").string());
  const Project best = loadProject(out / "best-designs.json");
  for (CampaignRow& r : s.rows) {
    if (!r.designed) continue;
    const auto it = std::find_if(best.robots.begin(), best.robots.end(),
                                 [&](const Robot& robot) { return robot.name == r.designed->name; });
    if (it == best.robots.end())
      throw ProjectError((out / "best-designs.json").string(), "",
                         "has no robot \"" + r.designed->name + "\" of job " + r.job);
    r.designed = *it;
    r.task = best.task;
  }
  return s;
}

} // namespace ms
