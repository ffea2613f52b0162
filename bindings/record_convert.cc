#include "record_convert.h"

#include <algorithm>
#include <variant>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

namespace py = pybind11;

namespace slung::python {

py::object DatasetValue(const MemoryRecord::Dataset& dataset) {
  if (dataset.is_text) return py::str(dataset.text);
  std::vector<py::ssize_t> shape;
  if (dataset.series) shape.push_back(dataset.rows());
  for (int d : dataset.info.shape) shape.push_back(d);
  py::array_t<double> array(shape);
  std::copy(dataset.values.begin(), dataset.values.end(), array.mutable_data());
  return std::move(array);
}

py::dict RecordToDict(const MemoryRecord& record) {
  py::dict attrs;
  for (const auto& [name, value] : record.attributes()) {
    std::visit([&](const auto& v) { attrs[py::str(name)] = py::cast(v); }, value);
  }
  py::dict datasets;
  for (const auto& [path, dataset] : record.datasets()) {
    py::dict d;
    d["value"] = DatasetValue(dataset);
    d["units"] = dataset.info.units;
    d["frame"] = dataset.info.frame;
    d["description"] = dataset.info.description;
    d["time"] = dataset.time_path;
    d["series"] = dataset.series;
    datasets[py::str(path.substr(path.rfind('/', 0) == 0 ? 1 : 0))] = d;
  }
  py::dict out;
  out["attrs"] = attrs;
  out["datasets"] = datasets;
  return out;
}

}  // namespace slung::python
