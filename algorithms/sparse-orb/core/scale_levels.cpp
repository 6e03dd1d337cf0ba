#include "feature_set.h"

#include <cmath>

namespace slamperf::sparse_orb {

ScaleLevels::ScaleLevels(int levels, double factor) : log_factor(std::log(factor)) {
  double s = 1;
  for (int l = 0; l < levels; ++l) {
    scale.push_back(s);
    inv_scale.push_back(1 / s);
    sigma2.push_back(s * s);
    inv_sigma2.push_back(1 / (s * s));
    s *= factor;
  }
}

}  // namespace slamperf::sparse_orb
