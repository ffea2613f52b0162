#pragma once

#include <ostream>
#include <string>

namespace slung {

/// Human-readable summary of a Slung HDF5 file, used by `slung inspect`:
/// root attributes (status first), the /config text, and every group and
/// dataset with its shape, type, units, frame and description.
///
/// For a file that was never closed (name ends in `.partial`, or no
/// `status` attribute) it says the run is incomplete and lists what is
/// recoverable: for each group, the number of complete rows (the minimum
/// over its datasets) and the time span of its `t` dataset.
class Hdf5Inspector {
 public:
  /// Opens `path` read-only; throws Hdf5Error when it is not a readable HDF5 file.
  explicit Hdf5Inspector(std::string path);

  /// True when the file was closed normally (it has a `status` attribute and
  /// is not a `.partial` file).
  bool is_complete() const { return complete_; }

  void Print(std::ostream& out) const;

 private:
  std::string path_;
  bool complete_ = false;
};

}  // namespace slung
