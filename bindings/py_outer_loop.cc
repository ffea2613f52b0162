// PyOuterLoop: the outer loop of a closed-loop experiment whose law is a
// Python slung.OuterLoop (python/slung/_outer_loop.py documents the side the
// user sees).
#include "py_outer_loop.h"

#include <map>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>

#include "closed_loop_config.h"
#include "control_configuration.h"
#include "equilibrium_lift.h"
#include "path.h"
#include "scenario_config.h"
#include "slung_load_measurement_inputs.h"
#include "slung_load_signals.h"
#include "text_format.h"
#include "virtual_control_law.h"

namespace py = pybind11;

namespace slung::python {

namespace {

// A numpy copy of `size` values with `shape` (C order).
py::array_t<double> Array(const double* data, std::vector<py::ssize_t> shape) {
  py::array_t<double> out(shape);
  std::copy(data, data + out.size(), out.mutable_data());
  return out;
}
py::array_t<double> Array(const Eigen::VectorXd& v, std::vector<py::ssize_t> shape) {
  return Array(v.data(), std::move(shape));
}
// A 3×3 Eigen matrix (column-major) as a numpy (3, 3) array.
py::array_t<double> Matrix(const Eigen::Matrix3d& m) {
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> r = m;
  return Array(r.data(), {3, 3});
}

// `name` as an interned Python str, kept for the life of the process (the GIL held).
PyObject* Interned(const std::string& name) {
  static std::map<std::string, PyObject*>* names = new std::map<std::string, PyObject*>();
  PyObject*& s = (*names)[name];
  if (s == nullptr) s = PyUnicode_InternFromString(name.c_str());
  if (s == nullptr) throw py::error_already_set();
  return s;
}

// Raises a Python ValueError (caught with the loop's own exceptions).
[[noreturn]] void RaiseValueError(const std::string& message) {
  PyErr_SetString(PyExc_ValueError, message.c_str());
  throw py::error_already_set();
}

// Outer loop whose update calls the Python loop's update(t, measurement), the
// GIL held, between the path bookkeeping done here: the segment (Path::Advance,
// never back), the reference on it (Path::Evaluate, ψ_d, R_d = Rz(ψ_d)) and
// e_r, so that the path report, /summary and the viewer work for any law.
// The switch guard of the paper's controller is not applied. Before the first
// update: the hover trim, yaw 0 (the OuterLoop contract).
class PyOuterLoop : public control::OuterLoop {
 public:
  PyOuterLoop(const experiments::OuterLoopSetup& setup, std::shared_ptr<LoopBinding> binding)
      : OuterLoop("controller", setup.closed_loop.model.num_quads(), setup.closed_loop.controller.period_s),
        model_(setup.closed_loop.model),
        configuration_(model_.Anchors(), setup.closed_loop.controller.weights),
        path_(setup.closed_loop.segments, setup.closed_loop.path_options),
        binding_(std::move(binding)) {
    namespace sig = plant::signals;
    const int n = num_quads();
    measurement_ = plant::SlungLoadMeasurementInputs(n, plant::SlungLoadMeasurementInputs::Position::kDeclare,
                                                     input_port_declarer());
    for (auto& [name, info] : std::vector<std::pair<std::string, SignalInfo>>{
             {"quad_position", sig::QuadPosition(n)},
             {"quad_velocity", sig::QuadVelocity(n)},
             {"quad_quaternion", sig::QuadQuaternion(n)},
             {"quad_angular_velocity", sig::QuadAngularVelocity(n)},
             {"delta_T_hat", sig::EffectiveForceDisturbance()},
             {"delta_R_hat", sig::EffectiveTorqueDisturbance()},
             {"delta_perp_hat", sig::PerpendicularQuadDisturbance(n)}}) {
      DeclareInputPort(name, info);
    }
    for (int i = 0; i < num_input_ports(); ++i) {
      const InputPort& in = get_input_port(i);
      inputs_.push_back({&in, std::vector<py::ssize_t>(in.info().shape.begin(), in.info().shape.end())});
    }
    segment_ = DeclareAbstractState(0);
    DeclareContractOutputs(control::HoverVirtualForce(configuration_, model_), Eigen::VectorXd::Zero(n),
                           path_.PayloadYaw(0));
    DeclarePeriodicDiscreteUpdate(period_s(), setup.closed_loop.controller.offset_s, &PyOuterLoop::Update,
                                  "Python outer loop (slung.OuterLoop.update)");
  }
  ~PyOuterLoop() override;

 private:
  struct Sample {
    int index = 0;
    control::PathReference ref;
    double psi_d = 0.0;
    Eigen::Matrix3d R_d;
    Eigen::Vector3d e_r;
  };

  void Update(const Context& context, DiscreteValues* next) const {
    const double t = context.get_time();
    const math::SlungLoadMeasurement m = measurement_.Eval(context);
    Sample s;
    s.index = path_.Advance(context.get_abstract_state(segment_), t, m.p_IP_I_m);
    s.ref = path_.Evaluate(s.index, m.p_IP_I_m, m.v_IP_I_mps);
    s.psi_d = path_.PayloadYaw(s.index);
    s.R_d = path_.PayloadAttitudeCommand(s.index);
    s.e_r = control::VirtualControlLaw::AttitudeError(m.R_IP, s.R_d);
    const Command command = CallPython(context, t, s);
    next->get_mutable(segment_) = s.index;
    WriteCommand(t, command, next);
    WriteReport(Report{s.index, s.ref.e_p, s.ref.e_v, s.e_r, s.psi_d}, next);
  }

  // start (once) and update, the GIL held. A Python exception is kept on the
  // binding and ends the run (the simulator's failure; the status comes from
  // LoopBinding::FailureReason).
  Command CallPython(const Context& context, double t, const Sample& s) const {
    py::gil_scoped_acquire gil;
    if (!kept_thread_state_) {
      // One Python thread state for the run's thread, not one per sample.
      gil.inc_ref();
      kept_thread_state_ = true;
      thread_ = std::this_thread::get_id();
    }
    try {
      if (!binding_->started) {
        binding_->started = true;
        binding_->loop.attr("_slung_start")(ModelDict());
      }
      py::object result = binding_->loop.attr("update")(t, Measurement(context, s));
      return ToCommand(result);
    } catch (py::error_already_set& e) {
      const std::string type = py::str(e.type().attr("__name__"));
      const std::string message = py::str(e.value());
      if (e.trace()) PyException_SetTraceback(e.value().ptr(), e.trace().ptr());
      binding_->exception = e.value();
      binding_->SetFailure(type + ": " + message + " (slung.OuterLoop at t = " + FormatNumber(t) + " s)");
      throw std::runtime_error(binding_->FailureReason());
    }
  }

  py::object Measurement(const Context& context, const Sample& s) const;
  // Each input port, given to update under its own name with this shape.
  struct Input {
    const InputPort* port;
    std::vector<py::ssize_t> shape;
  };
  py::dict ModelDict() const;
  Command ToCommand(const py::object& result) const;

  plant::SlungLoadDescription model_;
  control::ControlConfiguration configuration_;
  control::Path path_;
  std::shared_ptr<LoopBinding> binding_;
  plant::SlungLoadMeasurementInputs measurement_;
  AbstractStateIndex<int> segment_;
  mutable bool kept_thread_state_ = false;
  mutable std::thread::id thread_;
  std::vector<Input> inputs_;
};

PyOuterLoop::~PyOuterLoop() {
  // The thread state kept by CallPython goes with the run's thread (on
  // another thread it is left: PyThreadState_DeleteCurrent must run on its own).
  if (!kept_thread_state_ || thread_ != std::this_thread::get_id() || !Py_IsInitialized()) return;
  py::gil_scoped_acquire gil;
  gil.dec_ref();
}

py::object PyOuterLoop::Measurement(const Context& context, const Sample& s) const {
  py::object out = binding_->measurement();
  auto set = [&](const std::string& name, py::object value) {
    if (PyObject_SetAttr(out.ptr(), Interned(name), value.ptr()) != 0) throw py::error_already_set();
  };
  for (const Input& in : inputs_) set(in.port->name(), Array(in.port->Eval(context), in.shape));
  set("segment_index", py::int_(s.index));
  set("e_p", Array(s.ref.e_p.data(), {3}));
  set("e_v", Array(s.ref.e_v.data(), {3}));
  set("e_p_dot", Array(s.ref.e_p_dot.data(), {3}));
  set("v_d", Array(s.ref.v_d.data(), {3}));
  set("v_d_dot", Array(s.ref.v_d_dot.data(), {3}));
  set("psi_d", py::float_(s.psi_d));
  set("R_d", Matrix(s.R_d));
  set("e_r", Array(s.e_r.data(), {3}));
  return out;
}

py::dict PyOuterLoop::ModelDict() const {
  const py::ssize_t n = num_quads();
  Eigen::VectorXd mass(n), length(n), weight(n), anchor(3 * n), E(9 * n), inertia(9 * n);
  for (int j = 0; j < n; ++j) {
    const plant::QuadrotorDescription& q = model_.quads[j];
    mass(j) = q.mass_kg;
    length(j) = q.cable_length_m;
    weight(j) = configuration_.a(j);
    anchor.segment<3>(3 * j) = q.anchor_P_m;
    const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> Ej = configuration_.E(j), Jj = q.inertia_B_kgm2;
    E.segment<9>(9 * j) = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(Ej.data());
    inertia.segment<9>(9 * j) = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(Jj.data());
  }
  py::dict d;
  d["num_quads"] = n;
  d["period_s"] = period_s();
  d["gravity_mps2"] = model_.gravity_mps2;
  d["g_I_mps2"] = Array(Eigen::Vector3d(0.0, 0.0, model_.gravity_mps2), {3});
  d["payload_mass_kg"] = model_.payload_mass_kg;
  d["payload_inertia_P_kgm2"] = Matrix(model_.payload_inertia_P_kgm2);
  d["quad_mass_kg"] = Array(mass, {n});
  d["quad_inertia_B_kgm2"] = Array(inertia, {n, 3, 3});
  d["cable_length_m"] = Array(length, {n});
  d["anchor_P_m"] = Array(anchor, {n, 3});
  d["weights"] = Array(weight, {n});
  d["E_per_m"] = Array(E, {n, 3, 3});
  d["hover_force_I_N"] = Array(control::HoverVirtualForce(configuration_, model_), {n, 3});
  return d;
}

// update's result: the N×3 forces, or (forces, N yaw angles).
control::OuterLoop::Command PyOuterLoop::ToCommand(const py::object& result) const {
  const int n = num_quads();
  py::object forces = result, yaw = py::none();
  if (py::isinstance<py::tuple>(result)) {
    const py::tuple t = result;
    if (t.size() != 2) {
      RaiseValueError("slung.OuterLoop.update returned a tuple of " + std::to_string(t.size()) +
                      " items; return the force command (N×3), or (forces, yaw) with N yaw angles");
    }
    forces = t[0];
    yaw = t[1];
  }
  using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
  const Doubles f = Doubles::ensure(forces);
  if (!f || f.ndim() != 2 || f.shape(0) != n || f.shape(1) != 3) {
    if (!f) PyErr_Clear();
    std::string shape = "(";
    for (py::ssize_t i = 0; f && i < f.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(f.shape(i));
    shape = f ? "of shape " + shape + (f.ndim() == 1 ? ",)" : ")") : "that are not an array of numbers";
    RaiseValueError("slung.OuterLoop.update returned forces " + shape + "; return the force command " +
                    "as an array of shape (" + std::to_string(n) + ", 3), N, F_I (NED), one row per quadrotor");
  }
  Command c;
  for (int j = 0; j < n; ++j) c.f_v_I_N.emplace_back(f.at(j, 0), f.at(j, 1), f.at(j, 2));
  c.quad_yaw_rad = Eigen::VectorXd::Zero(n);
  if (!yaw.is_none()) {
    const Doubles y = Doubles::ensure(yaw);
    if (!y || y.ndim() != 1 || y.shape(0) != n) {
      if (!y) PyErr_Clear();
      RaiseValueError("slung.OuterLoop.update returned a yaw command that is not " + std::to_string(n) +
                      " numbers; return (forces, yaw) with yaw of shape (" + std::to_string(n) + ",), rad");
    }
    for (int j = 0; j < n; ++j) c.quad_yaw_rad(j) = y.at(j);
  }
  return c;
}

}  // namespace

control::OuterLoop& AddPyOuterLoop(const experiments::OuterLoopSetup& setup,
                                   std::shared_ptr<LoopBinding> binding, DiagramBuilder* builder) {
  return builder->AddSystem<PyOuterLoop>(setup, std::move(binding));
}

}  // namespace slung::python
