#include "kane_slung_load_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "kane_slung_load_model_impl.h"
#include "number_format.h"
#include "so3.h"

namespace slung::plant {

namespace {

Eigen::Vector4d ToVector(const Eigen::Quaterniond& q) {
  return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
}

// Zeroes the attachment offsets when allowed, refuses them otherwise.
SlungLoadDescription ReducedModelDescription(SlungLoadDescription d, bool ignore_offsets) {
  for (int j = 0; j < d.num_quads(); ++j) {
    Eigen::Vector3d& a = d.quads[j].attachment_B_m;
    if (!a.allFinite() || a.isZero(0.0)) continue;  // Non-finite values: reported by Validate().
    if (!ignore_offsets) {
      throw std::invalid_argument(
          "quadrotor[" + std::to_string(j + 1) + "].attachment_m = [" + FormatNumber(a.x()) + ", " +
          FormatNumber(a.y()) + ", " + FormatNumber(a.z()) +
          "] m: the Kane reduced model assumes the cable is attached at the quadrotor CM "
          "(d_j = 0). Set attachment_m = [0, 0, 0], use the Simbody plant, or pass "
          "ignore_attachment_offsets = true to model the offsets as 0");
    }
    a.setZero();
  }
  return d;
}

}  // namespace

// =============================================================================
// Construction and state
// =============================================================================

KaneSlungLoadModel::KaneSlungLoadModel(std::string name, SlungLoadDescription description,
                                       bool ignore_attachment_offsets)
    : SlungLoadPlantBase(std::move(name), ReducedModelDescription(std::move(description),
                                                                  ignore_attachment_offsets)) {
  const int n = num_quads();
  for (const auto& q : this->description().quads) {
    quad_inertia_inverse_.push_back(q.inertia_B_kgm2.inverse());
  }
  DeclareContinuousState(StateToVector(SlungLoadState::AtRest(n)));
  workspace_ = DeclareScratchEntry<std::shared_ptr<Workspace>>(
      "dynamics workspace", [n] { return std::make_shared<Workspace>(n); });
  DeclareOutputPort(
      "cable_tension_signed",
      SignalInfo{{n}, "N", "",
                 "computed cable tension lambda_j*l_j, negative where a real cable would be slack "
                 "(reduced model invalid)"},
      [this, n](const Context& c, Eigen::VectorXd* y) {
        const std::vector<double> t = CalcSignedTension(c, EvalInputs(c));
        for (int j = 0; j < n; ++j) (*y)(j) = t[j];
      });
}

KaneSlungLoadModel::~KaneSlungLoadModel() = default;

Eigen::VectorXd KaneSlungLoadModel::StateToVector(const SlungLoadState& s) const {
  const int n = num_quads();
  auto check_size = [&](const std::string& field, size_t size) {
    if (static_cast<int>(size) != n) {
      throw std::invalid_argument("SlungLoadState." + field + " has " + std::to_string(size) +
                                  " entries; the plant has " + std::to_string(n) +
                                  " quadrotors, give one per quadrotor");
    }
  };
  check_size("cable_tip_I_m", s.cable_tip_I_m.size());
  check_size("cable_tip_velocity_I_mps", s.cable_tip_velocity_I_mps.size());
  check_size("q_Ij", s.q_Ij.size());
  check_size("w_Ij_B_radps", s.w_Ij_B_radps.size());
  auto check_quaternion = [](const std::string& field, const Eigen::Quaterniond& q) {
    const double norm = q.coeffs().norm();
    if (!q.coeffs().allFinite() || !(norm > 0.0)) {
      throw std::invalid_argument("SlungLoadState." + field + " has norm " + FormatNumber(norm) +
                                  "; give a nonzero finite quaternion");
    }
  };
  check_quaternion("q_IP", s.q_IP);
  Eigen::VectorXd x(13 + 11 * n);
  x.segment<3>(payload_position_index()) = s.p_IP_I_m;
  x.segment<4>(payload_quaternion_index()) = ToVector(s.q_IP.normalized());
  x.segment<3>(payload_velocity_index()) = s.v_IP_I_mps;
  x.segment<3>(payload_angular_velocity_index()) = s.w_IP_P_radps;
  for (int j = 0; j < n; ++j) {
    const double l = description().quads[j].cable_length_m;
    const double r = s.cable_tip_I_m[j].norm();
    if (!(r < l)) {
      throw std::invalid_argument(
          "cable " + std::to_string(j + 1) + ": |r_j| = " + FormatNumber(r) + " m >= l_j = " + FormatNumber(l) +
          " m; the reduced model needs the cable above the horizontal, give |r_j| < l_j");
    }
    check_quaternion("q_Ij[" + std::to_string(j) + "]", s.q_Ij[j]);
    x.segment<2>(cable_tip_index(j)) = s.cable_tip_I_m[j];
    x.segment<2>(cable_tip_velocity_index(j)) = s.cable_tip_velocity_I_mps[j];
    x.segment<4>(quad_quaternion_index(j)) = ToVector(s.q_Ij[j].normalized());
    x.segment<3>(quad_angular_velocity_index(j)) = s.w_Ij_B_radps[j];
  }
  if (!x.allFinite()) {
    throw std::invalid_argument("SlungLoadState has a non-finite entry; give finite values");
  }
  return x;
}

SlungLoadState KaneSlungLoadModel::GetState(const Context& context) const {
  const Eigen::VectorXd& x = context.get_continuous_state();
  const int n = num_quads();
  SlungLoadState s = SlungLoadState::AtRest(n);
  auto quaternion = [&](int i) {
    return Eigen::Quaterniond(x(i), x(i + 1), x(i + 2), x(i + 3)).normalized();
  };
  s.p_IP_I_m = x.segment<3>(payload_position_index());
  s.q_IP = quaternion(payload_quaternion_index());
  s.v_IP_I_mps = x.segment<3>(payload_velocity_index());
  s.w_IP_P_radps = x.segment<3>(payload_angular_velocity_index());
  for (int j = 0; j < n; ++j) {
    s.cable_tip_I_m[j] = x.segment<2>(cable_tip_index(j));
    s.cable_tip_velocity_I_mps[j] = x.segment<2>(cable_tip_velocity_index(j));
    s.q_Ij[j] = quaternion(quad_quaternion_index(j));
    s.w_Ij_B_radps[j] = x.segment<3>(quad_angular_velocity_index(j));
  }
  return s;
}

void KaneSlungLoadModel::SetState(Context* context, const SlungLoadState& state) const {
  context->get_mutable_continuous_state() = StateToVector(state);
}

std::vector<bool> KaneSlungLoadModel::CableTaut(const Context&) const {
  return std::vector<bool>(num_quads(), true);
}

// =============================================================================
// Inputs, workspace and outputs
// =============================================================================

void KaneSlungLoadModel::Pack(const SlungLoadInput& in, PackedInput* p) const {
  const int n = num_quads();
  if (static_cast<int>(in.thrust_N.size()) != n || static_cast<int>(in.torque_B_Nm.size()) != n ||
      static_cast<int>(in.quad_disturbance_force_I_N.size()) != n) {
    throw std::invalid_argument(
        "SlungLoadInput: thrust_N, torque_B_Nm and quad_disturbance_force_I_N have " +
        std::to_string(in.thrust_N.size()) + ", " + std::to_string(in.torque_B_Nm.size()) +
        ", " + std::to_string(in.quad_disturbance_force_I_N.size()) +
        " entries; give one per quadrotor (" + std::to_string(n) + ")");
  }
  for (int j = 0; j < n; ++j) {
    p->thrust_N(j) = in.thrust_N[j];
    p->torque_B_Nm.segment<3>(3 * j) = in.torque_B_Nm[j];
    p->quad_force_I_N.segment<3>(3 * j) = in.quad_disturbance_force_I_N[j];
  }
  p->payload_force_I_N = in.disturbance_force_I_N;
  p->payload_torque_P_Nm = in.disturbance_torque_P_Nm;
}

KaneSlungLoadModel::Workspace& KaneSlungLoadModel::GetWorkspace(const Context& context) const {
  return *workspace_.GetMutableScratch(context);
}

void KaneSlungLoadModel::FillAcceleration(const Workspace& ws, SlungLoadAcceleration* acc) const {
  const int n = num_quads();
  acc->a_IP_I_mps2 = ws.udot.head<3>();
  acc->alpha_IP_P_radps2 = ws.udot.segment<3>(3);
  acc->rddot_I_mps2.resize(n);
  acc->a_Ij_I_mps2 = ws.a_q_I;
  acc->alpha_Ij_B_radps2 = ws.alpha_q_B;
  acc->tension_N.resize(n);
  for (int j = 0; j < n; ++j) {
    acc->rddot_I_mps2[j] = ws.udot.segment<2>(6 + 2 * j);
    acc->tension_N[j] = std::max(0.0, ws.lambda[j] * description().quads[j].cable_length_m);
  }
}

SlungLoadAcceleration KaneSlungLoadModel::CalcAcceleration(const Context& context,
                                                           const SlungLoadInput& input) const {
  Workspace& ws = GetWorkspace(context);
  Pack(input, &ws.input);
  CalcDynamics(context.get_continuous_state(), ws.input, &ws);
  SlungLoadAcceleration acc;
  FillAcceleration(ws, &acc);
  return acc;
}

std::vector<double> KaneSlungLoadModel::CalcSignedTension(const Context& context,
                                                          const SlungLoadInput& input) const {
  Workspace& ws = GetWorkspace(context);
  Pack(input, &ws.input);
  CalcDynamics(context.get_continuous_state(), ws.input, &ws);
  std::vector<double> tension(num_quads());
  for (int j = 0; j < num_quads(); ++j) {
    tension[j] = ws.lambda[j] * description().quads[j].cable_length_m;
  }
  return tension;
}

// =============================================================================
// Time derivatives and projection
// =============================================================================

void KaneSlungLoadModel::DoCalcTimeDerivatives(const Context& context,
                                               Eigen::VectorXd* xdot) const {
  const int n = num_quads();
  Workspace& ws = GetWorkspace(context);
  // Copies into preallocated vectors of the same size: no allocation.
  const Inputs& in = input_ports();
  ws.input.thrust_N = in.thrust->Eval(context);
  ws.input.torque_B_Nm = in.torque->Eval(context);
  ws.input.payload_force_I_N = in.disturbance_payload_force->Eval(context);
  ws.input.payload_torque_P_Nm = in.disturbance_payload_torque->Eval(context);
  ws.input.quad_force_I_N = in.disturbance_quad_force->Eval(context);
  const Eigen::VectorXd& x = context.get_continuous_state();
  CalcDynamics(x, ws.input, &ws);
  Eigen::VectorXd& xd = *xdot;
  xd.segment<3>(payload_position_index()) = x.segment<3>(payload_velocity_index());
  xd.segment<4>(payload_quaternion_index()) =
      math::QuaternionRateWxyz(x.segment<4>(payload_quaternion_index()), ws.w_P);
  xd.segment(payload_velocity_index(), num_generalized_speeds()) = ws.udot;
  for (int j = 0; j < n; ++j) {
    xd.segment<2>(cable_tip_index(j)) = x.segment<2>(cable_tip_velocity_index(j));
    xd.segment<4>(quad_quaternion_index(j)) =
        math::QuaternionRateWxyz(x.segment<4>(quad_quaternion_index(j)),
                                 x.segment<3>(quad_angular_velocity_index(j)));
    xd.segment<3>(quad_angular_velocity_index(j)) = ws.alpha_q_B[j];
  }
}

bool KaneSlungLoadModel::ProjectState(Context* context, double,
                                      Eigen::VectorXd* error_estimate) const {
  Eigen::VectorXd& x = context->get_mutable_continuous_state();
  auto project = [&](int i) {
    const double norm = x.segment<4>(i).norm();
    if (!std::isfinite(norm) || !(norm > 0.0)) return false;
    x.segment<4>(i) /= norm;
    if (error_estimate != nullptr) {
      const Eigen::Vector4d q = x.segment<4>(i);
      error_estimate->segment<4>(i) -= q * q.dot(error_estimate->segment<4>(i));
    }
    return true;
  };
  if (!project(payload_quaternion_index())) return false;
  for (int j = 0; j < num_quads(); ++j) {
    if (!project(quad_quaternion_index(j))) return false;
  }
  return true;
}

}  // namespace slung::plant