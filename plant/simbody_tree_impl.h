#pragma once

// Private to SimbodyTreePlant's .cc files (not installed): its Simbody system.

#include <vector>

#include "simbody_plant_base_impl.h"
#include "simbody_tree_plant.h"

namespace slung::plant {

struct SimbodyTreePlant::Impl final : simbody_internal::SimbodySystem {
  // Builds the joint chains of `d` and realizes the topology; attachments_B
  // stays empty (the cables end at the quad CMs).
  explicit Impl(const SlungLoadDescription& d);

  void SetCableModes(const Eigen::VectorXd& mode, SimTK::State* state) const override;
  std::vector<double> CalcSignedTensions(const SimTK::State& state) const override;
  Eigen::Quaterniond QuadQuaternion(const SimTK::State& state, int j) const override;
  // ρ_j and ρ̇_j, the slider's coordinate and speed.
  double CableDistance(const SimTK::State& state, int j) const override;
  double CableDistanceRate(const SimTK::State& state, int j) const override;

  std::vector<SimTK::MobilizedBody::Universal> links;  // cable direction
  std::vector<SimTK::MobilizedBody::Slider> sliders;   // cable length ρ_j
  std::vector<double> lengths_m;
  std::vector<int> rho_q;  // index of ρ_j in q
  std::vector<int> rho_u;  // index of ρ̇_j in u
  std::vector<int> quaternion_q;  // first index of each quaternion in q (payload, quads)
};

}  // namespace slung::plant
