#include "io/design_run.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string_view>

namespace ms {
namespace {

using json = nlohmann::json;

// JSON has no inf or NaN: they are written as strings.
json num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

double num(const json& j) {
  if (j.is_number()) return j.get<double>();
  const std::string s = j.get<std::string>();
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  throw std::invalid_argument("checkpoint: '" + s + "' is not a number");
}

json vec(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i)
    a.push_back(num(v(i)));
  return a;
}

Eigen::VectorXd vec(const json& j) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i)
    v(static_cast<Eigen::Index>(i)) = num(j[i]);
  return v;
}

json evaluation(const DesignEvaluation& e) {
  json idx = json::object();
  for (std::size_t k = 0; k < 6; ++k)
    idx[std::string(indexName(kAllIndices[k]))] = num(e.indices[k]);
  return {{"qep", num(e.qep)}, {"reached", e.reached}, {"indices", idx}};
}

/// Reads evaluation()'s object; the indices may also be an array in kAllIndices order, as
/// checkpoints written before were.
DesignEvaluation evaluation(const json& j) {
  DesignEvaluation e;
  e.qep = num(j.at("qep"));
  e.reached = j.at("reached").get<int>();
  const json& idx = j.at("indices");
  for (std::size_t k = 0; k < 6; ++k)
    e.indices[k] = num(idx.is_array() ? idx.at(k) : idx.at(std::string(indexName(kAllIndices[k]))));
  return e;
}

json reportJson(const GenerationReport& r) {
  return {{"generation", r.generation},         {"generations", r.generations},
          {"best_fitness", num(r.bestFitness)}, {"best", evaluation(r.best)},
          {"mean_fitness", num(r.meanFitness)}, {"spread", num(r.spread)},
          {"evaluations", r.evaluations},       {"seconds", r.seconds},
          {"best_design", vec(r.bestDesign)}};
}

GenerationReport reportFrom(const json& r) {
  GenerationReport g;
  g.generation = r.at("generation").get<int>();
  g.generations = r.value("generations", 0);
  g.bestFitness = num(r.at("best_fitness"));
  g.best = evaluation(r.at("best"));
  g.meanFitness = num(r.at("mean_fitness"));
  g.spread = num(r.at("spread"));
  g.evaluations = r.at("evaluations").get<long>();
  g.seconds = r.at("seconds").get<double>();
  g.bestDesign = vec(r.at("best_design"));
  return g;
}

const char* fitnessName(FitnessForm f) {
  return f == FitnessForm::Weighted ? "weighted" : "thesis";
}

} // namespace

namespace {

/// The checkpoint as JSON; `withHistory` false leaves out the reports, which a design run
/// stores once beside it.
json checkpointJson(const DesignCheckpoint& c, bool withHistory) {
  json pop = json::array();
  for (const Eigen::VectorXd& x : c.evonorm.population)
    pop.push_back(vec(x));
  json evoHistory = json::array();
  for (const EvoNormGeneration& g : c.evonorm.history)
    evoHistory.push_back(
        {g.generation, num(g.bestValue), num(g.generationBest), num(g.generationMean)});
  json best = json::array();
  for (double x : c.bestSoFar)
    best.push_back(num(x));
  json doc = {{"evonorm",
               {{"population", pop},
                {"generation", c.evonorm.generation},
                {"rng", c.evonorm.rng},
                {"best", vec(c.evonorm.best)},
                {"best_value", num(c.evonorm.bestValue)},
                {"history", evoHistory}}},
              {"best_so_far", best},
              {"have_best_so_far", c.haveBestSoFar},
              {"best_design", vec(c.bestDesign)},
              {"best_fitness", num(c.bestFitness)},
              {"best", evaluation(c.best)},
              {"evaluations", c.evaluations}};
  if (withHistory) {
    json history = json::array();
    for (const GenerationReport& r : c.history)
      history.push_back(reportJson(r));
    doc["history"] = history;
  }
  return doc;
}

/// Reads checkpointJson(); without a "history" key the reports are `history` (a run's own).
DesignCheckpoint checkpointFrom(const json& j, const std::vector<GenerationReport>& history) {
  DesignCheckpoint c;
  const json& e = j.at("evonorm");
  for (const json& x : e.at("population"))
    c.evonorm.population.push_back(vec(x));
  c.evonorm.generation = e.at("generation").get<int>();
  c.evonorm.rng = e.at("rng").get<std::string>();
  c.evonorm.best = vec(e.at("best"));
  c.evonorm.bestValue = num(e.at("best_value"));
  for (const json& g : e.at("history"))
    c.evonorm.history.push_back({g.at(0).get<int>(), num(g.at(1)), num(g.at(2)), num(g.at(3))});
  for (std::size_t k = 0; k < 6; ++k)
    c.bestSoFar[k] = num(j.at("best_so_far").at(k));
  c.haveBestSoFar = j.at("have_best_so_far").get<bool>();
  if (j.contains("history"))
    for (const json& r : j.at("history"))
      c.history.push_back(reportFrom(r));
  else
    c.history = history;
  c.bestDesign = vec(j.at("best_design"));
  c.bestFitness = num(j.at("best_fitness"));
  c.best = evaluation(j.at("best"));
  c.evaluations = j.at("evaluations").get<long>();
  return c;
}

} // namespace

std::string checkpointToJson(const DesignCheckpoint& c) {
  return checkpointJson(c, true).dump(-1, ' ', false, json::error_handler_t::strict);
}

DesignCheckpoint checkpointFromJson(const std::string& text) {
  try {
    return checkpointFrom(json::parse(text), {});
  } catch (const json::exception& e) {
    throw std::invalid_argument(std::string("checkpoint: ") + e.what());
  }
}

std::string reportToJson(const GenerationReport& report) {
  return reportJson(report).dump(-1, ' ', false, json::error_handler_t::strict);
}

DesignSpace DesignSettings::space(const Robot& robot) const {
  if (parameters.empty()) return DesignSpace::thesisDefault(robot);
  DesignSpace s;
  s.robot = robot;
  s.parameters = parameters;
  return s;
}

DesignOptions DesignSettings::options() const {
  DesignOptions o;
  o.evonorm.population = population;
  o.evonorm.generations = generations;
  o.evonorm.seed = seed;
  o.fitness = fitness;
  o.seedWithTemplate = seeded;
  o.useIndex = useIndex;
  o.weights = weights;
  o.directions = directions;
  return o;
}

void requireAlgorithmName(const std::string& a) {
  if (a != "evonorm" && a != "nsga2" && a != "cmaes")
    throw std::invalid_argument("the algorithm must be evonorm, nsga2 or cmaes, not '" + a + "'");
}

DesignParameter parseDesignParameter(const std::string& name, double lower, double upper) {
  static constexpr DesignQuantity kAll[] = {
      DesignQuantity::Theta, DesignQuantity::D,      DesignQuantity::A,
      DesignQuantity::Alpha, DesignQuantity::Offset, DesignQuantity::Mass,
      DesignQuantity::ComX,  DesignQuantity::ComY,   DesignQuantity::ComZ};
  // Longest quantity name first, so that "alpha2" is not read as "a" + "lpha2".
  std::size_t bestLength = 0;
  DesignQuantity quantity = DesignQuantity::A;
  for (DesignQuantity q : kAll) {
    const std::string_view n = designQuantityName(q);
    if (name.size() > n.size() && name.compare(0, n.size(), n) == 0 && n.size() > bestLength) {
      bestLength = n.size();
      quantity = q;
    }
  }
  const std::string digits = bestLength ? name.substr(bestLength) : "";
  if (bestLength == 0 || digits.empty() ||
      digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 3)
    throw std::invalid_argument(
        "'" + name +
        "' is not a design quantity: expected theta, d, a, alpha, offset, mass, com_x, com_y or "
        "com_z followed by the 1-based joint number, e.g. a2");
  const int joint = std::stoi(digits) - 1;
  if (joint < 0) throw std::invalid_argument("'" + name + "': joints are numbered from 1");
  return {joint, quantity, lower, upper};
}

std::string designRunToJson(const DesignRun& r) {
  const DesignSettings& s = r.settings;
  json parameters = json::array();
  for (const DesignParameter& p : s.parameters)
    parameters.push_back({{"name", p.name()}, {"lower", num(p.lower)}, {"upper", num(p.upper)}});
  json indices = json::array();
  for (std::size_t k = 0; k < 6; ++k)
    indices.push_back({{"index", std::string(indexName(kAllIndices[k]))},
                       {"use", s.useIndex[k]},
                       {"weight", num(s.weights[k])},
                       {"better", s.directions[k] == Better::Lower ? "lower" : "higher"}});
  json history = json::array();
  for (const GenerationReport& g : r.history)
    history.push_back(reportJson(g));
  json pareto = json::array();
  for (const ParetoPoint& p : r.pareto) {
    json objectives = json::array();
    for (double f : p.objectives)
      objectives.push_back(num(f));
    pareto.push_back({{"design", vec(p.design)},
                      {"objectives", objectives},
                      {"evaluation", evaluation(p.evaluation)}});
  }
  json doc = {{"algorithm", s.algorithm},
              {"template", s.templateRobot},
              {"fitness", fitnessName(s.fitness)},
              {"population", s.population},
              {"generations", s.generations},
              {"seed", s.seed},
              {"seeded", s.seeded},
              {"parameters", parameters},
              {"indices", indices},
              {"result", r.resultRobot},
              {"stopped", r.stopped},
              {"best_fitness", num(r.bestFitness)},
              {"best", evaluation(r.best)},
              {"best_design", vec(r.bestDesign)},
              {"history", history},
              {"pareto_front", pareto}};
  // The checkpoint's reports are the run's history: stored once.
  if (r.checkpoint) doc["checkpoint"] = checkpointJson(*r.checkpoint, false);
  return doc.dump(-1, ' ', false, json::error_handler_t::strict);
}

DesignRun designRunFromJson(const std::string& text) {
  std::string where = "design";
  try {
    const json j = json::parse(text);
    if (!j.is_object()) throw std::invalid_argument("design: expected an object");
    DesignRun r;
    DesignSettings& s = r.settings;
    where = "design.algorithm";
    s.algorithm = j.value("algorithm", s.algorithm);
    requireAlgorithmName(s.algorithm);
    where = "design.template";
    s.templateRobot = j.value("template", s.templateRobot);
    where = "design.fitness";
    const std::string fitness = j.value("fitness", std::string("thesis"));
    if (fitness != "thesis" && fitness != "weighted")
      throw std::invalid_argument("must be thesis or weighted, not '" + fitness + "'");
    s.fitness = fitness == "weighted" ? FitnessForm::Weighted : FitnessForm::Thesis;
    where = "design.population";
    s.population = j.value("population", s.population);
    if (s.population < 2) throw std::invalid_argument("must be at least 2");
    where = "design.generations";
    s.generations = j.value("generations", s.generations);
    if (s.generations < 1) throw std::invalid_argument("must be at least 1");
    where = "design.seed";
    s.seed = j.value("seed", s.seed);
    where = "design.seeded";
    s.seeded = j.value("seeded", s.seeded);
    if (j.contains("parameters"))
      for (std::size_t i = 0; i < j.at("parameters").size(); ++i) {
        where = "design.parameters[" + std::to_string(i) + "]";
        const json& p = j.at("parameters").at(i);
        s.parameters.push_back(parseDesignParameter(p.at("name").get<std::string>(),
                                                    num(p.at("lower")), num(p.at("upper"))));
      }
    if (j.contains("indices"))
      for (std::size_t i = 0; i < j.at("indices").size(); ++i) {
        where = "design.indices[" + std::to_string(i) + "]";
        const json& x = j.at("indices").at(i);
        const std::string name = x.at("index").get<std::string>();
        std::size_t k = 0;
        while (k < 6 && indexName(kAllIndices[k]) != name)
          ++k;
        if (k == 6) throw std::invalid_argument("'" + name + "' is not an index");
        s.useIndex[k] = x.value("use", true);
        s.weights[k] = x.contains("weight") ? num(x.at("weight")) : 1.0;
        if (!std::isfinite(s.weights[k]) || s.weights[k] < 0.0)
          throw std::invalid_argument("the weight must be finite and not negative");
        const std::string better =
            x.value("better", indexDirection(kAllIndices[k]) == Better::Lower ? "lower" : "higher");
        if (better != "lower" && better != "higher")
          throw std::invalid_argument("better must be lower or higher, not '" + better + "'");
        s.directions[k] = better == "lower" ? Better::Lower : Better::Higher;
      }
    where = "design.result";
    r.resultRobot = j.value("result", std::string());
    r.stopped = j.value("stopped", false);
    where = "design.best";
    if (j.contains("best_fitness")) r.bestFitness = num(j.at("best_fitness"));
    if (j.contains("best")) r.best = evaluation(j.at("best"));
    if (j.contains("best_design")) r.bestDesign = vec(j.at("best_design"));
    if (j.contains("history"))
      for (std::size_t i = 0; i < j.at("history").size(); ++i) {
        where = "design.history[" + std::to_string(i) + "]";
        r.history.push_back(reportFrom(j.at("history").at(i)));
      }
    if (j.contains("pareto_front"))
      for (std::size_t i = 0; i < j.at("pareto_front").size(); ++i) {
        where = "design.pareto_front[" + std::to_string(i) + "]";
        const json& p = j.at("pareto_front").at(i);
        ParetoPoint point;
        point.design = vec(p.at("design"));
        for (const json& f : p.at("objectives"))
          point.objectives.push_back(num(f));
        point.evaluation = evaluation(p.at("evaluation"));
        r.pareto.push_back(std::move(point));
      }
    where = "design.checkpoint";
    if (j.contains("checkpoint")) r.checkpoint = checkpointFrom(j.at("checkpoint"), r.history);
    return r;
  } catch (const json::exception& e) {
    throw std::invalid_argument(where + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    throw std::invalid_argument(m.rfind(where, 0) == 0 ? m : where + ": " + m);
  }
}

} // namespace ms
