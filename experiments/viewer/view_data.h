#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "json_writer.h"

namespace slung::experiments {

/// An input `slung view` cannot show (not HDF5, not a slung-load run, a
/// malformed summary.csv): the message names the file and what is wrong.
class ViewInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Indices of at most `max_frames` (>= 2) samples out of n, evenly spread,
/// always including the first and the last: round(k (n − 1) / (m − 1)),
/// k = 0 … m − 1 with m = min(n, max_frames).
std::vector<std::size_t> DecimationIndices(std::size_t n, std::size_t max_frames);

/// Writes the page data of one run file (a `slung run` or `slung compare`
/// output, complete or `.partial`) as a JSON object of kind "run":
///   title, status, n_quads, anchors_P_m (from /config, F_P, m), and one
///   track per plant group ("/plant", or "/simbody/plant" and "/kane/plant")
///   with the decimated plant signals (t in s; positions in m, F_I;
///   quaternions (w, x, y, z); cable vectors in m, F_I; tensions in N; taut
///   flags, the minimum over the samples a frame stands for, so a short slack
///   interval survives decimation), and where a controller group exists the
///   reference path x_p − e_p (F_I, m) and ‖e_p‖ (m, the maximum over the
///   samples a point stands for). A `.partial` file is read up to the rows
///   every dataset of a group has.
void WriteRunData(const std::string& path, std::size_t max_frames, JsonWriter* json);

}  // namespace slung::experiments
