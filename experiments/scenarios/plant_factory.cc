#include "plant_factory.h"

#include <cmath>
#include <stdexcept>

#include "kane_slung_load_model.h"
#include "simbody_slung_load_plant.h"
#include "simbody_tree_plant.h"

namespace slung::experiments {

std::unique_ptr<plant::SlungLoadPlantBase> MakePlant(const std::string& kind,
                                                     const plant::SlungLoadDescription& description,
                                                     const std::string& name) {
  if (kind == "simbody") return std::make_unique<plant::SimbodySlungLoadPlant>(name, description);
  if (kind == "kane") return std::make_unique<plant::KaneSlungLoadModel>(name, description);
  if (kind == "simbody-tree") return std::make_unique<plant::SimbodyTreePlant>(name, description);
  throw std::invalid_argument("plant = \"" + kind +
                              "\" is unknown; use \"simbody\", \"simbody-tree\" or \"kane\"");
}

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
