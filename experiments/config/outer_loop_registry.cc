#include "outer_loop_registry.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <stdexcept>

#include "closed_loop_config.h"
#include "path_following_controller.h"

namespace slung::experiments {

namespace {
// The paper's outer loop keeps its keys in [controller] itself (Table 2).
struct PathFollowingParams {
  template <typename Archive>
  void Serialize(Archive*) {}
};

OuterLoopType PathFollowingType() {
  return MakeOuterLoopType<PathFollowingParams>(
      OuterLoopRegistry::kDefaultType,
      "the paper's virtual control force, Eq. (14)-(18), with the UDE's estimates (keys: [controller])",
      [](const OuterLoopSetup& s, const PathFollowingParams&, DiagramBuilder* b) -> control::OuterLoop& {
        const ClosedLoopConfig& c = s.closed_loop;
        return b->AddSystem<control::PathFollowingController>(
            "controller", c.model, control::Path(c.segments, c.path_options), c.controller);
      });
}

bool IsBareKey(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '-' ||
           ch == '_';
  });
}
}  // namespace

struct OuterLoopRegistry::Impl {
  mutable std::mutex mutex;
  std::map<std::string, std::shared_ptr<const OuterLoopType>> types;
};

OuterLoopRegistry::OuterLoopRegistry() : impl_(std::make_shared<Impl>()) { Register(PathFollowingType()); }

OuterLoopRegistry& OuterLoopRegistry::Global() {
  static OuterLoopRegistry registry;
  return registry;
}

void OuterLoopRegistry::Register(OuterLoopType type) {
  if (!IsBareKey(type.name)) {
    throw std::logic_error("OuterLoopRegistry: the type name '" + type.name +
                           "' must be non-empty letters, digits, '-' or '_' (a TOML bare key)");
  }
  if (!type.read || !type.add) {
    throw std::logic_error("OuterLoopRegistry: type '" + type.name + "' has no reader or no factory");
  }
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const std::string name = type.name;
  if (!impl_->types.emplace(name, std::make_shared<const OuterLoopType>(std::move(type))).second) {
    throw std::logic_error("OuterLoopRegistry: the outer-loop type '" + name + "' is already registered");
  }
}

void OuterLoopRegistry::Unregister(const std::string& name) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->types.erase(name);
}

std::shared_ptr<const OuterLoopType> OuterLoopRegistry::Find(const std::string& name) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const auto it = impl_->types.find(name);
  return it == impl_->types.end() ? nullptr : it->second;
}

std::vector<std::shared_ptr<const OuterLoopType>> OuterLoopRegistry::List() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<std::shared_ptr<const OuterLoopType>> out;
  for (const auto& [name, type] : impl_->types) out.push_back(type);
  return out;
}

std::string OuterLoopRegistry::Names() const {
  std::string out;
  for (const auto& type : List()) out += (out.empty() ? "" : ", ") + type->name;
  return out;
}

}  // namespace slung::experiments
