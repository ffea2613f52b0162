#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "slung_load_description.h"
#include "slung_load_plant_base.h"

namespace slung::plant {

/// One value the `plant` key can name: a plant formulation (how to build it and
/// what it cannot represent; the configuration refuses those descriptions), or
/// a choice among formulations made from the description.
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
  /// Non-empty for a choice: the formulations tried in order; the first that
  /// can represent the description is built (`make` is then unused).
  std::vector<std::string> picks_from = {};
};

/// Every value of the `plant` key: "simbody" (the full multibody plant on
/// Simbody: the tree formulation when it can represent the description, else
/// the constraint formulation), "kane" (the paper's reduced model),
/// "simbody-tree" (tree formulation) and "simbody-constraint" (constraint
/// formulation, the reference).
const std::vector<PlantKind>& PlantKinds();

/// The kind called `name`, or nullptr.
const PlantKind* FindPlantKind(const std::string& name);

/// Whether the formulation `kind` can represent `description` (its cable and
/// attachment limits); a choice can when one of its formulations can.
bool CanRepresent(const PlantKind& kind, const SlungLoadDescription& description);

/// The formulation that `kind` builds for `description`: `kind` itself, or for
/// a choice the first of its formulations that can represent it (else its
/// last, which refuses the description when built). Throws
/// std::invalid_argument naming the known kinds for another `kind`.
const PlantKind& ResolvePlantKind(const std::string& kind, const SlungLoadDescription& description);

/// The plant called `kind` (ResolvePlantKind), as a system called
/// `system_name`. Throws std::invalid_argument naming the known kinds for
/// another `kind`.
std::unique_ptr<SlungLoadPlantBase> MakePlant(const std::string& kind,
                                              const SlungLoadDescription& description,
                                              const std::string& system_name = "plant");

}  // namespace slung::plant
