#include "plant_factory.h"

#include <cmath>

namespace slung::experiments {

plant::SlungLoadDescription RingDescription(int num_quads) {
  plant::SlungLoadDescription d = plant::Table1Description();
  const plant::QuadrotorDescription prototype = d.quads.front();
  d.quads.clear();
  for (int j = 0; j < num_quads; ++j) {
    plant::QuadrotorDescription q = prototype;
    const double angle = 2.0 * M_PI * j / num_quads;
    q.anchor_P_m = 1.085 * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
    d.quads.push_back(q);
  }
  return d;
}

}  // namespace slung::experiments
