// State output ports and typed cache entries of LeafSystem.

#include <cstdint>
#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "diagram_builder.h"
#include "leaf_system.h"
#include "primitives/constant_vector_source.h"
#include "primitives/gain.h"
#include "primitives/zero_order_hold.h"

namespace slung {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// x (3) continuous, one discrete group exposed as "held"; a cache entry "sum"
// = t + Σx counts its evaluations; a scratch entry "workspace".
class CachingSystem final : public LeafSystem {
 public:
  explicit CachingSystem(std::string name) : LeafSystem(std::move(name)) {
    DeclareContinuousState(Eigen::Vector3d(1.0, 2.0, 3.0));
    held_ = DeclareStateOutputPort("held", VectorSignal(2, "m"), Eigen::Vector2d(4.0, 5.0));
    sum_ = DeclareCacheEntry("sum", 0.0, [this](const Context& c, double* value) {
      ++calls_;
      *value = c.get_time() + c.get_continuous_state().sum();
    });
    workspace_ = DeclareScratchEntry<Eigen::Vector3d>("workspace",
                                                      [] { return Eigen::Vector3d::Zero(); });
  }

  DiscreteStateIndex held() const { return held_; }
  const CacheEntry<double>& sum() const { return sum_; }
  const CacheEntry<Eigen::Vector3d>& workspace() const { return workspace_; }
  int calls() const { return calls_; }

  // Exposes the protected declarations to the tests of their checks.
  void DeclarePortOnGroup(const std::string& name, int size, int group) {
    DeclareStateOutputPort(name, VectorSignal(size), DiscreteStateIndex(group));
  }
  void DeclareAnotherSum() {
    DeclareCacheEntry("sum", 0.0, [](const Context&, double*) {});
  }

 private:
  void DoCalcTimeDerivatives(const Context&, Eigen::VectorXd* xdot) const override {
    xdot->setZero();
  }

  DiscreteStateIndex held_;
  CacheEntry<double> sum_;
  CacheEntry<Eigen::Vector3d> workspace_;
  mutable int calls_ = 0;
};

// ------------------------------------------------------------ state output port

// The port's value is the discrete state group, and follows it.
TEST(StateOutputPortTest, ReturnsTheGroup) {
  CachingSystem system("sys");
  auto context = system.CreateDefaultContext();
  const OutputPort& port = system.GetOutputPort("held");
  EXPECT_EQ(port.Eval(*context), Eigen::Vector2d(4.0, 5.0));
  context->get_mutable_discrete_state(system.held()) = Eigen::Vector2d(-1.0, 7.5);
  EXPECT_EQ(port.Eval(*context), Eigen::Vector2d(-1.0, 7.5));
}

// A state output is held between discrete updates: a new time or continuous
// state (an integrator stage) leaves its cached value alone, a discrete change
// recomputes it.
TEST(StateOutputPortTest, CachedAcrossTimeAndContinuousStateChanges) {
  CachingSystem system("sys");
  auto context = system.CreateDefaultContext();
  const OutputPort& port = system.GetOutputPort("held");
  ASSERT_TRUE(port.reads_discrete_state_only());
  ASSERT_EQ(port.Eval(*context), Eigen::Vector2d(4.0, 5.0));
  const std::uint64_t computed_at = context->output_cache(port.index()).version;
  const std::uint64_t version = context->version();
  context->SetTime(0.25);
  context->get_mutable_continuous_state()(1) = -3.0;
  EXPECT_GT(context->version(), version);
  EXPECT_EQ(port.Eval(*context), Eigen::Vector2d(4.0, 5.0));
  EXPECT_EQ(context->output_cache(port.index()).version, computed_at);  // not recomputed
  context->get_mutable_discrete_state(system.held()) = Eigen::Vector2d(8.0, 9.0);
  EXPECT_EQ(port.Eval(*context), Eigen::Vector2d(8.0, 9.0));
  EXPECT_NE(context->output_cache(port.index()).version, computed_at);
}

// discrete_version ignores exactly the time and the continuous state.
TEST(StateOutputPortTest, DiscreteVersionCountsEveryOtherChange) {
  CachingSystem system("sys");
  auto context = system.CreateDefaultContext();
  std::uint64_t discrete = context->discrete_version();
  context->SetTime(1.0);
  context->get_mutable_continuous_state()(0) = 2.0;
  EXPECT_EQ(context->discrete_version(), discrete);
  context->get_mutable_discrete_state(system.held())(0) = 1.0;
  EXPECT_GT(context->discrete_version(), discrete);
  discrete = context->discrete_version();
  context->get_mutable_numeric_parameters();
  EXPECT_GT(context->discrete_version(), discrete);
}

// Through a diagram: a subsystem input reads a subsystem output (the held
// value of a ZeroOrderHold, read after a change of time) or a diagram input.
TEST(StateOutputPortTest, HeldValueReachesASubsystemInputThroughADiagram) {
  DiagramBuilder builder;
  auto& hold = builder.AddSystem<ZeroOrderHold>("hold", VectorSignal(2), 0.1);
  auto& gain = builder.AddSystem<Gain>("gain", 3.0, 2);
  builder.ExportInput(hold.GetInputPort("u"), "u");
  builder.Connect(hold.GetOutputPort("y"), gain.GetInputPort("u"));
  builder.ExportOutput(gain.GetOutputPort("y"), "y");
  const auto diagram = builder.Build();
  auto context = diagram->CreateDefaultContext();
  const OutputPort& y = diagram->GetOutputPort("y");
  EXPECT_EQ(y.Eval(*context), Eigen::Vector2d::Zero());
  Context& hold_context = diagram->GetMutableSubsystemContext(hold, context.get());
  EXPECT_THAT([&] { hold.GetInputPort("u").Eval(hold_context); },
              ThrowsMessage<std::logic_error>(HasSubstr(
                  "input port 'u' of system 'diagram' is neither connected nor fixed")));
  diagram->get_input_port(0).FixValue(context.get(), Eigen::Vector2d(1.0, -2.0));
  EXPECT_EQ(hold.GetInputPort("u").Eval(hold_context), Eigen::Vector2d(1.0, -2.0));
  hold_context.get_mutable_discrete_state(0) = Eigen::Vector2d(1.0, -2.0);
  context->SetTime(0.05);
  EXPECT_EQ(y.Eval(*context), Eigen::Vector2d(3.0, -6.0));
}

// A value fixed on a connected subsystem input takes precedence over the
// connection in that context only (how slung.env drives its action ports).
TEST(StateOutputPortTest, AFixedInputOverridesItsConnectionInOneContext) {
  DiagramBuilder builder;
  auto& source = builder.AddSystem<ConstantVectorSource>("zero", Eigen::Vector2d::Zero());
  auto& gain = builder.AddSystem<Gain>("gain", 3.0, 2);
  builder.Connect(source.get_output_port(0), gain.GetInputPort("u"));
  builder.ExportOutput(gain.GetOutputPort("y"), "y");
  const auto diagram = builder.Build();
  auto fixed = diagram->CreateDefaultContext();
  auto other = diagram->CreateDefaultContext();
  const OutputPort& y = diagram->GetOutputPort("y");
  EXPECT_EQ(y.Eval(*fixed), Eigen::Vector2d::Zero());
  gain.GetInputPort("u").FixValue(&diagram->GetMutableSubsystemContext(gain, fixed.get()),
                                  Eigen::Vector2d(1.0, -2.0));
  EXPECT_EQ(y.Eval(*fixed), Eigen::Vector2d(3.0, -6.0));  // the cached zero is stale
  EXPECT_EQ(y.Eval(*other), Eigen::Vector2d::Zero());
}

// A state output port reads no input, so it breaks algebraic loops.
TEST(StateOutputPortTest, HasNoDirectFeedthrough) {
  CachingSystem system("sys");
  EXPECT_FALSE(system.GetOutputPort("held").direct_feedthrough());
  EXPECT_EQ(system.GetOutputPort("held").info().units, "m");
}

// A port whose size differs from its group's is refused, naming both sizes.
TEST(StateOutputPortTest, RejectsSizeMismatch) {
  CachingSystem system("sys");
  EXPECT_THAT([&] { system.DeclarePortOnGroup("bad", 3, system.held()); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "system 'sys': state output port 'bad' has size 3 but discrete state group 0 "
                  "has size 2; give the port the group's shape")));
}

// A port on an undeclared group is refused.
TEST(StateOutputPortTest, RejectsUnknownGroup) {
  CachingSystem system("sys");
  EXPECT_THAT([&] { system.DeclarePortOnGroup("bad", 2, 4); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "system 'sys': state output port 'bad' names discrete state group 4, but the "
                  "system declares 1; declare the group before the port")));
}

// A state output port declared without a default starts at 0; a port-set
// helper declares inputs through input_port_declarer().
class ZeroDefaultSystem final : public LeafSystem {
 public:
  ZeroDefaultSystem() : LeafSystem("zero") {
    const InputPortDeclarer declare = input_port_declarer();
    input_ = &declare("u", VectorSignal(2, "m"));
    zeroed_ = DeclareStateOutputPort("zeroed", VectorSignal(3, "N"));
  }
  const InputPort& input() const { return *input_; }
  DiscreteStateIndex zeroed() const { return zeroed_; }

 private:
  const InputPort* input_ = nullptr;
  DiscreteStateIndex zeroed_;
};

TEST(StateOutputPortTest, WithoutDefaultStartsAtZero) {
  ZeroDefaultSystem system;
  auto context = system.CreateDefaultContext();
  EXPECT_EQ(system.GetOutputPort("zeroed").Eval(*context), Eigen::Vector3d::Zero());
  EXPECT_EQ(context->get_discrete_state(system.zeroed()).size(), 3);
  EXPECT_EQ(system.GetOutputPort("zeroed").info().units, "N");
}

TEST(InputPortDeclarerTest, DeclaresAPortOfTheSystem) {
  ZeroDefaultSystem system;
  EXPECT_EQ(&system.GetInputPort("u"), &system.input());
  EXPECT_EQ(&system.input().system(), &system);
  EXPECT_EQ(system.input().size(), 2);
}

// ----------------------------------------------------------------- cache entry

// Evaluating twice without a change computes once.
TEST(CacheEntryTest, ComputedOncePerContextChange) {
  CachingSystem system("sys");
  auto context = system.CreateDefaultContext();
  EXPECT_EQ(system.sum().Eval(*context), 6.0);
  EXPECT_EQ(system.sum().Eval(*context), 6.0);
  EXPECT_EQ(system.calls(), 1);
}

// A change of the state (a prerequisite) invalidates the value.
TEST(CacheEntryTest, RecomputedWhenStateChanges) {
  CachingSystem system("sys");
  auto context = system.CreateDefaultContext();
  ASSERT_EQ(system.sum().Eval(*context), 6.0);
  context->get_mutable_continuous_state()(0) = 11.0;
  EXPECT_EQ(system.sum().Eval(*context), 16.0);
  EXPECT_EQ(system.calls(), 2);
}

// A change of the time (a prerequisite) invalidates the value.
TEST(CacheEntryTest, RecomputedWhenTimeChanges) {
  CachingSystem system("sys");
  auto context = system.CreateDefaultContext();
  ASSERT_EQ(system.sum().Eval(*context), 6.0);
  context->SetTime(0.5);
  EXPECT_EQ(system.sum().Eval(*context), 6.5);
  EXPECT_EQ(system.calls(), 2);
}

// Each context holds its own value.
TEST(CacheEntryTest, ValuePerContext) {
  CachingSystem system("sys");
  auto a = system.CreateDefaultContext();
  auto b = system.CreateDefaultContext();
  b->get_mutable_continuous_state().setZero();
  EXPECT_EQ(system.sum().Eval(*a), 6.0);
  EXPECT_EQ(system.sum().Eval(*b), 0.0);
}

// Looking an entry up as the wrong type names both types and the fix.
TEST(CacheEntryTest, WrongTypeLookupIsRefused) {
  CachingSystem system("sys");
  EXPECT_THAT([&] { system.GetCacheEntry<int>("sum"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "cache entry 'sum' of system 'sys' holds double, not int; use "
                  "CacheEntry<double>")));
}

// Looking up an undeclared entry lists the declared ones.
TEST(CacheEntryTest, UnknownLookupListsEntries) {
  CachingSystem system("sys");
  EXPECT_THAT([&] { system.GetCacheEntry<double>("sums"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "system 'sys' has no cache entry 'sums'; its cache entries are: sum, "
                  "workspace")));
}

// A handle found by name evaluates the same entry.
TEST(CacheEntryTest, LookupByNameSharesTheValue) {
  CachingSystem system("sys");
  auto context = system.CreateDefaultContext();
  const CacheEntry<double> found = system.GetCacheEntry<double>("sum");
  EXPECT_EQ(found.index(), system.sum().index());
  EXPECT_EQ(found.Eval(*context), system.sum().Eval(*context));
  EXPECT_EQ(system.calls(), 1);
}

// A handle used with the context of another system is refused.
TEST(CacheEntryTest, ForeignContextIsRefused) {
  CachingSystem a("a");
  CachingSystem b("b");
  auto context_b = b.CreateDefaultContext();
  EXPECT_THAT([&] { a.sum().Eval(*context_b); },
              ThrowsMessage<std::logic_error>(HasSubstr(
                  "cache entry 'sum' of system 'a' was given the context of system 'b'; "
                  "evaluate it with a context of 'a'")));
}

// An unassigned handle is refused.
TEST(CacheEntryTest, EmptyHandleIsRefused) {
  CachingSystem system("sys");
  auto context = system.CreateDefaultContext();
  const CacheEntry<double> empty;
  EXPECT_FALSE(empty.is_valid());
  EXPECT_THAT([&] { empty.Eval(*context); },
              ThrowsMessage<std::logic_error>(HasSubstr(
                  "CacheEntry::Eval on an empty handle; assign it from DeclareCacheEntry first")));
}

// Two entries with one description are refused.
TEST(CacheEntryTest, DuplicateDescriptionIsRefused) {
  CachingSystem system("sys");
  EXPECT_THAT([&] { system.DeclareAnotherSum(); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "system 'sys' already has a cache entry 'sum'; give each entry its own "
                  "description")));
}

// --------------------------------------------------------------- scratch entry

// A scratch entry keeps what was written across context changes.
TEST(ScratchEntryTest, PersistsAcrossChanges) {
  CachingSystem system("sys");
  auto context = system.CreateDefaultContext();
  EXPECT_EQ(system.workspace().GetMutableScratch(*context), Eigen::Vector3d::Zero());
  system.workspace().GetMutableScratch(*context) = Eigen::Vector3d(1, 2, 3);
  context->SetTime(1.0);
  EXPECT_EQ(system.workspace().GetMutableScratch(*context), Eigen::Vector3d(1, 2, 3));
}

// Eval on a scratch entry (or scratch access to a computed one) is refused.
TEST(ScratchEntryTest, EvalOnScratchIsRefused) {
  CachingSystem system("sys");
  auto context = system.CreateDefaultContext();
  EXPECT_THAT([&] { system.workspace().Eval(*context); },
              ThrowsMessage<std::logic_error>(HasSubstr(
                  "cache entry 'workspace' of system 'sys' is a scratch entry; use "
                  "GetMutableScratch")));
}

}  // namespace
}  // namespace slung
