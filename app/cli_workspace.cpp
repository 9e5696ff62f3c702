// manipulator-cli workspace: the robot's workspace sampled over its joint space
// (core/workspace/workspace.hpp), every estimate with its 95 % interval; the sampled cloud to
// CSV or VTK PolyData.

#include "cli_common.hpp"
#include "cli_output.hpp"

#include "io/workspace_export.hpp"
#include "workspace/workspace.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

namespace ms::cli {
namespace {

using nlohmann::json;

struct WorkspaceCli {
  long samples = 100000;
  int replicas = 8;
  std::string region;
  std::string sequence = "sobol";
  double resolution = 0.0;
  std::string dexterous;
  bool volumeOnly = false;
};

/// --dexterous: "yaw:N" (N yaw angles of a full turn, rows x, y, yaw), "cone:x,y,z,angle,N"
/// (the tool's z axis in the cone of half-angle `angle` degrees about (x, y, z): the axis and N
/// rim directions, full pose) or "rpy:r,p,y[;r,p,y...]" in degrees (full pose).
DexterityOptions parseDexterity(const std::string& spec) {
  DexterityOptions d;
  const std::size_t colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::string rest = colon == std::string::npos ? "" : spec.substr(colon + 1);
  if (kind == "yaw") {
    const std::vector<double> v = parseList(rest, "--dexterous yaw:N");
    if (v.size() != 1 || !(v[0] >= 1.0) || v[0] != std::floor(v[0]) || v[0] > 3600)
      throw std::invalid_argument("--dexterous yaw:N takes a whole number of angles, 1 to 3600");
    d.orientations = planarOrientations(static_cast<int>(v[0]));
    d.rows = ComponentMask::position();
    d.rows.set(ComponentMask::Yaw);
  } else if (kind == "cone") {
    const std::vector<double> v = parseList(rest, "--dexterous cone:x,y,z,angle,N");
    if (v.size() != 5 || v[4] < 0 || v[4] != std::floor(v[4]) || v[4] > 3600)
      throw std::invalid_argument("--dexterous cone:x,y,z,angle,N: an axis, a half-angle in "
                                  "degrees and a whole number of rim directions");
    d.orientations = coneOrientations({v[0], v[1], v[2]}, v[3] * kDeg, static_cast<int>(v[4]));
  } else if (kind == "rpy") {
    std::stringstream in(rest);
    std::string one;
    while (std::getline(in, one, ';')) {
      const std::vector<double> v = parseList(one, "--dexterous rpy:r,p,y;...");
      if (v.size() != 3)
        throw std::invalid_argument("--dexterous rpy: each orientation is roll,pitch,yaw in degrees");
      d.orientations.emplace_back(v[0] * kDeg, v[1] * kDeg, v[2] * kDeg);
    }
    if (d.orientations.empty())
      throw std::invalid_argument("--dexterous rpy: give at least one roll,pitch,yaw");
  } else {
    throw std::invalid_argument("--dexterous '" + spec +
                                "' is not yaw:N, cone:x,y,z,angle,N or rpy:r,p,y;...");
  }
  return d;
}

std::string interval(const Estimate& e) {
  if (!std::isfinite(e.value) || !std::isfinite(e.halfWidth)) return text(e.value);
  return text(e.value) + " +- " + text(e.halfWidth, 2);
}

json estimateJson(const Estimate& e) {
  return {{"value", number(e.value)},
          {"half_width", number(e.halfWidth)},
          {"low", number(e.value - e.halfWidth)},
          {"high", number(e.value + e.halfWidth)}};
}

int runWorkspace(const Options& o, const WorkspaceCli& w) {
  const std::string extension =
      o.out.empty() ? "" : std::filesystem::path(o.out).extension().string();
  if (!o.out.empty() && extension != ".csv" && extension != ".vtp")
    throw std::invalid_argument("-o " + o.out + ": the cloud is written as .csv or .vtp");
  requireOutput(o.out, o.overwrite);
  const Loaded l = load(o);
  WorkspaceOptions opt;
  opt.samples = w.samples;
  opt.replicas = w.replicas;
  opt.seed = o.seed;
  opt.threads = o.threads;
  opt.resolution = w.resolution;
  opt.keepCloud = !o.out.empty();
  opt.indices = !w.volumeOnly;
  if (w.sequence == "random")
    opt.sequence = SampleSequence::Random;
  else if (w.sequence != "sobol")
    throw std::invalid_argument("--sequence must be sobol or random, not " + w.sequence);
  opt.rows = o.rows.empty() ? ComponentMask::position() : parseRows(o.rows);
  if (o.length != "auto") {
    const std::vector<double> v = parseList(o.length, "--length");
    if (v.size() != 1 || !(v[0] > 0.0))
      throw std::invalid_argument("--length must be a positive length in metres or 'auto'");
    opt.characteristicLength = v[0];
  }
  // The project's task region by default; "none" samples the whole workspace.
  if (w.region.empty())
    opt.region = l.project.task.region;
  else if (w.region != "none")
    opt.region = parseWorkspaceRegion(w.region, &l.project.task);
  std::optional<DexterityOptions> dexterity;
  if (!w.dexterous.empty()) {
    dexterity = parseDexterity(w.dexterous);
    dexterity->threads = o.threads;
  }

  const auto t0 = std::chrono::steady_clock::now();
  const WorkspaceResult r = analyzeWorkspace(*l.robot, opt);
  std::optional<DexterityResult> dex;
  if (dexterity) dex = dexterousWorkspace(*l.robot, r, *dexterity);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!o.out.empty())
    writeFileAtomically(o.out, extension == ".csv" ? workspaceCloudCsv(r.cloud) : workspaceCloudVtp(r.cloud),
                        outputMode(o.overwrite));

  const char* unit = r.dimensions == 2 ? "m^2" : "m^3";
  if (o.asJson) {
    json out = header(*l.robot, "workspace");
    out["samples"] = r.samples;
    out["replicas"] = r.replicas;
    out["sequence"] = w.sequence;
    out["seed"] = o.seed;
    out["rows"] = r.rows.toString();
    out["characteristic_length"] = r.characteristicLength;
    out["region"] = opt.region ? json(opt.region->description()) : json(nullptr);
    out["in_region"] = r.inRegion;
    json q = json::object();
    for (int k = 0; k < kWorkspaceQuantities; ++k) {
      const QuantityStatistics& s = r.quantities[static_cast<std::size_t>(k)];
      q[std::string(workspaceQuantityName(k))] = {
          {"mean", estimateJson(s.mean)},
          {"min", number(s.min)},
          {"max", number(s.max)},
          {"percentiles", {{"5", number(s.percentiles[0])}, {"25", number(s.percentiles[1])},
                           {"50", number(s.percentiles[2])}, {"75", number(s.percentiles[3])},
                           {"95", number(s.percentiles[4])}}},
          {"defined", s.defined}};
    }
    out["quantities"] = std::move(q);
    out["gci"] = {{"joint_space", estimateJson(r.gciJoint)},
                  {"workspace_volume", estimateJson(r.gciVolume)},
                  {"volume_weighting", r.volumeWeighting}};
    out["reachable"] = {{"dimensions", r.dimensions},
                        {"resolution", r.resolution},
                        {"volume", r.volume},
                        {"volume_low", r.volumeLower},
                        {"volume_high", r.volumeUpper},
                        {"unit", unit},
                        {"occupied_cells", r.occupiedCells},
                        {"interior_cells", r.interiorCells},
                        {"single_sample_cells", r.singleSampleCells},
                        {"bounds_min", r.inRegion ? vectorJson(r.bounds.min()) : json(nullptr)},
                        {"bounds_max", r.inRegion ? vectorJson(r.bounds.max()) : json(nullptr)}};
    if (dex)
      out["dexterous"] = {{"orientations", dexterity->orientations.size()},
                          {"rows", dexterity->rows.toString()},
                          {"volume", dex->volume},
                          {"volume_low", dex->volumeLower},
                          {"volume_high", dex->volumeUpper},
                          {"unit", unit},
                          {"cells", dex->dexterousCells},
                          {"tested_cells", dex->testedCells},
                          {"closed_form_solves", dex->closedFormSolves},
                          {"numeric_solves", dex->numericSolves}};
    out["seconds"] = seconds;
    out["cloud"] = o.out.empty() ? json(nullptr) : json(o.out);
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  std::cout << describe(*l.robot) << "\n" << r.samples << " samples (" << w.sequence << ", "
            << r.replicas << " replicas, seed " << o.seed << ") in " << text(seconds, 3)
            << " s; rows " << r.rows.toString();
  if (needsCharacteristicLength(r.rows)) std::cout << ", L = " << text(r.characteristicLength) << " m";
  std::cout << '\n';
  if (opt.region)
    std::cout << "region: " << opt.region->description() << ": " << r.inRegion << " samples\n";
  std::cout << "estimates are means over the replicas with their 95 % intervals; min, max and "
               "percentiles are observed over every sample\n\n";
  Table t({"quantity", "mean (95 %)", "min", "p5", "median", "p95", "max"}, "llrrrrr");
  for (int k = 0; k < kWorkspaceQuantities; ++k) {
    const QuantityStatistics& s = r.quantities[static_cast<std::size_t>(k)];
    t.add({std::string(workspaceQuantityName(k)), interval(s.mean), text(s.min),
           text(s.percentiles[0]), text(s.percentiles[2]), text(s.percentiles[4]), text(s.max)});
  }
  std::cout << t.str() << "\nGCI (mean of 1/CN), joint space: " << interval(r.gciJoint)
            << "\nGCI, workspace volume: " << interval(r.gciVolume) << ", weighted by "
            << r.volumeWeighting << "\n\nreachable " << (r.dimensions == 2 ? "area" : "volume")
            << ": " << text(r.volume) << ' ' << unit << ", interval [" << text(r.volumeLower)
            << ", " << text(r.volumeUpper) << "] at a resolution of " << text(r.resolution)
            << " m (" << r.occupiedCells << " cells, " << r.singleSampleCells
            << " with one sample)\n";
  if (r.inRegion > 0)
    std::cout << "bounding box: [" << text(r.bounds.min().x()) << ", " << text(r.bounds.min().y())
              << ", " << text(r.bounds.min().z()) << "] - [" << text(r.bounds.max().x()) << ", "
              << text(r.bounds.max().y()) << ", " << text(r.bounds.max().z()) << "] m\n";
  if (r.dimensions == 3 && r.inRegion > 0) {
    const Eigen::Vector3d c = r.bounds.center();
    std::cout << "sections through the box's centre: x = " << text(c.x()) << ": "
              << text(workspaceSectionArea(r, 0, c.x())) << " m^2, y = " << text(c.y()) << ": "
              << text(workspaceSectionArea(r, 1, c.y())) << " m^2, z = " << text(c.z()) << ": "
              << text(workspaceSectionArea(r, 2, c.z())) << " m^2\n";
  }
  if (dex)
    std::cout << "dexterous " << (r.dimensions == 2 ? "area" : "volume") << " ("
              << dexterity->orientations.size() << " orientations, rows "
              << dexterity->rows.toString() << "): " << text(dex->volume) << ' ' << unit
              << ", interval [" << text(dex->volumeLower) << ", " << text(dex->volumeUpper)
              << "] (" << dex->dexterousCells << " of " << dex->testedCells << " cells; IK "
              << dex->closedFormSolves << " in closed form, " << dex->numericSolves
              << " numeric)\n";
  if (r.singleSampleCells * 5 > r.occupiedCells)
    std::cout << "note: more than a fifth of the cells hold one sample: the sampling is sparse "
                 "for this resolution (more --samples or a coarser --resolution)\n";
  if (!o.out.empty()) std::cout << "cloud: " << r.cloud.size() << " points to " << o.out << '\n';
  return 0;
}

} // namespace

void addWorkspaceCommand(CLI::App& app, Options& o) {
  static WorkspaceCli w; // lives as long as the parse
  CLI::App* cmd = app.add_subcommand(
      "workspace", "the workspace sampled over joint space: global indices, GCI and reachable "
                   "volume with 95 % intervals");
  addCommonOptions(cmd, o, /*jointValues=*/false);
  cmd->add_option("--samples", w.samples, "samples in all (default 100000)")
      ->check(CLI::Range(2L, 50'000'000L));
  cmd->add_option("--replicas", w.replicas,
                  "randomised replicas for the intervals (default 8, at least 2)")
      ->check(CLI::Range(2, 1000));
  cmd->add_option("--rows", o.rows,
                  "rows of the indices: position (default), pose, or a list of "
                  "x,y,z,roll,pitch,yaw");
  cmd->add_option("--length", o.length,
                  "characteristic length L in metres for mixed rows, or auto (default)");
  cmd->add_option("--region", w.region,
                  "only samples in box:x0,y0,z0,x1,y1,z1, sphere:x,y,z,r, task[:margin] "
                  "(the waypoints' box grown by the margin, default 10 % of its diagonal), "
                  "project (the task's region: the default when it has one) or none");
  cmd->add_option("--resolution", w.resolution,
                  "cell edge in metres for the reachable volume (default: the robot's size / 64)")
      ->check(kNonNegative);
  cmd->add_option("--sequence", w.sequence, "sobol (scrambled, default) or random");
  cmd->add_flag("--volume-only", w.volumeOnly,
               "the reachable (and dexterous) workspace alone: no index per sample, faster");
  cmd->add_option("--dexterous", w.dexterous,
                  "also the dexterous workspace: yaw:N (a planar arm's full turn in N steps), "
                  "cone:x,y,z,angle,N (tool z axis in a cone, degrees) or rpy:r,p,y;... "
                  "(degrees)");
  cmd->add_option("--seed", o.seed, "seed of the replicas' scrambling (default 1)")
      ->check(kNotNegative);
  cmd->add_option("--threads", o.threads, "evaluation threads (default: every core)")
      ->check(kNonNegative);
  cmd->add_option("-o", o.out, "write the sampled cloud to a .csv or .vtp file");
  cmd->add_flag("--force", o.overwrite, "replace an existing -o file");
  cmd->callback(verb([&o] { return runWorkspace(o, w); }));
}

} // namespace ms::cli
