#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <hdf5.h>

namespace slung {

/// Attribute helpers on any HDF5 object (file root, group, dataset).
/// Strings are stored as scalar variable-length UTF-8 strings, which h5py
/// reads as `str` and PyTables/pandas accept. An existing attribute of the
/// same name is replaced.
void WriteStringAttribute(hid_t object, const std::string& name, const std::string& value);
void WriteIntAttribute(hid_t object, const std::string& name, std::int64_t value);
void WriteDoubleAttribute(hid_t object, const std::string& name, double value);

/// The attribute as a string: strings as-is, integer and float scalars
/// formatted; std::nullopt when absent.
std::optional<std::string> ReadAttributeAsString(hid_t object, const std::string& name);

/// Writes a scalar variable-length UTF-8 string dataset at `path`
/// (intermediate groups are created).
void WriteStringDataset(hid_t file, const std::string& path, const std::string& text);

/// Reads a scalar string dataset (fixed or variable length).
std::string ReadStringDataset(hid_t file, const std::string& path);

/// Writes `values` as a float64 dataset at `path` (scalar when `scalar`, else
/// 1-D), creating intermediate groups, with string attributes `units` and
/// `description`.
void WriteDoubleDataset(hid_t file, const std::string& path, const std::vector<double>& values,
                        bool scalar, const std::string& units, const std::string& description);

}  // namespace slung
