#pragma once

#include <pybind11/pybind11.h>

#include "memory_record.h"

namespace slung::python {

/// One dataset of a MemoryRecord as a numpy array (a series: rows × shape;
/// otherwise its own shape, () for a scalar) or, for text, a str.
pybind11::object DatasetValue(const MemoryRecord::Dataset& dataset);

/// A MemoryRecord as {"attrs": {name: value}, "datasets": {path: {"value",
/// "units", "frame", "description", "time", "series"}}}, paths without the
/// leading '/'. The values are copied bit for bit.
pybind11::dict RecordToDict(const MemoryRecord& record);

}  // namespace slung::python
