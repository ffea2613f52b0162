#pragma once

#include <memory>
#include <string>

#include "diagram_builder.h"
#include "disturbance_source.h"
#include "hdf5_logger_builder.h"
#include "scenario_config.h"
#include "slung_load_plant_base.h"

namespace slung::experiments {

/// The parts every slung-load experiment shares, added to a DiagramBuilder:
/// the plant (system "plant", the formulation plant::ResolvePlantKind picks
/// from the scenario's `plant` and description), the Table 4
/// disturbance source ("disturbance") fed by seeded band-limited white noise
/// ("noise"), wired to the plant's disturbance inputs, and every plant output
/// logged at the scenario's log period into `/plant/<port>`. The plant's thrust
/// and torque inputs are left for the caller to connect. `logs` may be null
/// (nothing logged).
struct SlungLoadParts {
  plant::SlungLoadPlantBase* plant = nullptr;
  /// The plant formulation built, e.g. "simbody-tree": what the run file
  /// records as its `plant_formulation` attribute.
  std::string formulation;
  DisturbanceSource* disturbance = nullptr;
};

SlungLoadParts AddSlungLoadParts(const ScenarioConfig& scenario, DiagramBuilder* builder,
                                 Hdf5LoggerBuilder* logs);

/// Writes the scenario's initial state into the plant's context inside the
/// diagram's root context. Throws std::invalid_argument when the plant refuses it.
void SetInitialState(const ScenarioConfig& scenario, const Diagram& diagram,
                     const plant::SlungLoadPlantBase& plant, Context* root);

}  // namespace slung::experiments
