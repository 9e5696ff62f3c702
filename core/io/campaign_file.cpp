#include "io/campaign_file.hpp"

#include "io/design_json_detail.hpp"
#include "io/drive_catalogue.hpp"
#include "io/read_file.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <set>

namespace ms {
namespace {

using io::json;
using io::Node;

/// A name that is also a file name on every system: letters, digits, '.', '_', '-'; anything
/// else becomes '_'.
std::string fileSafe(const std::string& text, std::size_t maxLength = 64) {
  std::string out;
  for (char c : text) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    out += ok ? c : '_';
  }
  if (out.empty() || out.front() == '.') out.insert(out.begin(), '_');
  return out.substr(0, maxLength);
}

/// One value of one axis: its label (for names and tables) and how it changes the settings.
struct AxisValue {
  std::string label;
  json patch; ///< a JSON merge patch (RFC 7386) onto the run's settings; null: none
  std::string task; ///< the task axis: the key into the campaign's tasks ("" the project's)
};

/// Reads one value of axis `axis` at `node`, checking it against what the campaign defines.
AxisValue readAxisValue(const std::string& axis, const Node& node,
                        const std::map<std::string, json>& variants,
                        const std::map<std::string, Task>& tasks, const Project& project) {
  AxisValue v;
  if (axis == "robot") {
    v.label = node.string();
    if (std::none_of(project.robots.begin(), project.robots.end(),
                     [&](const Robot& r) { return r.name == v.label; })) {
      std::string names;
      for (const Robot& r : project.robots)
        names += (names.empty() ? "" : ", ") + r.name;
      node.fail("no robot \"" + v.label + "\" in the campaign's project (robots: " +
                (names.empty() ? "none" : names) + ")");
    }
    v.patch = {{"template", v.label}};
  } else if (axis == "task") {
    v.label = v.task = node.string();
    if (!tasks.count(v.task)) node.fail("no task \"" + v.task + "\" in the campaign's \"tasks\"");
  } else if (axis == "variant") {
    v.label = node.string();
    const auto found = variants.find(v.label);
    if (found == variants.end())
      node.fail("no variant \"" + v.label + "\" in the campaign's \"variants\"");
    v.patch = found->second;
  } else { // a settings field: algorithm, fitness, population, generations, seed
    const SettingsField& f = *settingsField(axis);
    const FieldValue value = io::readField(f, node);
    v.label = valueText(f, value);
    v.patch = {{std::string(f.key), io::fieldJson(f, value)}};
  }
  return v;
}

/// The values of an axis: an array, or for seeds also {"first": F, "count": N}.
std::vector<AxisValue> readAxis(const std::string& axis, const Node& node,
                                const std::map<std::string, json>& variants,
                                const std::map<std::string, Task>& tasks, const Project& project) {
  std::vector<AxisValue> out;
  if (axis == "seed" && node.raw().is_object()) {
    node.requireObject({"first", "count"});
    const unsigned long long first = node.has("first") ? node.key("first").unsignedInteger() : 1;
    const long long count = node.need("count").integer(1, kMaxCampaignJobs);
    // The last seed must be a seed too (2^64 - 1 and a count of 2 wrapped round to 0).
    if (first > std::numeric_limits<unsigned long long>::max() - static_cast<unsigned long long>(count - 1))
      node.fail(std::to_string(count) + " seeds from " + std::to_string(first) +
                " go beyond the largest seed, 18446744073709551615");
    for (long long k = 0; k < count; ++k) {
      const unsigned long long seed = first + static_cast<unsigned long long>(k);
      out.push_back({std::to_string(seed), json{{"seed", seed}}, {}});
    }
    return out;
  }
  const std::size_t n = node.arraySize();
  if (n == 0) node.fail("an axis needs at least one value");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(readAxisValue(axis, node.at(i), variants, tasks, project));
    if (!seen.insert(out.back().label).second)
      node.at(i).fail("\"" + out.back().label + "\" is in this axis twice");
  }
  return out;
}

/// A run before it is a job: one value (or none: the default) per axis, and where it was made.
struct Draft {
  std::map<std::string, AxisValue> values;
  std::string where; ///< "axes" product or "runs[i]"
};

/// The settings' label of an axis the draft leaves at the campaign's default.
std::string defaultLabel(const std::string& axis, const DesignRun& run) {
  const DesignSettings& s = run.settings;
  if (axis == "robot") return s.templateRobot;
  if (axis == "task") return "project";
  if (axis == "variant") return "base";
  return fieldText(*settingsField(axis), s);
}

/// How an axis value shows in a job's name.
std::string namePart(const std::string& axis, const std::string& label) {
  if (axis == "population") return "p" + label;
  if (axis == "generations") return "g" + label;
  if (axis == "seed") return "s" + label;
  return label;
}

CampaignPlan readPlan(const Node& root, const std::filesystem::path& folder) {
  root.requireObject({"format", "campaign", "project", "threads", "tasks", "settings", "variants",
                      "axes", "runs"});
  if (root.has("format") && root.key("format").string() != "manipulator-studio-campaign")
    root.key("format").fail("is not \"manipulator-studio-campaign\"");
  CampaignPlan plan;
  plan.name = root.need("campaign").string();
  if (plan.name.empty() || fileSafe(plan.name) != plan.name)
    root.key("campaign").fail("a campaign's name is made of letters, digits, '.', '_' and '-' "
                              "(at most 64, not starting with '.'), not '" + plan.name + "'");
  if (root.has("threads")) plan.threads = static_cast<int>(root.key("threads").integer(1, 1024));

  const auto resolve = [&](const std::string& file) {
    const std::filesystem::path p(file);
    return (p.is_absolute() ? p : folder / p).lexically_normal();
  };
  const Node projectNode = root.need("project");
  const std::filesystem::path projectFile = resolve(projectNode.string());
  Project project;
  try {
    project = loadProject(projectFile);
  } catch (const std::exception& e) {
    projectNode.fail(e.what());
  }

  std::map<std::string, Task> tasks{{"project", project.task}};
  if (root.has("tasks")) {
    const Node t = root.key("tasks");
    if (!t.raw().is_object()) t.fail("expected an object of task names and project files");
    for (auto it = t.raw().begin(); it != t.raw().end(); ++it) {
      const Node file = t.key(it.key());
      if (it.key().empty() || fileSafe(it.key()) != it.key())
        file.fail("a task's name is made of letters, digits, '.', '_' and '-'");
      try {
        tasks[it.key()] = loadProject(resolve(file.string())).task;
      } catch (const ProjectError& e) {
        file.fail(e.what());
      }
    }
  }

  // The settings every run starts from; the catalogue file relative to the campaign.
  json base = json::object();
  if (root.has("settings")) {
    base = root.key("settings").raw();
    io::readDesignRun(root.key("settings")); // its own errors, with its own path
  }
  // A drive catalogue file named in the settings is relative to the campaign file too.
  const auto resolveCatalogue = [&](json& settings) {
    if (settings.is_object() && settings.contains("drives") && settings["drives"].is_object() &&
        settings["drives"].contains("catalogue") && settings["drives"]["catalogue"].is_string())
      settings["drives"]["catalogue"] =
          resolve(settings["drives"]["catalogue"].get<std::string>()).string();
  };
  resolveCatalogue(base);
  if (!base.contains("template") && !project.robots.empty())
    base["template"] = project.robots.front().name;

  std::map<std::string, json> variants;
  if (root.has("variants")) {
    const Node v = root.key("variants");
    if (!v.raw().is_object()) v.fail("expected an object of variant names and settings");
    for (auto it = v.raw().begin(); it != v.raw().end(); ++it) {
      const Node patch = v.key(it.key());
      if (it.key().empty() || fileSafe(it.key()) != it.key())
        patch.fail("a variant's name is made of letters, digits, '.', '_' and '-'");
      json merged = base;
      merged.merge_patch(patch.raw());
      io::readDesignRun(Node(merged, patch.path(), ""));
      json p = patch.raw();
      resolveCatalogue(p);
      variants[it.key()] = p;
    }
  }

  // The drafts: the product of the axes, then the listed runs.
  std::vector<Draft> drafts;
  if (root.has("axes")) {
    const Node axes = root.key("axes");
    axes.requireObject({"robot", "task", "variant", "algorithm", "fitness", "population",
                        "generations", "seed"});
    drafts.push_back({{}, "axes"});
    for (const char* axis : kCampaignAxes) {
      if (!axes.has(axis)) continue;
      const std::vector<AxisValue> values = readAxis(axis, axes.key(axis), variants, tasks, project);
      if (drafts.size() * values.size() > kMaxCampaignJobs)
        axes.fail("the product of the axes has more than " + std::to_string(kMaxCampaignJobs) +
                  " runs");
      std::vector<Draft> next;
      next.reserve(drafts.size() * values.size());
      for (const Draft& d : drafts)
        for (const AxisValue& v : values) {
          Draft e = d;
          e.values[axis] = v;
          next.push_back(std::move(e));
        }
      drafts = std::move(next);
    }
  }
  if (root.has("runs")) {
    const Node runs = root.key("runs");
    const std::size_t n = runs.arraySize();
    if (drafts.size() + n > kMaxCampaignJobs)
      runs.fail("a campaign has at most " + std::to_string(kMaxCampaignJobs) + " runs");
    for (std::size_t i = 0; i < n; ++i) {
      const Node run = runs.at(i);
      run.requireObject({"robot", "task", "variant", "algorithm", "fitness", "population",
                         "generations", "seed"});
      Draft d{{}, run.path()};
      for (const char* axis : kCampaignAxes)
        if (run.has(axis))
          d.values[axis] = readAxisValue(axis, run.key(axis), variants, tasks, project);
      drafts.push_back(std::move(d));
    }
  }
  if (drafts.empty()) drafts.push_back({{}, "settings"});

  // Each draft's settings and labels; the name shows the axes whose label varies.
  std::vector<DesignRun> runs;
  std::vector<std::vector<std::pair<std::string, std::string>>> labels;
  for (const Draft& d : drafts) {
    json s = base;
    for (const char* axis : kCampaignAxes) {
      const auto it = d.values.find(axis);
      if (it != d.values.end() && !it->second.patch.is_null()) s.merge_patch(it->second.patch);
    }
    runs.push_back(io::readDesignRun(Node(s, d.where, "")));
    std::vector<std::pair<std::string, std::string>> l;
    for (const char* axis : kCampaignAxes) {
      const auto it = d.values.find(axis);
      l.emplace_back(axis, it != d.values.end() ? it->second.label : defaultLabel(axis, runs.back()));
    }
    labels.push_back(std::move(l));
  }
  std::vector<bool> varies(std::size(kCampaignAxes), false);
  for (std::size_t a = 0; a < varies.size(); ++a)
    for (const auto& l : labels)
      varies[a] = varies[a] || l[a].second != labels.front()[a].second;
  const std::size_t width = std::max<std::size_t>(4, std::to_string(drafts.size() - 1).size());

  std::vector<Problem> problems;
  std::map<std::string, std::shared_ptr<const DriveCatalogue>> catalogues;
  for (std::size_t i = 0; i < drafts.size(); ++i) {
    CampaignJob job;
    job.index = i;
    job.labels = labels[i];
    std::string name = std::to_string(i);
    name.insert(name.begin(), width - name.size(), '0');
    for (std::size_t a = 0; a < varies.size(); ++a)
      if (varies[a]) name += "-" + fileSafe(namePart(job.labels[a].first, job.labels[a].second));
    job.name = name.substr(0, 200); // unique: it starts with the index
    const DesignRun& run = runs[i];
    const auto robot = std::find_if(project.robots.begin(), project.robots.end(), [&](const Robot& r) {
      return r.name == run.settings.templateRobot;
    });
    const auto taskValue = drafts[i].values.find("task");
    const Task& task = tasks.at(taskValue == drafts[i].values.end() ? "project" : taskValue->second.task);
    if (robot == project.robots.end()) {
      problems.push_back({"jobs[" + std::to_string(i) + "] " + job.name,
                          "template: no robot \"" + run.settings.templateRobot +
                              "\" in the campaign's project",
                          ProblemCode::NotANumber, {}});
      continue;
    }
    job.input.robots = {*robot};
    job.input.task = task;
    job.input.designs = {run};
    DesignJob check;
    check.settings = run.settings;
    check.templ = *robot;
    check.task = task;
    try {
      if (check.settings.drives.use) { // each file read once for the whole plan
        auto& c = catalogues[check.settings.drives.catalogueFile];
        if (!c) {
          loadRunCatalogue(check.settings.drives);
          c = check.settings.drives.catalogue;
        }
        check.settings.drives.catalogue = c;
      }
      for (Problem p : validate(check)) {
        p.path = "jobs[" + std::to_string(i) + "] " + job.name + (p.path.empty() ? "" : ": " + p.path);
        problems.push_back(std::move(p));
      }
    } catch (const std::exception& e) {
      problems.push_back({"jobs[" + std::to_string(i) + "] " + job.name, e.what(),
                          ProblemCode::NotANumber, {}});
    }
    plan.jobs.push_back(std::move(job));
  }
  if (!problems.empty()) throw ValidationError(std::move(problems));
  return plan;
}

} // namespace

CampaignPlan parseCampaign(const std::string& text, const std::filesystem::path& folder,
                           const std::string& sourceName) {
  const json doc = io::parseJson(text, sourceName);
  try {
    return readPlan(Node(doc, "", sourceName), folder);
  } catch (const ProjectError& e) {
    if (!e.where().empty()) throw;
    throw ProjectError(sourceName, e.path(), std::string(e.what()).substr(e.path().size() + 2));
  }
}

CampaignPlan readCampaign(const std::filesystem::path& file) {
  std::string text;
  try {
    text = readFileLimited(file);
  } catch (const std::runtime_error& e) {
    throw ProjectError(file.string(), "", e.what());
  }
  return parseCampaign(text, file.parent_path(), file.string());
}

std::string manifestToJson(const CampaignPlan& plan) {
  json jobs = json::array();
  for (const CampaignJob& j : plan.jobs) {
    json labels = json::object();
    for (const auto& [axis, value] : j.labels)
      labels[axis] = value;
    jobs.push_back({{"index", j.index}, {"name", j.name}, {"labels", labels}});
  }
  const json doc{{"format", "manipulator-studio-campaign-plan"},
                 {"campaign", plan.name},
                 {"threads", plan.threads},
                 {"jobs", jobs}};
  return doc.dump(2) + "\n";
}

CampaignPlan manifestFromJson(const std::string& text, const std::string& sourceName) {
  const json doc = io::parseJson(text, sourceName);
  const Node root(doc, "", sourceName);
  root.requireObject({"format", "campaign", "threads", "jobs"});
  if (root.need("format").string() != "manipulator-studio-campaign-plan")
    root.key("format").fail("is not \"manipulator-studio-campaign-plan\" (is this a campaign's "
                            "manifest.json?)");
  CampaignPlan plan;
  plan.name = root.need("campaign").string();
  plan.threads = static_cast<int>(root.need("threads").integer(1, 1024));
  const Node jobs = root.need("jobs");
  std::set<std::string> names;
  for (std::size_t i = 0, n = jobs.arraySize(); i < n; ++i) {
    const Node j = jobs.at(i);
    j.requireObject({"index", "name", "labels"});
    CampaignJob job;
    job.index = static_cast<std::size_t>(j.need("index").integer(0, kMaxCampaignJobs));
    if (job.index != i) j.key("index").fail("is " + std::to_string(job.index) + ", expected " + std::to_string(i));
    job.name = j.need("name").string();
    if (job.name.empty() || fileSafe(job.name, 256) != job.name ||
        !names.insert(job.name).second)
      j.key("name").fail("'" + job.name + "' is not a unique file-safe job name");
    const Node labels = j.need("labels");
    for (const char* axis : kCampaignAxes)
      job.labels.emplace_back(axis, labels.has(axis) ? labels.key(axis).string() : "");
    plan.jobs.push_back(std::move(job));
  }
  return plan;
}

} // namespace ms
