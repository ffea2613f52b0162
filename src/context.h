#pragma once

#include <any>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace slung {

class System;

/// Everything that changes during a simulation: time, continuous state,
/// discrete state groups, numeric parameters, fixed input values, plus a cache
/// of output values and per-system scratch space. Systems are const; all
/// mutable data lives here. A Diagram's Context owns one sub-Context per
/// subsystem; a leaf Context owns its own state.
///
/// Every mutable accessor marks the whole context tree as changed, which
/// invalidates every cached output (a coarse but always-correct policy).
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

  /// Mutable per-context scratch owned by the system (e.g. a Simbody State
  /// used to evaluate the plant). It is not part of the state; systems must
  /// fully overwrite what they read from it.
  /// Slots are independent (a base class and its subclass can each use one).
  std::any& scratch(int slot = 0) const;

  /// Marks every cached value in the tree stale.
  void NoteChanged();
  /// Monotone counter that changes whenever anything in the tree changes.
  std::uint64_t version() const { return *version_; }

  // --- used by System implementations while building contexts ---
  void AddSubcontext(std::unique_ptr<Context> child);
  void InitLeaf(int num_continuous, const std::vector<Eigen::VectorXd>& discrete,
                const Eigen::VectorXd& parameters, int num_inputs, int num_outputs);

  /// Output cache entry for port `index` of this context's system.
  struct CacheEntry {
    Eigen::VectorXd value;
    std::uint64_t version = ~std::uint64_t{0};
  };
  CacheEntry& cache_entry(int output_index) const { return cache_.at(output_index); }

 private:
  void ShareVersion(std::shared_ptr<std::uint64_t> version);

  const System* system_;
  double time_s_ = 0.0;
  Eigen::VectorXd x_;
  std::vector<Eigen::VectorXd> xd_;
  Eigen::VectorXd parameters_;
  std::vector<std::optional<Eigen::VectorXd>> fixed_inputs_;
  std::vector<std::unique_ptr<Context>> children_;
  const Context* parent_ = nullptr;
  int index_in_parent_ = -1;
  std::shared_ptr<std::uint64_t> version_;
  mutable std::vector<CacheEntry> cache_;
  mutable std::vector<std::any> scratch_;
};

}  // namespace slung
