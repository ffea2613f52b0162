#pragma once

#include <memory>
#include <string>

#include "slung_load_description.h"
#include "slung_load_plant_base.h"

namespace slung::experiments {

/// The plant named by `kind` ("simbody", "simbody-tree" or "kane"), as a system called `name`.
/// Throws std::invalid_argument for another kind.
std::unique_ptr<plant::SlungLoadPlantBase> MakePlant(const std::string& kind,
                                                     const plant::SlungLoadDescription& description,
                                                     const std::string& name = "plant");

/// N quadrotors with Table 1 masses and inertias and anchors on a circle of
/// radius 1.085 m in the payload's CM plane (t_j at angle 2πj/N); N = 3 is
/// Table 1's geometry up to rounding. For scaling studies.
plant::SlungLoadDescription RingDescription(int num_quads);

}  // namespace slung::experiments
