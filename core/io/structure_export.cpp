#include "io/structure_export.hpp"

#include <cmath>

namespace ms {

std::string structureDimensions(const DesignSpace& space, const Eigen::VectorXd& design) {
  if (design.size() != space.size()) return "";
  const std::vector<char> active = space.activeMask(design);
  std::string out;
  for (int i = 0; i < space.continuousSize(); ++i) {
    if (!active[static_cast<std::size_t>(i)]) continue;
    const DesignParameter& p = space.parameters[static_cast<std::size_t>(i)];
    const bool angle = !DesignSpace::isLength(space.robot, p) && p.quantity != DesignQuantity::Mass;
    if (!out.empty()) out += ' ';
    out += p.name() + "=" + formatNumber(angle ? design(i) * 180.0 / M_PI : design(i), 4);
  }
  return out;
}

std::string structureTable(const DesignRun& run, const Robot& templ, TableFormat format) {
  const DesignSpace space = run.settings.space(templ);
  std::vector<std::string> header = {"rank", "structure", "joints", "IK family", "designs",
                                     "fitness", "QEP", "reached"};
  for (Index k : kAllIndices)
    header.emplace_back(indexName(k));
  header.emplace_back("dimensions");
  std::vector<std::vector<std::string>> rows;
  for (std::size_t r = 0; r < run.structures.size(); ++r) {
    const StructureBest& b = run.structures[r];
    std::vector<std::string> row = {std::to_string(r + 1),
                                    b.key,
                                    std::to_string(b.joints),
                                    b.family.empty() ? "numeric" : b.family,
                                    std::to_string(b.evaluations),
                                    formatNumber(b.fitness),
                                    formatNumber(b.evaluation.qep),
                                    std::to_string(b.evaluation.reached)};
    for (std::size_t k = 0; k < kIndexCount; ++k)
      row.push_back(formatNumber(b.evaluation.indices[k]));
    row.push_back(structureDimensions(space, b.design));
    rows.push_back(std::move(row));
  }
  return plainTable(header, rows, format, 2);
}

} // namespace ms
