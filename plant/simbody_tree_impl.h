#pragma once

// Private to simbody_tree_plant.cc and simbody_tree_events.cc: the Simbody
// system of SimbodyTreePlant.

#include <vector>

#include <Simbody.h>

#include "simbody_tree_plant.h"

namespace slung::plant {

struct SimbodyTreePlant::Impl {
  explicit Impl(const SlungLoadDescription& d);

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;
  SimTK::Measure_<SimTK::Vector>::Variable inputs;
  SimTK::MobilizedBody::Free payload;
  std::vector<SimTK::MobilizedBody::Universal> links;  // cable direction
  std::vector<SimTK::MobilizedBody::Slider> sliders;   // cable length ρ_j
  std::vector<SimTK::MobilizedBody::Ball> quads;       // quad attitude at the tip
  std::vector<SimTK::Vec3> anchors_P;
  std::vector<double> lengths_m;
  std::vector<int> rho_q;  // index of ρ_j in q
  std::vector<int> rho_u;  // index of ρ̇_j in u
  std::vector<int> quaternion_q;  // first index of each quaternion in q (payload, quads)
  int nq = 0;
  int nu = 0;
};

struct SimbodyTreePlant::Scratch {
  SimTK::State state;
};

}  // namespace slung::plant
