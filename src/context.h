#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "abstract_value.h"
#include "cache_entry.h"
#include "discrete_values.h"

namespace slung {

class System;

/// Everything that changes during a simulation: time, continuous state,
/// discrete state (numeric groups and typed abstract states), numeric parameters, fixed input values, plus a cache
/// of output values and the values of the system's cache entries. Systems are const; all
/// mutable data lives here. A Diagram's Context owns one sub-Context per
/// subsystem; a leaf Context owns its own state.
///
/// Every mutable accessor marks the whole context tree as changed, which
/// invalidates every cached output (a coarse but always-correct policy). A
/// second counter, discrete_version(), ignores changes of time and continuous
/// state: values that read only discrete state (state output ports) stay
/// cached across the integrator's right-hand-side evaluations.
class Context {
 public:
  explicit Context(const System* system);
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  const System& system() const { return *system_; }

  double get_time() const { return time_s_; }
  /// Sets the time of this context and all its sub-contexts.
  void SetTime(double time_s);

  /// Continuous state of a leaf context (size 0 for systems without one).
  const Eigen::VectorXd& get_continuous_state() const { return x_; }
  Eigen::VectorXd& get_mutable_continuous_state();

  int num_discrete_state_groups() const { return static_cast<int>(xd_.size()); }
  const Eigen::VectorXd& get_discrete_state(int group) const;
  Eigen::VectorXd& get_mutable_discrete_state(int group);
  const std::vector<Eigen::VectorXd>& get_discrete_state_groups() const { return xd_; }
  void SetDiscreteStateGroups(const std::vector<Eigen::VectorXd>& xd);

  int num_abstract_states() const { return static_cast<int>(abstract_.size()); }
  /// Abstract state `index` of a leaf context, as the type it was declared with.
  template <typename T>
  const T& get_abstract_state(AbstractStateIndex<T> index) const {
    return abstract_value(index).template get<T>();
  }
  template <typename T>
  T& get_mutable_abstract_state(AbstractStateIndex<T> index) {
    NoteChanged();
    return const_cast<AbstractValue&>(abstract_value(index)).template get_mutable<T>();
  }
  /// A copy of the whole discrete state (groups and abstract states): what a
  /// discrete update starts from.
  DiscreteValues CopyDiscreteValues() const { return DiscreteValues(xd_, abstract_); }
  /// Replaces the whole discrete state by `next` (same groups, sizes and
  /// abstract types, else std::invalid_argument naming the difference).
  void SetDiscreteValues(DiscreteValues&& next);

  const Eigen::VectorXd& get_numeric_parameters() const { return parameters_; }
  Eigen::VectorXd& get_mutable_numeric_parameters();

  /// Fixed value of input port `index`, or nullptr when the port is not fixed.
  const Eigen::VectorXd* get_fixed_input(int index) const;
  void SetFixedInput(int index, const Eigen::VectorXd& value);

  int num_subcontexts() const { return static_cast<int>(children_.size()); }
  const Context& get_subcontext(int i) const { return *children_.at(i); }
  Context& get_mutable_subcontext(int i);
  /// The parent (a Diagram's context) or nullptr for a root context.
  const Context* parent() const { return parent_; }
  /// Index of this context among its parent's subcontexts.
  int index_in_parent() const { return index_in_parent_; }

  /// Storage of cache entry `index` of a leaf system (see CacheEntry); null
  /// until the system first uses it. Throws std::out_of_range for a bad index.
  std::unique_ptr<AbstractCacheValue>& cache_value_slot(int index) const;

  /// Marks every cached value in the tree stale.
  void NoteChanged();
  /// Monotone counter that changes whenever anything in the tree changes.
  std::uint64_t version() const { return versions_->any; }
  /// Monotone counter that changes whenever anything in the tree but the time
  /// and the continuous state changes.
  std::uint64_t discrete_version() const { return versions_->discrete; }

  // --- used by System implementations while building contexts ---
  void AddSubcontext(std::unique_ptr<Context> child);
  void InitLeaf(int num_continuous, const std::vector<Eigen::VectorXd>& discrete,
                const Eigen::VectorXd& parameters, int num_inputs, int num_outputs,
                int num_cache_entries = 0,
                const std::vector<std::unique_ptr<AbstractValue>>* abstract = nullptr);

  /// Output cache entry for port `index` of this context's system.
  struct OutputCache {
    Eigen::VectorXd value;
    std::uint64_t version = ~std::uint64_t{0};
  };
  OutputCache& output_cache(int output_index) const { return cache_.at(output_index); }

 private:
  struct Versions {
    std::uint64_t any = 0;
    std::uint64_t discrete = 0;
  };
  void ShareVersions(std::shared_ptr<Versions> versions);
  void SetTimeOfTree(double time_s);
  /// A change of time or continuous state only.
  void NoteContinuousChanged() { ++versions_->any; }
  const AbstractValue& abstract_value(int index) const;
  void CheckGroups(const std::vector<Eigen::VectorXd>& xd) const;

  const System* system_;
  double time_s_ = 0.0;
  Eigen::VectorXd x_;
  std::vector<Eigen::VectorXd> xd_;
  std::vector<std::unique_ptr<AbstractValue>> abstract_;
  Eigen::VectorXd parameters_;
  std::vector<std::optional<Eigen::VectorXd>> fixed_inputs_;
  std::vector<std::unique_ptr<Context>> children_;
  const Context* parent_ = nullptr;
  int index_in_parent_ = -1;
  std::shared_ptr<Versions> versions_;
  mutable std::vector<OutputCache> cache_;
  mutable std::vector<std::unique_ptr<AbstractCacheValue>> cache_values_;
};

}  // namespace slung
