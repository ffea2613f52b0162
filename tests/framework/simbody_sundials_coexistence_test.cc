// One process holding both Simbody (whose libSimTKmath.so exports an old
// SUNDIALS' N_V* symbols and uses them in CPodes) and libslung_sundials.so
// (SUNDIALS 6, linked statically with its symbols hidden). A Simbody pendulum
// is integrated by Simbody's own integrators and by the slung_sundials ones;
// if either library bound to the other's N_V* functions, or this translation
// unit were compiled with NDEBUG against Debian's Simbody, the runs would
// crash or disagree.

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "Simbody.h"
#include "ode_integrator.h"

namespace slung::sundials {
namespace {

constexpr double kGravity_m_s2 = 9.81;
constexpr double kLength_m = 1.0;
constexpr double kMass_kg = 1.0;
constexpr double kInitialAngle_rad = 0.5;
// About 1.24 periods: the pendulum is near the bottom, swinging fast, so the
// angle is sensitive to any phase error.
constexpr double kFinalTime_s = 2.5;

// Simple pendulum: a 1 kg body (central inertia 0.01 kg m²) on a pin about
// ground z, its centre of mass 1 m below the pin; gravity 9.81 m/s² along −y
// of ground. q = angle from the downward vertical (rad), u = q̇ (rad/s).
class SimbodyPendulum {
 public:
  SimbodyPendulum()
      : matter_(system_),
        forces_(system_),
        gravity_(forces_, matter_, -SimTK::YAxis, kGravity_m_s2),
        pendulum_(matter_.Ground(), SimTK::Transform(SimTK::Vec3(0)),
                  SimTK::Body::Rigid(SimTK::MassProperties(kMass_kg, SimTK::Vec3(0),
                                                           SimTK::Inertia(0.01))),
                  SimTK::Transform(SimTK::Vec3(0, kLength_m, 0))) {
    initial_state_ = system_.realizeTopology();
    pendulum_.setOneQ(initial_state_, 0, kInitialAngle_rad);
    pendulum_.setOneU(initial_state_, 0, 0.0);
    system_.realize(initial_state_, SimTK::Stage::Acceleration);
  }

  const SimTK::MultibodySystem& system() const { return system_; }
  const SimTK::State& initial_state() const { return initial_state_; }

  double Energy(SimTK::State& state) const {
    system_.realize(state, SimTK::Stage::Dynamics);
    return system_.calcEnergy(state);
  }

  // slung_sundials problem with x = [q, u]: ẋ from realize(Acceleration).
  Problem MakeProblem() {
    work_state_ = initial_state_;
    Problem problem;
    problem.num_states = 2;
    problem.rhs = [this](double t, const double* x, double* xdot) {
      work_state_.setTime(t);
      work_state_.updQ()[0] = x[0];
      work_state_.updU()[0] = x[1];
      system_.realize(work_state_, SimTK::Stage::Acceleration);
      xdot[0] = work_state_.getQDot()[0];
      xdot[1] = work_state_.getUDot()[0];
      return 0;
    };
    return problem;
  }

  // Energy of x = [q, u] at rest time t.
  double EnergyAt(double t, const double* x) {
    work_state_.setTime(t);
    work_state_.updQ()[0] = x[0];
    work_state_.updU()[0] = x[1];
    return Energy(work_state_);
  }

 private:
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::Force::Gravity gravity_;
  SimTK::MobilizedBody::Pin pendulum_;
  SimTK::State initial_state_;
  SimTK::State work_state_;
};

struct PendulumResult {
  double angle_rad = 0.0;
  double energy_J = 0.0;
};

PendulumResult RunSimbody(SimbodyPendulum& pendulum, SimTK::Integrator& integrator) {
  integrator.setAccuracy(1e-10);
  SimTK::TimeStepper stepper(pendulum.system(), integrator);
  stepper.initialize(pendulum.initial_state());
  EXPECT_EQ(stepper.stepTo(kFinalTime_s), SimTK::Integrator::ReachedReportTime);
  SimTK::State state = integrator.getState();
  EXPECT_DOUBLE_EQ(state.getTime(), kFinalTime_s);
  return {state.getQ()[0], pendulum.Energy(state)};
}

PendulumResult RunSlungSundials(SimbodyPendulum& pendulum, Method method) {
  Options options;
  options.method = method;
  options.relative_tolerance = 1e-11;
  options.absolute_tolerance = 1e-12;
  auto integrator = OdeIntegrator::Create(options);
  const double x0[2] = {kInitialAngle_rad, 0.0};
  integrator->Reset(pendulum.MakeProblem(), 0.0, x0);
  double x[2] = {0.0, 0.0};
  double t = 0.0;
  EXPECT_EQ(integrator->Advance(kFinalTime_s, false, &t, x), StepOutcome::kReachedStopTime)
      << integrator->last_error().flag_name << ": " << integrator->last_error().message;
  EXPECT_EQ(t, kFinalTime_s);
  return {x[0], pendulum.EnergyAt(t, x)};
}

// Simbody's RK-Merson and CPodes (which uses libSimTKmath's N_V*) and the
// slung_sundials CVODE BDF, CVODE Adams and ARKODE ERK agree on the pendulum angle at 2.5 s
// to 1e-6 rad, and each conserves energy to 1e-7 relative.
TEST(SimbodySundialsCoexistenceTest, SimbodyAndSlungSundialsAgreeOnPendulum) {
  SimbodyPendulum pendulum;
  SimTK::State initial = pendulum.initial_state();
  const double initial_energy_J = pendulum.Energy(initial);
  ASSERT_LT(initial_energy_J, 0.0);  // Below the pin: PE = −m g L cos q.
  EXPECT_NEAR(initial_energy_J, -kMass_kg * kGravity_m_s2 * kLength_m * std::cos(kInitialAngle_rad),
              1e-12);

  SimTK::RungeKuttaMersonIntegrator merson(pendulum.system());
  const PendulumResult reference = RunSimbody(pendulum, merson);
  SimTK::CPodesIntegrator cpodes(pendulum.system(), SimTK::CPodes::BDF, SimTK::CPodes::Newton);
  const PendulumResult simbody_cpodes = RunSimbody(pendulum, cpodes);
  const PendulumResult cvode = RunSlungSundials(pendulum, Method::kCvodeBdf);
  const PendulumResult adams = RunSlungSundials(pendulum, Method::kCvodeAdams);
  const PendulumResult erk = RunSlungSundials(pendulum, Method::kArkodeErk);

  // The pendulum has swung: the comparison is not of an equilibrium.
  EXPECT_GT(std::abs(reference.angle_rad - kInitialAngle_rad), 0.3);
  const std::vector<std::pair<std::string, PendulumResult>> runs = {
      {"simbody_rk_merson", reference}, {"simbody_cpodes", simbody_cpodes},
      {"cvode_bdf", cvode},             {"cvode_adams", adams},
      {"arkode_erk", erk}};
  for (const auto& [name, result] : runs) {
    std::ostringstream measured;
    measured << std::scientific << std::setprecision(3)
             << "angle_error_rad=" << result.angle_rad - reference.angle_rad
             << " energy_rel_error=" << result.energy_J / initial_energy_J - 1.0;
    ::testing::Test::RecordProperty(name, measured.str());
    EXPECT_NEAR(result.angle_rad, reference.angle_rad, 1e-6) << name;
    EXPECT_NEAR(result.energy_J / initial_energy_J, 1.0, 1e-7) << name;
  }
}

// libslung_sundials.so exports the wrapper API but none of SUNDIALS' own
// symbols, so nothing in the process can bind to them by name.
TEST(SimbodySundialsCoexistenceTest, WrapperExportsNoSundialsSymbols) {
  Dl_info info{};
  ASSERT_NE(dladdr(reinterpret_cast<void*>(&ParseMethod), &info), 0);
  ASSERT_NE(info.dli_fname, nullptr);
  EXPECT_NE(std::string(info.dli_fname).find("libslung_sundials"), std::string::npos)
      << info.dli_fname;
  void* library = dlopen(info.dli_fname, RTLD_NOW | RTLD_NOLOAD);
  ASSERT_NE(library, nullptr) << dlerror();
  for (const char* symbol : {"N_VNew_Serial", "N_VDestroy", "N_VLinearSum", "CVodeCreate", "CVode",
                             "ERKStepCreate", "SUNContext_Create", "SUNDenseMatrix",
                             "SUNLinSol_Dense", "SUNNonlinSol_Newton"}) {
    EXPECT_EQ(dlsym(library, symbol), nullptr) << symbol << " is exported";
  }
  dlclose(library);
  // The old SUNDIALS inside libSimTKmath is still reachable globally, so
  // the test really runs with both copies in one process.
  EXPECT_NE(dlsym(RTLD_DEFAULT, "N_VLinearSum"), nullptr);
}

}  // namespace
}  // namespace slung::sundials
