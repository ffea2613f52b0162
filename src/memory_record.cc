#include "memory_record.h"

#include <stdexcept>

namespace slung {

std::int64_t MemoryRecord::Dataset::rows() const {
  const int row = info.size();
  return series && row > 0 ? static_cast<std::int64_t>(values.size()) / row : 0;
}

class MemoryRecord::Series final : public TimeSeriesSink {
 public:
  explicit Series(Dataset* dataset) : dataset_(dataset), row_size_(dataset->info.size()) {}
  void Append(const double* row) override {
    dataset_->values.insert(dataset_->values.end(), row, row + row_size_);
  }
  using TimeSeriesSink::Append;
  const SignalInfo& info() const override { return dataset_->info; }
  std::int64_t rows() const override { return dataset_->rows(); }

 private:
  Dataset* dataset_;
  int row_size_;
};

MemoryRecord::MemoryRecord() = default;
MemoryRecord::~MemoryRecord() = default;

void MemoryRecord::SetAttribute(const std::string& name, const std::string& value) {
  attributes_[name] = value;
}
void MemoryRecord::SetAttribute(const std::string& name, std::int64_t value) {
  attributes_[name] = value;
}
void MemoryRecord::SetAttribute(const std::string& name, double value) { attributes_[name] = value; }

MemoryRecord::Dataset& MemoryRecord::Put(const std::string& path) {
  if (datasets_.count(path) != 0) {
    throw std::invalid_argument("MemoryRecord: dataset '" + path +
                                "' is written twice; give each dataset its own path");
  }
  return datasets_[path];
}

void MemoryRecord::WriteText(const std::string& dataset_path, const std::string& text) {
  Dataset& d = Put(dataset_path);
  d.is_text = true;
  d.text = text;
}

void MemoryRecord::WriteScalar(const std::string& dataset_path, double value, const std::string& units,
                               const std::string& description) {
  Dataset& d = Put(dataset_path);
  d.info = SignalInfo{{}, units, "", description};
  d.values = {value};
}

void MemoryRecord::WriteVector(const std::string& dataset_path, const std::vector<double>& values,
                               const std::string& units, const std::string& description) {
  Dataset& d = Put(dataset_path);
  d.info = SignalInfo{{static_cast<int>(values.size())}, units, "", description};
  d.values = values;
}

TimeSeriesSink& MemoryRecord::CreateTimeSeries(const std::string& dataset_path, const SignalInfo& info,
                                               const std::string& time_path) {
  for (int d : info.shape) {
    if (d <= 0) {
      throw std::invalid_argument("MemoryRecord: series '" + dataset_path + "' has shape entry " +
                                  std::to_string(d) + "; every entry must be positive");
    }
  }
  Dataset& d = Put(dataset_path);
  d.info = info;
  d.series = true;
  d.time_path = time_path;
  series_.push_back(std::make_unique<Series>(&d));
  return *series_.back();
}

const MemoryRecord::Dataset* MemoryRecord::Find(const std::string& path) const {
  const auto it = datasets_.find(path);
  return it == datasets_.end() ? nullptr : &it->second;
}

}  // namespace slung
