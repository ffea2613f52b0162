#include "kane_slung_load_model.h"
#include "text_format.h"

#include <algorithm>
#include <any>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>

#include "arrowhead_solve.h"

namespace slung::plant {

namespace {

Eigen::Matrix3d Hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d S;
  S << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return S;
}

// ½ q ⊗ [0, ω] with ω in the body frame, (w, x, y, z) layout.
Eigen::Vector4d QuaternionRate(const Eigen::Vector4d& q, const Eigen::Vector3d& w_B) {
  const Eigen::Vector3d v = q.tail<3>();
  Eigen::Vector4d qdot;
  qdot(0) = -0.5 * v.dot(w_B);
  qdot.tail<3>() = 0.5 * (q(0) * w_B + v.cross(w_B));
  return qdot;
}

Eigen::Matrix3d RotationOf(const Eigen::Vector4d& q) {
  return Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized().toRotationMatrix();
}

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

struct KaneSlungLoadModel::PackedInput {
  explicit PackedInput(int n) : thrust_N(n), torque_B_Nm(3 * n), quad_force_I_N(3 * n) {}
  Eigen::VectorXd thrust_N;        // f_j
  Eigen::VectorXd torque_B_Nm;     // τ_j, 3 per quad
  Eigen::Vector3d payload_force_I_N = Eigen::Vector3d::Zero();   // Δ_t
  Eigen::Vector3d payload_torque_P_Nm = Eigen::Vector3d::Zero(); // Δ_r
  Eigen::VectorXd quad_force_I_N;  // Δ_j, 3 per quad
};

struct KaneSlungLoadModel::Workspace {
  struct Quad {
    Eigen::Vector3d L_I;                 // cable vector L_j
    double s = 0.0;                      // s_j = −L_j,z
    Eigen::Matrix<double, 3, 2> B;       // B_j
    Eigen::Matrix3d Rtx;                 // R_IP t_j^×
    Eigen::Vector3d a_c_I;               // a_c,j
    Eigen::Vector3d F_I;                 // m_j g_I + f_L,j + Δ_j
  };
  explicit Workspace(int n)
      : quad(n),
        M(n),
        h(6 + 2 * n),
        Q(6 + 2 * n),
        udot(6 + 2 * n),
        a_q_I(n),
        alpha_q_B(n),
        lambda(n),
        input(n),
        results_input(n) {}
  Eigen::Matrix3d R_IP;
  Eigen::Vector3d w_P;
  std::vector<Quad> quad;
  ArrowheadMatrix M;  // blocks of the mass matrix
  Eigen::VectorXd h, Q, udot;
  std::vector<Eigen::Vector3d> a_q_I;      // v̇_qj
  std::vector<Eigen::Vector3d> alpha_q_B;  // ω̇_j
  std::vector<double> lambda;              // λ_j, 1/s² (force λ_j L_j)
  PackedInput input;
  // The (x, input) of the results above. The monitors and the integrator's
  // first stage after an event evaluate the same point: compute it once.
  bool results_valid = false;
  Eigen::VectorXd results_x;
  PackedInput results_input;
};

namespace {
bool SameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0;
}
bool SameBits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0;
}
}  // namespace

KaneSlungLoadModel::KaneSlungLoadModel(std::string name, SlungLoadDescription description,
                                       bool ignore_attachment_offsets)
    : SlungLoadPlantBase(std::move(name), ReducedModelDescription(std::move(description),
                                                                  ignore_attachment_offsets)) {
  const int n = num_quads();
  for (const auto& q : this->description().quads) {
    quad_inertia_inverse_.push_back(q.inertia_B_kgm2.inverse());
  }
  DeclareContinuousState(StateToVector(SlungLoadState::AtRest(n)));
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
  check_size("r_I_m", s.r_I_m.size());
  check_size("v_I_mps", s.v_I_mps.size());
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
    const double r = s.r_I_m[j].norm();
    if (!(r < l)) {
      throw std::invalid_argument(
          "cable " + std::to_string(j + 1) + ": |r_j| = " + FormatNumber(r) + " m >= l_j = " + FormatNumber(l) +
          " m; the reduced model needs the cable above the horizontal, give |r_j| < l_j");
    }
    check_quaternion("q_Ij[" + std::to_string(j) + "]", s.q_Ij[j]);
    x.segment<2>(cable_tip_index(j)) = s.r_I_m[j];
    x.segment<2>(cable_tip_velocity_index(j)) = s.v_I_mps[j];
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
    s.r_I_m[j] = x.segment<2>(cable_tip_index(j));
    s.v_I_mps[j] = x.segment<2>(cable_tip_velocity_index(j));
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

KaneSlungLoadModel::PackedInput KaneSlungLoadModel::Pack(const SlungLoadInput& in) const {
  const int n = num_quads();
  if (static_cast<int>(in.thrust_N.size()) != n || static_cast<int>(in.torque_B_Nm.size()) != n ||
      static_cast<int>(in.quad_disturbance_force_I_N.size()) != n) {
    throw std::invalid_argument(
        "SlungLoadInput: thrust_N, torque_B_Nm and quad_disturbance_force_I_N have " +
        std::to_string(in.thrust_N.size()) + ", " + std::to_string(in.torque_B_Nm.size()) +
        ", " + std::to_string(in.quad_disturbance_force_I_N.size()) +
        " entries; give one per quadrotor (" + std::to_string(n) + ")");
  }
  PackedInput p(n);
  for (int j = 0; j < n; ++j) {
    p.thrust_N(j) = in.thrust_N[j];
    p.torque_B_Nm.segment<3>(3 * j) = in.torque_B_Nm[j];
    p.quad_force_I_N.segment<3>(3 * j) = in.quad_disturbance_force_I_N[j];
  }
  p.payload_force_I_N = in.disturbance_force_I_N;
  p.payload_torque_P_Nm = in.disturbance_torque_P_Nm;
  return p;
}

// Eq. (1): L_j = [r_j; −s_j], L̇_j = B_j v_j with B_j = [1₂; r_jᵀ/s_j] (erratum 1), and
// the quad velocities v_qj = W_j u (docs/equations.md §2).
void KaneSlungLoadModel::CalcKinematics(const Eigen::VectorXd& x, Workspace* ws) const {
  const int n = num_quads();
  ws->R_IP = RotationOf(x.segment<4>(payload_quaternion_index()));
  ws->w_P = x.segment<3>(payload_angular_velocity_index());
  for (int j = 0; j < n; ++j) {
    const auto& d = description().quads[j];
    const double l = d.cable_length_m;
    const Eigen::Vector2d r = x.segment<2>(cable_tip_index(j));
    const Eigen::Vector2d v = x.segment<2>(cable_tip_velocity_index(j));
    const double s2 = l * l - r.squaredNorm();
    if (!(s2 > 0.0)) {
      throw std::domain_error("cable " + std::to_string(j + 1) + ": |r_j| = " + FormatNumber(r.norm()) +
                              " m >= l_j = " + FormatNumber(l) +
                              " m; the reduced model cannot represent a cable at or below the "
                              "horizontal");
    }
    Workspace::Quad& q = ws->quad[j];
    q.s = std::sqrt(s2);
    q.L_I << r, -q.s;
    q.B.topRows<2>().setIdentity();
    q.B.row(2) = r.transpose() / q.s;
    q.Rtx = ws->R_IP * Hat(d.anchor_P_m);
    // Ḃ_j v_j = e3 (|v|² s² + (rᵀv)²)/s³.
    const double rv = r.dot(v);
    const double bdot_v = (v.squaredNorm() * s2 + rv * rv) / (s2 * q.s);
    q.a_c_I = ws->R_IP * ws->w_P.cross(ws->w_P.cross(d.anchor_P_m));
    q.a_c_I.z() += bdot_v;
  }
}

// Eq. (4): M = m_p W_pᵀW_p + blkdiag(0, J_p, 0) + Σ m_j W_jᵀW_j (erratum 2), kept as its
// arrowhead blocks: the payload block and one 2×2 block per cable.
void KaneSlungLoadModel::AssembleMassMatrix(Workspace* ws) const {
  const int n = num_quads();
  ArrowheadMatrix& M = ws->M;
  Eigen::Matrix<double, 6, 6>& A = M.A;
  const double m_p = description().payload_mass_kg;
  A.setZero();
  A.topLeftCorner<3, 3>().diagonal().setConstant(m_p);
  A.bottomRightCorner<3, 3>() = description().payload_inertia_P_kgm2;
  for (int j = 0; j < n; ++j) {
    const double m = description().quads[j].mass_kg;
    const Workspace::Quad& q = ws->quad[j];
    // m_j W_jᵀW_j, W_j = [1, −R t^×, B_j].
    A.topLeftCorner<3, 3>().diagonal().array() += m;
    A.topRightCorner<3, 3>() -= m * q.Rtx;
    A.bottomRightCorner<3, 3>().noalias() += m * q.Rtx.transpose() * q.Rtx;
    M.C[j].topRows<3>() = m * q.B;
    M.C[j].bottomRows<3>().noalias() = -m * q.Rtx.transpose() * q.B;
    M.D[j].noalias() = m * q.B.transpose() * q.B;
  }
  A.bottomLeftCorner<3, 3>() = A.topRightCorner<3, 3>().transpose();
}

// Eq. (5): h = C(x, u) u from a_c,j = R_IP ω_p×(ω_p×t_j) + Ḃ_j v_j (erratum 3).
void KaneSlungLoadModel::AssembleVelocityProducts(Workspace* ws) const {
  const int n = num_quads();
  Eigen::VectorXd& h = ws->h;
  const Eigen::Matrix3d& J_p = description().payload_inertia_P_kgm2;
  h.head<3>().setZero();
  h.segment<3>(3) = ws->w_P.cross(J_p * ws->w_P);
  for (int j = 0; j < n; ++j) {
    const double m = description().quads[j].mass_kg;
    const Workspace::Quad& q = ws->quad[j];
    h.head<3>() += m * q.a_c_I;
    h.segment<3>(3) -= m * q.Rtx.transpose() * q.a_c_I;
    h.segment<2>(6 + 2 * j) = m * q.B.transpose() * q.a_c_I;
  }
}

// Eq. (6): Q = G + F + Δ, the generalized forces of gravity, lift and disturbances
// (erratum 4: not printed; appendix A2).
void KaneSlungLoadModel::AssembleGeneralizedForces(const Eigen::VectorXd& x,
                                                   const PackedInput& in, Workspace* ws) const {
  const int n = num_quads();
  const Eigen::Vector3d g_I(0.0, 0.0, description().gravity_mps2);
  Eigen::VectorXd& Q = ws->Q;
  Q.head<3>() = description().payload_mass_kg * g_I + in.payload_force_I_N;
  Q.segment<3>(3) = in.payload_torque_P_Nm;
  for (int j = 0; j < n; ++j) {
    Workspace::Quad& q = ws->quad[j];
    const Eigen::Vector4d quat = x.segment<4>(quad_quaternion_index(j));
    const Eigen::Vector3d body_z_I = RotationOf(quat).col(2);
    q.F_I = description().quads[j].mass_kg * g_I - in.thrust_N(j) * body_z_I +
            in.quad_force_I_N.segment<3>(3 * j);
    Q.head<3>() += q.F_I;
    Q.segment<3>(3) -= q.Rtx.transpose() * q.F_I;
    Q.segment<2>(6 + 2 * j) = q.B.transpose() * q.F_I;
  }
}

// Eq. (2)-(3): M u̇ + h = Q for the payload and cables, and J_j ω̇_j + ω_j × J_j ω_j = τ_j
// for each quadrotor.
void KaneSlungLoadModel::CalcDynamics(const Eigen::VectorXd& x, const PackedInput& in,
                                      Workspace* ws) const {
  const int n = num_quads();
  const PackedInput& last = ws->results_input;
  if (ws->results_valid && SameBits(x, ws->results_x) && SameBits(in.thrust_N, last.thrust_N) &&
      SameBits(in.torque_B_Nm, last.torque_B_Nm) && SameBits(in.quad_force_I_N, last.quad_force_I_N) &&
      SameBits(in.payload_force_I_N, last.payload_force_I_N) &&
      SameBits(in.payload_torque_P_Nm, last.payload_torque_P_Nm)) {
    return;
  }
  ws->results_valid = false;
  CalcKinematics(x, ws);
  AssembleMassMatrix(ws);
  AssembleVelocityProducts(ws);
  AssembleGeneralizedForces(x, in, ws);
  ws->udot = ws->Q - ws->h;
  SolveArrowhead(ws->M, ws->udot);
  const Eigen::Vector3d a_p = ws->udot.head<3>();
  const Eigen::Vector3d alpha_p = ws->udot.segment<3>(3);
  for (int j = 0; j < n; ++j) {
    const auto& d = description().quads[j];
    const Workspace::Quad& q = ws->quad[j];
    ws->a_q_I[j] = a_p - q.Rtx * alpha_p + q.B * ws->udot.segment<2>(6 + 2 * j) + q.a_c_I;
    ws->lambda[j] =
        q.L_I.dot(q.F_I - d.mass_kg * ws->a_q_I[j]) / (d.cable_length_m * d.cable_length_m);
    const Eigen::Vector3d w = x.segment<3>(quad_angular_velocity_index(j));
    ws->alpha_q_B[j] = quad_inertia_inverse_[j] *
                       (in.torque_B_Nm.segment<3>(3 * j) - w.cross(d.inertia_B_kgm2 * w));
  }
  ws->results_x = x;
  ws->results_input = in;
  ws->results_valid = true;
}

KaneSlungLoadModel::Workspace& KaneSlungLoadModel::GetWorkspace(const Context& context) const {
  std::any& slot = context.scratch(0);
  if (!slot.has_value()) slot = std::make_shared<Workspace>(num_quads());
  return *std::any_cast<std::shared_ptr<Workspace>&>(slot);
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
  CalcDynamics(context.get_continuous_state(), Pack(input), &ws);
  SlungLoadAcceleration acc;
  FillAcceleration(ws, &acc);
  return acc;
}

std::vector<double> KaneSlungLoadModel::CalcSignedTension(const Context& context,
                                                          const SlungLoadInput& input) const {
  Workspace& ws = GetWorkspace(context);
  CalcDynamics(context.get_continuous_state(), Pack(input), &ws);
  std::vector<double> tension(num_quads());
  for (int j = 0; j < num_quads(); ++j) {
    tension[j] = ws.lambda[j] * description().quads[j].cable_length_m;
  }
  return tension;
}

Eigen::VectorXd KaneSlungLoadModel::CalcGeneralizedSpeeds(const SlungLoadState& state) const {
  return StateToVector(state).segment(payload_velocity_index(), num_generalized_speeds());
}

Eigen::MatrixXd KaneSlungLoadModel::CalcMassMatrix(const SlungLoadState& state) const {
  Workspace ws(num_quads());
  CalcKinematics(StateToVector(state), &ws);
  AssembleMassMatrix(&ws);
  return ws.M.ToDense();
}

Eigen::VectorXd KaneSlungLoadModel::CalcVelocityProducts(const SlungLoadState& state) const {
  Workspace ws(num_quads());
  CalcKinematics(StateToVector(state), &ws);
  AssembleVelocityProducts(&ws);
  return ws.h;
}

Eigen::VectorXd KaneSlungLoadModel::CalcGeneralizedForces(const SlungLoadState& state,
                                                          const SlungLoadInput& input) const {
  Workspace ws(num_quads());
  const Eigen::VectorXd x = StateToVector(state);
  CalcKinematics(x, &ws);
  AssembleGeneralizedForces(x, Pack(input), &ws);
  return ws.Q;
}

void KaneSlungLoadModel::DoCalcTimeDerivatives(const Context& context,
                                               Eigen::VectorXd* xdot) const {
  const int n = num_quads();
  Workspace& ws = GetWorkspace(context);
  // Copies into preallocated vectors of the same size: no allocation.
  ws.input.thrust_N = EvalInput(context, 0);
  ws.input.torque_B_Nm = EvalInput(context, 1);
  ws.input.payload_force_I_N = EvalInput(context, 2);
  ws.input.payload_torque_P_Nm = EvalInput(context, 3);
  ws.input.quad_force_I_N = EvalInput(context, 4);
  const Eigen::VectorXd& x = context.get_continuous_state();
  CalcDynamics(x, ws.input, &ws);
  Eigen::VectorXd& xd = *xdot;
  xd.segment<3>(payload_position_index()) = x.segment<3>(payload_velocity_index());
  xd.segment<4>(payload_quaternion_index()) =
      QuaternionRate(x.segment<4>(payload_quaternion_index()), ws.w_P);
  xd.segment(payload_velocity_index(), num_generalized_speeds()) = ws.udot;
  for (int j = 0; j < n; ++j) {
    xd.segment<2>(cable_tip_index(j)) = x.segment<2>(cable_tip_velocity_index(j));
    xd.segment<4>(quad_quaternion_index(j)) =
        QuaternionRate(x.segment<4>(quad_quaternion_index(j)),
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
