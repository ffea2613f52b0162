// Abstract (typed) state of LeafSystem: defaults per context, updates through
// DiscreteValues, the Simulator applying them, and the checks on misuse.

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "leaf_system.h"
#include "simulator.h"

namespace slung {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// ẋ = 1 (so x(t) = t); every 0.25 s an update appends x to its memory. The
// output "count" is the number of samples, computed by a member function.
class Tally final : public LeafSystem {
 public:
  struct Memory {
    std::vector<double> sampled_x;
    std::optional<double> last_sample_time_s;
  };

  Tally() : LeafSystem("tally") {
    DeclareContinuousState(Eigen::VectorXd::Zero(1));
    memory_ = DeclareAbstractState(Memory{});
    unused_ = DeclareAbstractState(std::string("label"));
    DeclareOutputPort("count", VectorSignal(1), &Tally::CalcCount, Feedthrough::kStateOnly);
    DeclarePeriodicDiscreteUpdate(0.25, 0.0, &Tally::Update, "append x");
  }
  AbstractStateIndex<Memory> memory() const { return memory_; }
  AbstractStateIndex<std::string> label() const { return unused_; }

 private:
  void DoCalcTimeDerivatives(const Context&, Eigen::VectorXd* xdot) const override { xdot->setOnes(); }
  void CalcCount(const Context& context, Eigen::VectorXd* y) const {
    (*y)(0) = static_cast<double>(context.get_abstract_state(memory_).sampled_x.size());
  }
  void Update(const Context& context, DiscreteValues* next) const {
    Memory& m = next->get_mutable(memory_);
    m.sampled_x.push_back(context.get_continuous_state()(0));
    m.last_sample_time_s = context.get_time();
  }

  AbstractStateIndex<Memory> memory_;
  AbstractStateIndex<std::string> unused_;
};

TEST(AbstractStateTest, EachContextStartsFromTheDeclaredValue) {
  const Tally tally;
  auto a = tally.CreateDefaultContext(), b = tally.CreateDefaultContext();
  EXPECT_EQ(a->num_abstract_states(), 2);
  EXPECT_TRUE(a->get_abstract_state(tally.memory()).sampled_x.empty());
  EXPECT_FALSE(a->get_abstract_state(tally.memory()).last_sample_time_s.has_value());
  EXPECT_EQ(a->get_abstract_state(tally.label()), "label");
  a->get_mutable_abstract_state(tally.memory()).sampled_x.push_back(1.0);
  EXPECT_TRUE(b->get_abstract_state(tally.memory()).sampled_x.empty());  // no sharing
  EXPECT_EQ(tally.GetOutputPort("count").Eval(*a)(0), 1.0);
}

TEST(AbstractStateTest, AnUpdateStartsFromADeepCopy) {
  const Tally tally;
  auto context = tally.CreateDefaultContext();
  DiscreteValues next = context->CopyDiscreteValues();
  tally.periodic_events().at(0).update(*context, &next);
  EXPECT_TRUE(context->get_abstract_state(tally.memory()).sampled_x.empty());  // not yet applied
  EXPECT_EQ(next.get(tally.memory()).sampled_x.size(), 1u);
  const DiscreteValues copy = next;
  next.get_mutable(tally.memory()).sampled_x.push_back(2.0);
  EXPECT_EQ(copy.get(tally.memory()).sampled_x.size(), 1u);
  context->SetDiscreteValues(std::move(next));
  EXPECT_EQ(context->get_abstract_state(tally.memory()).sampled_x.size(), 2u);
}

// The Simulator applies the updates at t = 0, 0.25, …, 1: five samples of x = t.
TEST(AbstractStateTest, TheSimulatorAppliesUpdates) {
  const Tally tally;
  Simulator simulator(tally);
  ASSERT_TRUE(simulator.AdvanceTo(1.0).succeeded());
  const Tally::Memory& m = simulator.get_context().get_abstract_state(tally.memory());
  ASSERT_EQ(m.sampled_x.size(), 5u);
  for (size_t k = 0; k < m.sampled_x.size(); ++k) EXPECT_NEAR(m.sampled_x[k], 0.25 * k, 1e-12) << k;
  EXPECT_DOUBLE_EQ(*m.last_sample_time_s, 1.0);
}

TEST(AbstractStateTest, MisuseIsRefusedNamingTheState) {
  const Tally tally;
  auto context = tally.CreateDefaultContext();
  EXPECT_THAT([&] { context->get_abstract_state(AbstractStateIndex<double>(5)); },
              ThrowsMessage<std::out_of_range>(HasSubstr("system 'tally' has no abstract state 5 (it declares 2)")));
  EXPECT_THAT([&] { context->get_abstract_state(AbstractStateIndex<double>(1)); },
              ThrowsMessage<std::logic_error>(HasSubstr("use the AbstractStateIndex its system declared")));
  DiscreteValues wrong = context->CopyDiscreteValues();
  wrong.mutable_abstract()[1] = std::make_unique<Value<double>>(1.0);
  EXPECT_THAT([&] { context->SetDiscreteValues(std::move(wrong)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("system 'tally': abstract state 1 holds a")));
  DiscreteValues fewer = context->CopyDiscreteValues();
  fewer.mutable_abstract().pop_back();
  EXPECT_THAT([&] { context->SetDiscreteValues(std::move(fewer)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("expected 2 abstract states, got 1")));
}

}  // namespace
}  // namespace slung
