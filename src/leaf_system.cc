#include "leaf_system.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "text_format.h"

namespace slung {

std::unique_ptr<Context> LeafSystem::CreateDefaultContext() const {
  auto context = std::make_unique<Context>(this);
  context->InitLeaf(num_continuous_, default_xd_, default_parameters_, num_input_ports(),
                    num_output_ports(), num_cache_entries(), &default_abstract_);
  context->get_mutable_continuous_state() = default_x_;
  SetDefaultState(context.get());
  return context;
}

void LeafSystem::CalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const {
  CheckContext(context);
  xdot->resize(num_continuous_);
  if (num_continuous_ > 0) DoCalcTimeDerivatives(context, xdot);
}

bool LeafSystem::ProjectState(Context*, double, Eigen::VectorXd*) const { return true; }

void LeafSystem::GetLeaves(Context* context,
                           std::vector<std::pair<const LeafSystem*, Context*>>* leaves) const {
  CheckContext(*context);
  leaves->emplace_back(this, context);
}

const InputPort& LeafSystem::DeclareInputPort(std::string name, SignalInfo info) {
  return AddInputPort(std::move(name), std::move(info));
}

InputPortDeclarer LeafSystem::input_port_declarer() {
  return [this](std::string name, SignalInfo info) -> const InputPort& {
    return DeclareInputPort(std::move(name), std::move(info));
  };
}

const OutputPort& LeafSystem::DeclareOutputPort(std::string name, SignalInfo info,
                                                CalcCallback calc, Feedthrough feedthrough) {
  calcs_.push_back(std::move(calc));
  return AddOutputPort(std::move(name), std::move(info),
                       feedthrough == Feedthrough::kDependsOnInputs);
}

void LeafSystem::DeclareContinuousState(const Eigen::VectorXd& default_value) {
  num_continuous_ = static_cast<int>(default_value.size());
  default_x_ = default_value;
}

DiscreteStateIndex LeafSystem::DeclareDiscreteState(const Eigen::VectorXd& default_value) {
  default_xd_.push_back(default_value);
  return DiscreteStateIndex(static_cast<int>(default_xd_.size()) - 1);
}

const OutputPort& LeafSystem::DeclareStateOutputPort(std::string name, SignalInfo info,
                                                     DiscreteStateIndex group) {
  const int num_groups = static_cast<int>(default_xd_.size());
  if (group < 0 || group >= num_groups) {
    throw std::invalid_argument("system '" + this->name() + "': state output port '" + name +
                                "' names discrete state group " + std::to_string(group) +
                                ", but the system declares " + std::to_string(num_groups) +
                                "; declare the group before the port");
  }
  if (default_xd_[group].size() != info.size()) {
    throw std::invalid_argument("system '" + this->name() + "': state output port '" + name +
                                "' has size " + std::to_string(info.size()) +
                                " but discrete state group " + std::to_string(group) +
                                " has size " + std::to_string(default_xd_[group].size()) +
                                "; give the port the group's shape");
  }
  calcs_.push_back([group](const Context& context, Eigen::VectorXd* y) {
    *y = context.get_discrete_state(group);
  });
  OutputPort& port = AddOutputPort(std::move(name), std::move(info), /*direct_feedthrough=*/false);
  // Held between discrete updates: not recomputed at every integrator stage.
  port.set_reads_discrete_state_only();
  return port;
}

DiscreteStateIndex LeafSystem::DeclareStateOutputPort(std::string name, SignalInfo info,
                                                      const Eigen::VectorXd& default_value) {
  const DiscreteStateIndex group = DeclareDiscreteState(default_value);
  DeclareStateOutputPort(std::move(name), std::move(info), group);
  return group;
}

DiscreteStateIndex LeafSystem::DeclareStateOutputPort(std::string name, SignalInfo info) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(info.size());
  return DeclareStateOutputPort(std::move(name), std::move(info), zero);
}

int LeafSystem::AddCacheDeclaration(CacheDeclaration declaration) {
  for (const auto& d : cache_declarations_) {
    if (d.description == declaration.description) {
      throw std::invalid_argument("system '" + name() + "' already has a cache entry '" +
                                  d.description + "'; give each entry its own description");
    }
  }
  cache_declarations_.push_back(std::move(declaration));
  return num_cache_entries() - 1;
}

int LeafSystem::FindCacheEntry(const std::string& description) const {
  std::string names;
  for (int i = 0; i < num_cache_entries(); ++i) {
    if (cache_declarations_[i].description == description) return i;
    names += (names.empty() ? "" : ", ") + cache_declarations_[i].description;
  }
  throw std::invalid_argument("system '" + name() + "' has no cache entry '" + description +
                              "'; its cache entries are: " + (names.empty() ? "(none)" : names));
}

void LeafSystem::CheckCacheType(int index, const std::type_info& type) const {
  const CacheDeclaration& d = cache_declarations_.at(index);
  if (*d.type != type) {
    throw std::invalid_argument("cache entry '" + d.description + "' of system '" + name() +
                                "' holds " + TypeName(*d.type) + ", not " + TypeName(type) +
                                "; use CacheEntry<" + TypeName(*d.type) + ">");
  }
}

AbstractCacheValue& LeafSystem::GetCacheValue(const Context& context, int index,
                                              const std::type_info& type, bool scratch) const {
  const CacheDeclaration& d = cache_declarations_.at(index);
  if (&context.system() != this) {
    throw std::logic_error("cache entry '" + d.description + "' of system '" + name() +
                           "' was given the context of system '" + context.system().name() +
                           "'; evaluate it with a context of '" + name() + "'");
  }
  if (d.scratch != scratch) {
    throw std::logic_error("cache entry '" + d.description + "' of system '" + name() + "' is " +
                           (d.scratch ? "a scratch entry; use GetMutableScratch"
                                      : "a computed entry; use Eval"));
  }
  CheckCacheType(index, type);
  std::unique_ptr<AbstractCacheValue>& slot = context.cache_value_slot(index);
  if (!slot) slot = d.make();
  return *slot;
}

void LeafSystem::CalcCacheValue(const Context& context, int index,
                                AbstractCacheValue* value) const {
  cache_declarations_[index].calc(context, value);
}

void LeafSystem::DeclareNumericParameters(const Eigen::VectorXd& default_value) {
  default_parameters_ = default_value;
}

namespace {
void CheckPeriod(const std::string& system, double period_s, double offset_s) {
  // Event times are offset + k·period with k a long and resolved to ~1e-12
  // relative, so absurdly short periods are refused.
  if (!std::isfinite(period_s) || !(period_s >= 1e-9)) {
    throw std::invalid_argument("system '" + system + "': event period_s must be finite and >= 1e-9 s, got " +
                                FormatNumber(period_s));
  }
  if (!std::isfinite(offset_s) || offset_s < 0.0) {
    throw std::invalid_argument("system '" + system + "': event offset_s must be finite and >= 0, got " +
                                FormatNumber(offset_s));
  }
}
}  // namespace

void LeafSystem::AddPeriodicEvent(PeriodicEvent event) {
  CheckPeriod(name(), event.period_s, event.offset_s);
  events_.push_back(std::move(event));
}

void LeafSystem::DeclarePeriodicDiscreteUpdate(
    double period_s, double offset_s, std::function<void(const Context&, DiscreteValues*)> update,
    std::string description) {
  PeriodicEvent event{PeriodicEvent::Kind::kDiscreteUpdate, period_s, offset_s,
                      std::move(description), std::move(update), {}};
  AddPeriodicEvent(std::move(event));
}

void LeafSystem::DeclarePeriodicPublish(double period_s, double offset_s,
                                        std::function<void(const Context&)> publish,
                                        std::string description) {
  PeriodicEvent event{PeriodicEvent::Kind::kPublish, period_s, offset_s, std::move(description),
                      {}, std::move(publish)};
  AddPeriodicEvent(std::move(event));
}

void LeafSystem::DeclareWitnessFunction(WitnessFunction witness) {
  if (!witness.guard || !witness.handler) {
    throw std::invalid_argument("system '" + name() + "': witness '" + witness.description +
                                "' needs both a guard and a handler");
  }
  witnesses_.push_back(std::move(witness));
}

void LeafSystem::SetDefaultState(Context*) const {}

void LeafSystem::DoCalcTimeDerivatives(const Context&, Eigen::VectorXd*) const {
  throw std::logic_error("system '" + name() +
                         "' declares continuous state but does not override DoCalcTimeDerivatives");
}

void LeafSystem::DoCalcOutput(const Context& context, int index, Eigen::VectorXd* value) const {
  calcs_.at(index)(context, value);
}

}  // namespace slung
