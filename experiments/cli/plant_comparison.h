#pragma once

#include <ostream>
#include <string>

#include "hdf5_file.h"

namespace slung::experiments {

/// Largest deviations between two runs of one experiment, on the common
/// plant time axis (/plant/t).
struct PlantDeviation {
  int num_samples = 0;
  double max_position_deviation_m = 0.0;      ///< max_t ‖x_p,a − x_p,b‖.
  double max_attitude_deviation_rad = 0.0;    ///< max_t angle of R_a R_bᵀ.
  double max_cable_tip_deviation_m = 0.0;     ///< max_t,j ‖r_j,a − r_j,b‖.
  double max_tension_deviation_N = 0.0;       ///< max_t,j |T_j,a − T_j,b|.
  /// The `key: value` lines `slung compare` prints.
  void Print(std::ostream& out) const;
};

/// Copies every dataset of the run files `path_a` and `path_b` into `out`
/// under `/<label_a>/…` and `/<label_b>/…` (attributes kept, `time`
/// attributes re-pointed), and writes the deviation time series
/// `/deviation/{t, payload_position, payload_attitude, cable_tip, cable_tension}`.
/// Throws std::runtime_error when the two runs do not share a time axis.
PlantDeviation WritePlantComparison(const std::string& path_a, const std::string& label_a,
                                    const std::string& path_b, const std::string& label_b,
                                    Hdf5File* out);

}  // namespace slung::experiments
