#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include <pybind11/pybind11.h>

#include "diagram_builder.h"
#include "outer_loop.h"
#include "outer_loop_registry.h"

namespace slung::python {

/// One slung.run's Python outer loop (a slung.OuterLoop instance) and what
/// became of it. The Python objects are touched with the GIL held only; the
/// failure reason is read by the run's thread without it.
struct LoopBinding {
  pybind11::object loop;         ///< the slung.OuterLoop instance
  pybind11::object measurement;  ///< the slung._outer_loop.Measurement class
  pybind11::object exception;    ///< what update (or start) raised; None until then
  std::string type_name;         ///< the registered controller.type, "python-<n>"
  bool started = false;          ///< start(model) has been called

  /// "<ExceptionType>: <message> (...)" once the loop raised, else "".
  std::string FailureReason() const;
  void SetFailure(std::string reason);
  ~LoopBinding();

 private:
  mutable std::mutex mutex_;
  std::string failure_;
};

/// Adds the block "controller" that calls `binding`'s Python loop at every
/// outer sample (a PyOuterLoop: see py_outer_loop.cc).
control::OuterLoop& AddPyOuterLoop(const experiments::OuterLoopSetup& setup,
                                   std::shared_ptr<LoopBinding> binding, DiagramBuilder* builder);

/// slung._core.register_outer_loop and its OuterLoopRegistration (the C++
/// side of slung.OuterLoop; python/slung/_outer_loop.py uses them).
void BindOuterLoop(pybind11::module_& m);

/// RunContext::Options::failure_reason for a run of `registration` (an
/// OuterLoopRegistration, the `outer_loop` argument of _core.run).
std::function<std::string()> OuterLoopFailureReason(pybind11::handle registration);

}  // namespace slung::python
