#include "design/algorithms.hpp"

#include "model/ui_text.hpp"

namespace ms {
namespace {

DesignResult runEvoNorm(const DesignSpace& space, const Task& task, const DesignOptions& options,
                        const GenerationCallback& onGeneration, RunControl* control,
                        const DesignCheckpoint* resume) {
  return optimizeDesign(space, task, options, onGeneration, control, resume);
}

DesignResult runNsga2(const DesignSpace& space, const Task& task, const DesignOptions& options,
                      const GenerationCallback& onGeneration, RunControl* control,
                      const DesignCheckpoint*) {
  return optimizeDesignNsga2(space, task, options, onGeneration, control);
}

DesignResult runCmaes(const DesignSpace& space, const Task& task, const DesignOptions& options,
                      const GenerationCallback& onGeneration, RunControl* control,
                      const DesignCheckpoint*) {
  return optimizeDesignCmaes(space, task, options, onGeneration, control);
}

// The table.                    multi-objective, discrete, resumable, memory
const std::array<AlgorithmInfo, kAlgorithmCount> kAlgorithms = {{
    {Algorithm::EvoNorm, "evonorm", "EvoNorm", MS_UI_TEXT("ms::ui::DesignPanel", "EvoNorm (the thesis)"), "(default)", false, true,
     true, {600, 200, 0}, runEvoNorm},
    {Algorithm::Nsga2, "nsga2", "NSGA-II", MS_UI_TEXT("ms::ui::DesignPanel", "NSGA-II (Pareto front)"),
     "(Pareto front over QEP and the indices)", true, true, false, {2000, 160, 0.25}, runNsga2},
    {Algorithm::Cmaes, "cmaes", "CMA-ES", MS_UI_TEXT("ms::ui::DesignPanel", "CMA-ES"), "(either fitness)", false, false, false,
     {800, 60, 0}, runCmaes},
}};

/// "a, b or c".
std::string joinOr(const std::vector<std::string_view>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i)
    out += (i == 0 ? "" : i + 1 == items.size() ? " or " : ", ") + std::string(items[i]);
  return out;
}

} // namespace

const std::array<AlgorithmInfo, kAlgorithmCount>& algorithms() { return kAlgorithms; }

const AlgorithmInfo& algorithmInfo(Algorithm a) {
  for (const AlgorithmInfo& info : kAlgorithms)
    if (info.id == a) return info;
  return kAlgorithms[0];
}

std::string_view algorithmName(Algorithm a) { return algorithmInfo(a).name; }

std::optional<Algorithm> algorithmFromName(std::string_view name) {
  for (const AlgorithmInfo& info : kAlgorithms)
    if (info.name == name) return info.id;
  return std::nullopt;
}

std::string_view algorithmTitle(Algorithm a) { return algorithmInfo(a).title; }

bool canContinue(Algorithm a) { return algorithmInfo(a).resumable; }

std::string algorithmNameList() {
  std::vector<std::string_view> names;
  for (const AlgorithmInfo& info : kAlgorithms)
    names.push_back(info.name);
  return joinOr(names);
}

std::string algorithmTitlesWhere(bool AlgorithmInfo::*capability) {
  std::vector<std::string_view> titles;
  for (const AlgorithmInfo& info : kAlgorithms)
    if (info.*capability) titles.push_back(info.title);
  return joinOr(titles);
}

} // namespace ms
