#pragma once

#include <any>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "config_schema.h"
#include "diagram_builder.h"
#include "outer_loop.h"

namespace slung::experiments {

struct ScenarioConfig;
struct ClosedLoopConfig;

/// What an outer-loop factory builds from: the scenario (the true plant) and
/// the closed loop's config (the controller's model `model`, the path
/// `segments` and `path_options`, and `controller.period_s`, `offset_s` and
/// `weights`, which every outer loop shares).
struct OuterLoopSetup {
  const ScenarioConfig& scenario;
  const ClosedLoopConfig& closed_loop;
};

/// An outer loop that a closed-loop experiment can fly: `controller.type =
/// "NAME"` selects it, and its own keys live in `[controller.NAME]`.
/// Everything else in the loop stays: the UDE, the inner loop, the lab
/// models, the monitors, the logs and /summary (control::OuterLoop is the
/// contract it meets).
struct OuterLoopType {
  std::string name;
  std::string description;
  /// `[controller.NAME]` with its defaults; empty when the type has no keys.
  toml::table defaults;
  /// Reads `[controller.NAME]` (defaults merged) into the type's parameters,
  /// reporting every bad value through `in`.
  std::function<std::any(const ConfigReader& in)> read;
  /// Adds the outer loop, named "controller", to `builder`. Throws
  /// std::invalid_argument for a configuration it refuses.
  std::function<control::OuterLoop&(const OuterLoopSetup&, const std::any& params, DiagramBuilder*)> add;
};

/// A type whose keys are the fields of `Params` (a struct with a Serialize
/// over name_value.h, as the library's config structs have): its defaults
/// table, its reader and its checks all come from that one field list.
template <typename Params>
OuterLoopType MakeOuterLoopType(
    std::string name, std::string description,
    std::function<control::OuterLoop&(const OuterLoopSetup&, const Params&, DiagramBuilder*)> add) {
  OuterLoopType type;
  type.name = std::move(name);
  type.description = std::move(description);
  type.defaults = schema::DefaultsTable<Params>();
  type.read = [](const ConfigReader& in) { return std::any(schema::ReadConfig<Params>(in)); };
  type.add = [add = std::move(add)](const OuterLoopSetup& setup, const std::any& params, DiagramBuilder* b)
      -> control::OuterLoop& { return add(setup, std::any_cast<const Params&>(params), b); };
  return type;
}

/// The outer-loop types known to this program, by name. Global() starts with
/// the paper's "path-following" (PathFollowingController, whose keys are the
/// `[controller]` table itself). A program built on Slung registers more before
/// it calls SlungMain; every subcommand, `campaign` and its workers included,
/// then knows them. Thread-safe.
class OuterLoopRegistry {
 public:
  static OuterLoopRegistry& Global();
  static constexpr const char* kDefaultType = "path-following";

  /// Throws std::logic_error for an empty name, a name that is not a TOML
  /// bare key (letters, digits, '-', '_'), or one already registered.
  void Register(OuterLoopType type);
  /// Removes a type (a no-op when absent).
  void Unregister(const std::string& name);
  /// nullptr when absent. The pointer stays valid while the type is registered.
  std::shared_ptr<const OuterLoopType> Find(const std::string& name) const;
  /// Registered types sorted by name.
  std::vector<std::shared_ptr<const OuterLoopType>> List() const;
  /// "a, b, c" for error messages.
  std::string Names() const;

 private:
  OuterLoopRegistry();
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

}  // namespace slung::experiments
