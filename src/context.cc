#include "context.h"

#include <stdexcept>
#include <string>

#include "system.h"

namespace slung {

Context::Context(const System* system)
    : system_(system), versions_(std::make_shared<Versions>()) {}

void Context::SetTime(double time_s) {
  SetTimeOfTree(time_s);
  NoteContinuousChanged();
}

void Context::SetTimeOfTree(double time_s) {
  time_s_ = time_s;
  for (auto& child : children_) child->SetTimeOfTree(time_s);
}

Eigen::VectorXd& Context::get_mutable_continuous_state() {
  NoteContinuousChanged();
  return x_;
}

const Eigen::VectorXd& Context::get_discrete_state(int group) const {
  if (group < 0 || group >= num_discrete_state_groups()) {
    throw std::out_of_range("system '" + system_->name() + "' has no discrete state group " +
                            std::to_string(group));
  }
  return xd_[group];
}

Eigen::VectorXd& Context::get_mutable_discrete_state(int group) {
  NoteChanged();
  return const_cast<Eigen::VectorXd&>(get_discrete_state(group));
}

void Context::CheckGroups(const std::vector<Eigen::VectorXd>& xd) const {
  if (xd.size() != xd_.size()) {
    throw std::invalid_argument("system '" + system_->name() + "': expected " +
                                std::to_string(xd_.size()) + " discrete state groups, got " +
                                std::to_string(xd.size()));
  }
  for (size_t i = 0; i < xd.size(); ++i) {
    if (xd[i].size() != xd_[i].size()) {
      throw std::invalid_argument("system '" + system_->name() + "': discrete group " +
                                  std::to_string(i) + " has size " +
                                  std::to_string(xd_[i].size()) + ", got " +
                                  std::to_string(xd[i].size()));
    }
  }
}

void Context::SetDiscreteStateGroups(const std::vector<Eigen::VectorXd>& xd) {
  CheckGroups(xd);
  xd_ = xd;
  NoteChanged();
}

void Context::SetDiscreteValues(DiscreteValues&& next) {
  CheckGroups(next.groups());
  std::vector<std::unique_ptr<AbstractValue>>& abstract = next.mutable_abstract();
  if (abstract.size() != abstract_.size()) {
    throw std::invalid_argument("system '" + system_->name() + "': expected " +
                                std::to_string(abstract_.size()) + " abstract states, got " +
                                std::to_string(abstract.size()));
  }
  for (size_t i = 0; i < abstract.size(); ++i) {
    if (abstract[i]->type() != abstract_[i]->type()) {
      throw std::invalid_argument("system '" + system_->name() + "': abstract state " + std::to_string(i) +
                                  " holds a " + TypeName(abstract_[i]->type()) + ", got a " +
                                  TypeName(abstract[i]->type()));
    }
  }
  xd_ = std::move(next.mutable_groups());
  abstract_ = std::move(abstract);
  NoteChanged();
}

const AbstractValue& Context::abstract_value(int index) const {
  if (index < 0 || index >= num_abstract_states()) {
    throw std::out_of_range("system '" + system_->name() + "' has no abstract state " + std::to_string(index) +
                            " (it declares " + std::to_string(abstract_.size()) + ")");
  }
  return *abstract_[static_cast<size_t>(index)];
}

Eigen::VectorXd& Context::get_mutable_numeric_parameters() {
  NoteChanged();
  return parameters_;
}

const Eigen::VectorXd* Context::get_fixed_input(int index) const {
  if (index < 0 || index >= static_cast<int>(fixed_inputs_.size())) return nullptr;
  return fixed_inputs_[index] ? &*fixed_inputs_[index] : nullptr;
}

void Context::SetFixedInput(int index, const Eigen::VectorXd& value) {
  if (index < 0 || index >= static_cast<int>(fixed_inputs_.size())) {
    throw std::out_of_range("system '" + system_->name() + "' has no input port " +
                            std::to_string(index));
  }
  fixed_inputs_[index] = value;
  NoteChanged();
}

Context& Context::get_mutable_subcontext(int i) {
  NoteChanged();
  return *children_.at(i);
}

std::unique_ptr<AbstractCacheValue>& Context::cache_value_slot(int index) const {
  if (index < 0 || index >= static_cast<int>(cache_values_.size())) {
    throw std::out_of_range("system '" + system_->name() + "' has no cache entry " +
                            std::to_string(index) + " (it declares " +
                            std::to_string(cache_values_.size()) + ")");
  }
  return cache_values_[index];
}

void Context::NoteChanged() {
  ++versions_->any;
  ++versions_->discrete;
}

void Context::AddSubcontext(std::unique_ptr<Context> child) {
  child->parent_ = this;
  child->index_in_parent_ = static_cast<int>(children_.size());
  child->ShareVersions(versions_);
  children_.push_back(std::move(child));
}

void Context::ShareVersions(std::shared_ptr<Versions> versions) {
  versions_ = std::move(versions);
  for (auto& child : children_) child->ShareVersions(versions_);
}

void Context::InitLeaf(int num_continuous, const std::vector<Eigen::VectorXd>& discrete,
                       const Eigen::VectorXd& parameters, int num_inputs, int num_outputs,
                       int num_cache_entries,
                       const std::vector<std::unique_ptr<AbstractValue>>* abstract) {
  x_ = Eigen::VectorXd::Zero(num_continuous);
  xd_ = discrete;
  abstract_.clear();
  if (abstract != nullptr) {
    for (const auto& a : *abstract) abstract_.push_back(a->Clone());
  }
  parameters_ = parameters;
  fixed_inputs_.assign(num_inputs, std::nullopt);
  cache_.assign(num_outputs, OutputCache{});
  cache_values_.clear();
  cache_values_.resize(num_cache_entries);
}

}  // namespace slung
