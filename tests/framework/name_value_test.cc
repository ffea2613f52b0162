// The format-free field lists of name_value.h: a struct's one Serialize gives
// its dotted key list and the checks its constructor runs (CheckFields), with
// messages naming the key, the value, the units and the fix.
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "name_value.h"
#include "simulator_config.h"

namespace slung::schema {
namespace {

struct Wheel {
  double radius_m = 0.3;
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(Field("radius_m", &radius_m, "m", Positive()));
  }
};

struct Cart {
  double mass_kg = 2.0;
  double lean_deg = 5.0;
  int axles = 2;
  Eigen::Vector3d drag_Nspm = Eigen::Vector3d::Constant(0.1);
  std::optional<double> max_speed_mps;
  bool braked = false;
  std::vector<Wheel> wheel = {Wheel{}, Wheel{}};

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(Field("mass_kg", &mass_kg, "kg", Positive().InValidate()));
    a->Visit(Field("lean_deg", &lean_deg, "deg", Between(-90.0, 90.0, "give a lean in (-90, 90) deg")));
    a->Visit(Field("axles", &axles, "", InRange(1, 4, "(whole axles)")));
    a->Visit(Field("drag_Nspm", &drag_Nspm, "N*s/m", NonNegative()));
    a->Visit(Optional("max_speed_mps", &max_speed_mps, "m/s", Positive()));
    auto brake = Group([this](auto* t) { t->Visit(Field("braked", &braked)); });
    a->Visit(Table("brake", &brake));
    a->Visit(ArrayOfTables("wheel", &wheel));
  }
};

TEST(NameValueTest, KeyListNamesEveryFieldInDeclarationOrder) {
  EXPECT_EQ(ConfigKeys<Cart>("cart."),
            (std::vector<std::string>{"cart.mass_kg", "cart.lean_deg", "cart.axles", "cart.drag_Nspm",
                                      "cart.max_speed_mps", "cart.brake.braked", "cart.wheel"}));
}

TEST(NameValueTest, DefaultsPassTheirChecks) {
  EXPECT_TRUE(CheckFields(Cart{}).empty());
  EXPECT_TRUE(CheckFields(SimulatorConfig{}).empty());
}

TEST(NameValueTest, CheckFieldsNamesKeyValueUnitsAndFix) {
  Cart c;
  c.mass_kg = 0.0;                        // InValidate: CheckFields runs it too
  c.lean_deg = 90.0;                      // open interval
  c.axles = 5;                            // integer range
  c.drag_Nspm.y() = -1.0;                 // element-wise, counted from 1
  c.max_speed_mps = -2.0;                 // set optional key
  c.wheel[1].radius_m = std::nan("");     // array of tables, counted from 1
  EXPECT_EQ(CheckFields(c, "cart."),
            (std::vector<std::string>{
                "cart.mass_kg = 0 kg; it must be finite and > 0",
                "cart.lean_deg = 90 deg; give a lean in (-90, 90) deg",
                "cart.axles = 5 must be in [1, 4] (whole axles)",
                "cart.drag_Nspm[2] = -1 N*s/m; it must be finite and >= 0",
                "cart.max_speed_mps = -2 m/s; it must be finite and > 0",
                "cart.wheel[2].radius_m = nan m; it must be finite and > 0"}));
}

TEST(NameValueTest, PositiveRefusesInfinityAndNaNForValuesBuiltInCode) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(CheckProblem("k", inf, "1/s", Positive()), "k = inf 1/s; it must be finite and > 0");
  EXPECT_EQ(CheckProblem("k", 1e-300, "1/s", Positive()), "");
  EXPECT_EQ(CheckProblem("T", 1e-7, "s", Period()), "T = 1e-07 s; a period must be >= 1e-6 s (e.g. 0.01 for 100 Hz)");
}

// A Bound takes +inf (no bound) and refuses 0, negatives and nan with its fix.
TEST(NameValueTest, BoundTakesInfinityAsNoBound) {
  const double inf = std::numeric_limits<double>::infinity();
  const Check cap = Bound("use inf for no cap");
  EXPECT_EQ(CheckProblem("h", inf, "s", cap), "");
  EXPECT_EQ(CheckProblem("h", 0.01, "s", cap), "");
  EXPECT_EQ(CheckProblem("h", 0.0, "s", cap), "h = 0 s; it must be > 0; use inf for no cap");
  EXPECT_EQ(CheckProblem("h", -inf, "s", cap), "h = -inf s; it must be > 0; use inf for no cap");
  EXPECT_EQ(CheckProblem("h", std::nan(""), "s", cap), "h = nan s; it must be > 0; use inf for no cap");
  EXPECT_EQ(BoundKeys<SimulatorConfig>("simulator."), std::vector<std::string>{"simulator.max_step_size"});
}

}  // namespace
}  // namespace slung::schema
