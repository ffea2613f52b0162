#pragma once

#include "plant_registry.h"
#include "slung_load_description.h"

namespace slung::experiments {

/// The plant named by a plant::PlantKinds() name.
using plant::MakePlant;

/// N quadrotors with Table 1 masses and inertias and anchors on a circle of
/// radius 1.085 m in the payload's CM plane (t_j at angle 2πj/N); N = 3 is
/// Table 1's geometry up to rounding. For scaling studies.
plant::SlungLoadDescription RingDescription(int num_quads);

}  // namespace slung::experiments
