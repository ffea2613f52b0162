// slung._core.register_outer_loop: a per-run controller.type for a Python
// slung.OuterLoop, registered in OuterLoopRegistry::Global() for the length of
// one slung.run.
#include <atomic>
#include <stdexcept>
#include <string>
#include <utility>

#include "py_outer_loop.h"

namespace py = pybind11;
namespace ex = slung::experiments;

namespace slung::python {

std::string LoopBinding::FailureReason() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return failure_;
}

void LoopBinding::SetFailure(std::string reason) {
  std::lock_guard<std::mutex> lock(mutex_);
  failure_ = std::move(reason);
}

LoopBinding::~LoopBinding() {
  // The last reference may go on a run's thread: drop the objects with the
  // GIL held (leak them rather than touch an interpreter that is gone).
  if (!Py_IsInitialized()) {
    loop.release();
    measurement.release();
    exception.release();
    return;
  }
  py::gil_scoped_acquire gil;
  loop = py::object();
  measurement = py::object();
  exception = py::object();
}

namespace {

// The Python loop has no [controller.<type>] keys: its own parameters live
// in the Python object.
struct NoKeys {
  template <typename Archive>
  void Serialize(Archive*) {}
};

// Registers the loop under "python-<n>" (n unique in this process) and
// unregisters it when Python calls unregister() or drops the registration.
class OuterLoopRegistration {
 public:
  explicit OuterLoopRegistration(py::object loop) : binding_(std::make_shared<LoopBinding>()) {
    binding_->loop = std::move(loop);
    binding_->measurement = py::module_::import("slung._outer_loop").attr("Measurement");
    binding_->exception = py::none();
    static std::atomic<int> next{1};
    for (;;) {
      binding_->type_name = "python-" + std::to_string(next++);
      if (ex::OuterLoopRegistry::Global().Find(binding_->type_name)) continue;  // a C++ type of that name
      std::shared_ptr<LoopBinding> binding = binding_;
      ex::OuterLoopRegistry::Global().Register(ex::MakeOuterLoopType<NoKeys>(
          binding_->type_name, "a Python slung.OuterLoop of this process (slung.run(..., controller=...))",
          [binding](const ex::OuterLoopSetup& setup, const NoKeys&, DiagramBuilder* builder) -> control::OuterLoop& {
            return AddPyOuterLoop(setup, binding, builder);
          }));
      break;
    }
    registered_ = true;
  }
  ~OuterLoopRegistration() { Unregister(); }
  OuterLoopRegistration(const OuterLoopRegistration&) = delete;
  OuterLoopRegistration& operator=(const OuterLoopRegistration&) = delete;

  void Unregister() {
    if (!registered_) return;
    registered_ = false;
    ex::OuterLoopRegistry::Global().Unregister(binding_->type_name);
  }
  const std::string& name() const { return binding_->type_name; }
  bool registered() const { return registered_; }
  py::object exception() const { return binding_->exception; }
  const std::shared_ptr<LoopBinding>& binding() const { return binding_; }

 private:
  std::shared_ptr<LoopBinding> binding_;
  bool registered_ = false;
};

}  // namespace

std::function<std::string()> OuterLoopFailureReason(py::handle registration) {
  std::shared_ptr<LoopBinding> binding = registration.cast<const OuterLoopRegistration&>().binding();
  return [binding] { return binding->FailureReason(); };
}

void BindOuterLoop(py::module_& m) {
  py::class_<OuterLoopRegistration>(m, "OuterLoopRegistration",
                                    "controller.type of a Python slung.OuterLoop for one slung.run")
      .def_property_readonly("name", &OuterLoopRegistration::name, "the registered controller.type")
      .def_property_readonly("registered", &OuterLoopRegistration::registered)
      .def_property_readonly("exception", &OuterLoopRegistration::exception,
                             "what the loop raised during the run (None if nothing)")
      .def("unregister", &OuterLoopRegistration::Unregister);
  m.def(
      "register_outer_loop", [](py::object loop) { return std::make_unique<OuterLoopRegistration>(std::move(loop)); },
      py::arg("loop"), "registers `loop` (a slung.OuterLoop) as a controller.type of this process");
}

}  // namespace slung::python
