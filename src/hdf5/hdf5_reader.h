#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hdf5_handle.h"

namespace slung {

/// Read-only access to an HDF5 file written by Hdf5File (or any HDF5 file):
/// object listing, attributes, dataset shapes and float64 contents. Used by
/// `slung inspect` and by tests.
class Hdf5Reader {
 public:
  /// Opens `path` read-only without taking HDF5's file lock (so a running
  /// writer's .partial file can be read); throws Hdf5Error when it is not a
  /// readable HDF5 file.
  explicit Hdf5Reader(const std::string& path);

  struct Object {
    std::string path;  ///< absolute, e.g. "/pendulum/angle".
    bool is_dataset = false;
  };
  /// Every group and dataset below the root, in name order, depth first.
  std::vector<Object> ListObjects() const;

  bool Exists(const std::string& object_path) const;
  bool IsDataset(const std::string& object_path) const;
  /// Attribute of the object at `object_path` ("/" for the root) as a string;
  /// std::nullopt when absent.
  std::optional<std::string> Attribute(const std::string& object_path,
                                       const std::string& name) const;
  /// Names of the attributes of an object, in creation-independent name order.
  std::vector<std::string> AttributeNames(const std::string& object_path) const;
  std::vector<std::uint64_t> Shape(const std::string& dataset_path) const;
  /// "float64", "int64", "string", … (HDF5 class and size).
  std::string TypeName(const std::string& dataset_path) const;
  /// The whole dataset converted to double, row-major.
  std::vector<double> ReadDoubles(const std::string& dataset_path) const;
  /// A scalar string dataset.
  std::string ReadText(const std::string& dataset_path) const;

 private:
  Hdf5Handle OpenObject(const std::string& object_path) const;
  std::string path_;
  Hdf5Handle file_;
};

}  // namespace slung
