#include "vector_log.h"

#include <stdexcept>
#include <string>

namespace slung {

void VectorLog::Append(double time_s, const Eigen::VectorXd& value) {
  if (value.size() != size_) {
    throw std::invalid_argument("VectorLog::Append: value has size " +
                                std::to_string(value.size()) + ", the log holds samples of size " +
                                std::to_string(size_));
  }
  times_s_.push_back(time_s);
  values_.insert(values_.end(), value.data(), value.data() + value.size());
}

void VectorLog::Clear() {
  times_s_.clear();
  values_.clear();
}

}  // namespace slung
