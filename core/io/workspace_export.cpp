#include "io/workspace_export.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace ms {
namespace {

float valueAt(const WorkspaceCloud& c, long point, int quantity) {
  return c.values[static_cast<std::size_t>(point * kWorkspaceQuantities + quantity)];
}

} // namespace

std::string workspaceColumnName(int quantity) {
  return quantity == kWorkspaceInverseCn ? std::string("inverse_CN") : std::string(workspaceQuantityName(quantity));
}

std::string workspaceCloudCsv(const WorkspaceCloud& c) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(9);
  s << "x,y,z";
  for (int k = 0; k < kWorkspaceQuantities; ++k)
    s << ',' << workspaceColumnName(k);
  s << '\n';
  for (long i = 0; i < c.size(); ++i) {
    for (int a = 0; a < 3; ++a)
      s << (a ? "," : "") << c.xyz[static_cast<std::size_t>(3 * i + a)];
    for (int k = 0; k < kWorkspaceQuantities; ++k) {
      const float v = valueAt(c, i, k);
      s << ',';
      if (std::isfinite(v))
        s << v;
      else if (std::isnan(v))
        s << "nan";
      else
        s << (v > 0 ? "inf" : "-inf");
    }
    s << '\n';
  }
  return s.str();
}

std::string workspaceCloudVtp(const WorkspaceCloud& c) {
  const long n = c.size();
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(9);
  s << "<?xml version=\"1.0\"?>\n"
       "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
       "  <PolyData>\n"
    << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
    << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
       "      <Points>\n"
       "        <DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (long i = 0; i < 3 * n; ++i)
    s << c.xyz[static_cast<std::size_t>(i)] << (i % 3 == 2 ? '\n' : ' ');
  s << "        </DataArray>\n      </Points>\n      <PointData>\n";
  std::vector<unsigned char> undefined(static_cast<std::size_t>(n), 0);
  for (int k = 0; k < kWorkspaceQuantities; ++k) {
    s << "        <DataArray type=\"Float32\" Name=\"" << workspaceColumnName(k)
      << "\" format=\"ascii\">\n";
    for (long i = 0; i < n; ++i) {
      float v = valueAt(c, i, k);
      if (!std::isfinite(v)) {
        undefined[static_cast<std::size_t>(i)] = 1;
        v = std::isnan(v) ? 0.0f : std::numeric_limits<float>::max();
      }
      s << v << '\n';
    }
    s << "        </DataArray>\n";
  }
  s << "        <DataArray type=\"UInt8\" Name=\"undefined\" format=\"ascii\">\n";
  for (long i = 0; i < n; ++i)
    s << static_cast<int>(undefined[static_cast<std::size_t>(i)]) << '\n';
  s << "        </DataArray>\n      </PointData>\n      <Verts>\n"
       "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (long i = 0; i < n; ++i)
    s << i << '\n';
  s << "        </DataArray>\n"
       "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (long i = 1; i <= n; ++i)
    s << i << '\n';
  s << "        </DataArray>\n      </Verts>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return s.str();
}

std::string formatEstimate(const Estimate& e) {
  if (!std::isfinite(e.value) || !std::isfinite(e.halfWidth)) return formatNumber(e.value);
  return formatNumber(e.value) + " +- " + formatNumber(e.halfWidth, 2);
}

std::string workspaceTable(const WorkspaceResult& r, TableFormat format,
                           const std::optional<DexterityResult>& dex) {
  const std::string unit = r.dimensions == 2 ? "m^2" : "m^3";
  std::vector<std::vector<std::string>> rows;
  for (int k = 0; k < kWorkspaceQuantities; ++k) {
    const QuantityStatistics& q = r.quantities[static_cast<std::size_t>(k)];
    rows.push_back({std::string(workspaceQuantityName(k)), formatEstimate(q.mean),
                    formatNumber(q.min), formatNumber(q.percentiles[0]),
                    formatNumber(q.percentiles[2]), formatNumber(q.percentiles[4]),
                    formatNumber(q.max)});
  }
  const std::string none = "";
  rows.push_back({"GCI (joint space)", formatEstimate(r.gciJoint), none, none, none, none, none});
  rows.push_back({"GCI (workspace volume)", formatEstimate(r.gciVolume), none, none, none, none, none});
  const auto volumeRow = [&](const std::string& what, double value, double low, double high) {
    rows.push_back({what + " [" + unit + "]", formatNumber(value), formatNumber(low), none, none,
                    none, formatNumber(high)});
  };
  const std::string kind = r.dimensions == 2 ? "area" : "volume";
  volumeRow("reachable " + kind, r.volume, r.volumeLower, r.volumeUpper);
  if (dex) volumeRow("dexterous " + kind, dex->volume, dex->volumeLower, dex->volumeUpper);
  return plainTable({"quantity", "mean (95 %)", "min", "p5", "median", "p95", "max"}, rows,
                    format, 1);
}

} // namespace ms
