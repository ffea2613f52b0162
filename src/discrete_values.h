#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "abstract_value.h"

namespace slung {

/// The discrete state of one leaf system: its numeric groups (vectors, which
/// output ports can expose) and its abstract states (typed values with named
/// fields, for a block's internal memory). A discrete update receives the
/// next value as a copy of the current one and changes what it updates.
class DiscreteValues {
 public:
  DiscreteValues() = default;
  DiscreteValues(std::vector<Eigen::VectorXd> groups,
                 const std::vector<std::unique_ptr<AbstractValue>>& abstract)
      : groups_(std::move(groups)) {
    abstract_.reserve(abstract.size());
    for (const auto& a : abstract) abstract_.push_back(a->Clone());
  }
  DiscreteValues(const DiscreteValues& other) : DiscreteValues(other.groups_, other.abstract_) {}
  DiscreteValues& operator=(const DiscreteValues& other) {
    if (this != &other) *this = DiscreteValues(other);
    return *this;
  }
  DiscreteValues(DiscreteValues&&) noexcept = default;
  DiscreteValues& operator=(DiscreteValues&&) noexcept = default;

  /// Numeric group `group` (a DiscreteStateIndex converts to int).
  Eigen::VectorXd& operator[](int group) { return groups_[static_cast<size_t>(group)]; }
  const Eigen::VectorXd& operator[](int group) const { return groups_[static_cast<size_t>(group)]; }
  int size() const { return static_cast<int>(groups_.size()); }
  const std::vector<Eigen::VectorXd>& groups() const { return groups_; }

  int num_abstract_states() const { return static_cast<int>(abstract_.size()); }
  /// The abstract state `index` as its declared type; throws std::out_of_range
  /// for an index this system did not declare.
  template <typename T>
  const T& get(AbstractStateIndex<T> index) const {
    return Abstract(index).template get<T>();
  }
  template <typename T>
  T& get_mutable(AbstractStateIndex<T> index) {
    return const_cast<AbstractValue&>(Abstract(index)).template get_mutable<T>();
  }

  std::vector<Eigen::VectorXd>& mutable_groups() { return groups_; }
  std::vector<std::unique_ptr<AbstractValue>>& mutable_abstract() { return abstract_; }

 private:
  const AbstractValue& Abstract(int index) const {
    if (index < 0 || index >= num_abstract_states()) {
      throw std::out_of_range("abstract state " + std::to_string(index) + " does not exist (the system has " +
                              std::to_string(num_abstract_states()) +
                              "); use the AbstractStateIndex its DeclareAbstractState returned");
    }
    return *abstract_[static_cast<size_t>(index)];
  }

  std::vector<Eigen::VectorXd> groups_;
  std::vector<std::unique_ptr<AbstractValue>> abstract_;
};

}  // namespace slung
