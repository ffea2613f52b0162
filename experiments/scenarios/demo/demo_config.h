#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "config_schema.h"
#include "simulator_config.h"

namespace slung::experiments {

/// The `demo` experiment's configuration: a pendulum on a pin, a PD
/// controller behind a zero-order hold, a Simbody integrator and a logging
/// period.
struct DemoConfig {
  struct Pendulum {
    double length_m = 1.0;
    double mass_kg = 1.0;
    double gravity_m_per_s2 = 9.81;
    double initial_angle_rad = 0.5;
    double initial_rate_rad_per_s = 0.0;
    double initial_angle_noise_rad = 0.0;  ///< σ of a normal draw added to the initial angle.

    template <typename Archive>
    void Serialize(Archive* a) {
      using schema::Field;
      a->Visit(Field("length_m", &length_m, "m", schema::Positive()));
      a->Visit(Field("mass_kg", &mass_kg, "kg", schema::Positive()));
      a->Visit(Field("gravity_m_per_s2", &gravity_m_per_s2, "m/s^2", schema::Positive()));
      a->Visit(Field("initial_angle_rad", &initial_angle_rad, "rad"));
      a->Visit(Field("initial_rate_rad_per_s", &initial_rate_rad_per_s, "rad/s"));
      a->Visit(Field("initial_angle_noise_rad", &initial_angle_noise_rad, "rad", schema::NonNegative()));
    }
  };
  struct Controller {
    double kp = 20.0;  ///< N·m/rad
    double kd = 5.0;   ///< N·m·s/rad
    double period_s = 0.01;
    double target_angle_rad = 1.0;

    template <typename Archive>
    void Serialize(Archive* a) {
      using schema::Field;
      a->Visit(Field("kp", &kp, "N*m/rad", schema::NonNegative()));
      a->Visit(Field("kd", &kd, "N*m*s/rad", schema::NonNegative()));
      a->Visit(Field("period_s", &period_s, "s", schema::Positive()));
      a->Visit(Field("target_angle_rad", &target_angle_rad, "rad"));
    }
  };
  struct Logging {
    double period_s = 0.01;

    template <typename Archive>
    void Serialize(Archive* a) {
      a->Visit(schema::Field("period_s", &period_s, "s", schema::Positive()));
    }
  };

  double t_final_s = 10.0;
  std::int64_t seed = 1;
  Pendulum pendulum;
  Controller controller;
  /// `[simulator]`: the scheme, accuracy and max step; the other fields keep
  /// SimulatorConfig's defaults.
  SimulatorConfig simulator;
  Logging logging;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(schema::Field("t_final_s", &t_final_s, "s", schema::Positive()));
    a->Visit(schema::Field("seed", &seed));
    a->Visit(schema::Table("pendulum", &pendulum));
    a->Visit(schema::Table("controller", &controller));
    auto sim = schema::Group([this](auto* t) {
      SimulatorConfig& s = simulator;
      t->Visit(IntegrationSchemeChoice(&s.integration_scheme));
      t->Visit(schema::Field("accuracy", &s.accuracy, "",
                             schema::Between(0.0, 1.0, "it must be in (0, 1); e.g. 1e-8")));
      t->Visit(MaxStepSizeField(&s.max_step_size));
    });
    a->Visit(schema::Table("simulator", &sim));
    a->Visit(schema::Table("logging", &logging));
  }

  /// The rule the field checks do not cover: a seed >= 0.
  std::vector<std::string> Validate() const {
    if (seed >= 0) return {};
    return {"seed: = " + std::to_string(seed) + "; give a seed >= 0"};
  }
};

}  // namespace slung::experiments
