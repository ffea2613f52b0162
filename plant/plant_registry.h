#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "slung_load_description.h"
#include "slung_load_plant_base.h"

namespace slung::plant {

/// One plant formulation the `plant` key can name: how to build it and what it
/// cannot represent (the configuration refuses those descriptions).
struct PlantKind {
  std::string name;   ///< the value of the `plant` key, e.g. "kane".
  std::string model;  ///< how messages name the formulation, e.g. "reduced (Kane) model".
  /// Ties each cable to the quad CM: refuses attachment offsets (d_j ≠ 0).
  bool cable_at_quad_cm = false;
  /// Refuses cable.model = "elastic".
  bool inextensible_cables = false;
  std::function<std::unique_ptr<SlungLoadPlantBase>(const std::string& system_name,
                                                    const SlungLoadDescription& description)>
      make;
};

/// Every plant formulation: "simbody" (constraint formulation, the reference),
/// "kane" (the paper's reduced model) and "simbody-tree" (tree formulation).
const std::vector<PlantKind>& PlantKinds();

/// The kind called `name`, or nullptr.
const PlantKind* FindPlantKind(const std::string& name);

/// The plant called `kind`, as a system called `system_name`. Throws
/// std::invalid_argument naming the known kinds for another `kind`.
std::unique_ptr<SlungLoadPlantBase> MakePlant(const std::string& kind,
                                              const SlungLoadDescription& description,
                                              const std::string& system_name = "plant");

}  // namespace slung::plant
