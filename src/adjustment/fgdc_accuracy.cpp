#include "inertc/adjustment/fgdc_accuracy.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>

namespace inertc {

double fgdc_radius_95(const Eigen::Matrix2d& north_east) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(north_east, Eigen::EigenvaluesOnly);
  const double sd_max = std::sqrt(std::max(eigen.eigenvalues()(1), 0.0));
  const double sd_min = std::sqrt(std::max(eigen.eigenvalues()(0), 0.0));
  if (sd_max == 0.0) return 0.0;
  const double c = sd_min / sd_max;
  const double k = 1.960790 + c * (0.004071 + c * (0.114276 + c * 0.371625));
  return k * sd_max;
}

FgdcAccuracies fgdc_accuracies(const std::vector<StationQuality>& stations,
                               const std::vector<RelativeQuality>& lines, double to_a_priori) {
  FgdcAccuracies out;
  std::map<int, std::vector<double>> local;  // SSN -> its lines' local accuracies
  for (const RelativeQuality& r : lines) {
    const double cm =
        100.0 * fgdc_radius_95(to_a_priori * r.quality.covariance.topLeftCorner<2, 2>());
    out.lines.push_back({r.from_ssn, r.to_ssn, cm});
    local[r.from_ssn].push_back(cm);
    local[r.to_ssn].push_back(cm);
  }
  for (const StationQuality& s : stations) {
    FgdcStationAccuracy a{
        s.ssn, 100.0 * fgdc_radius_95(to_a_priori * s.quality.covariance.topLeftCorner<2, 2>()),
        std::nullopt};
    if (auto it = local.find(s.ssn); it != local.end()) {
      std::vector<double> v = it->second;
      std::sort(v.begin(), v.end());
      const std::size_t n = v.size();
      a.local_cm = n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }
    out.stations.push_back(a);
  }
  return out;
}

}  // namespace inertc
