// slung._core: the C++ side of `import slung` (python/slung wraps it).
#include <csignal>
#include <future>
#include <sstream>
#include <thread>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "config_builder.h"
#include "experiment_registry.h"
#include "exit_codes.h"
#include "py_outer_loop.h"
#include "py_request.h"
#include "record_convert.h"
#include "text_format.h"

namespace py = pybind11;
namespace ex = slung::experiments;

namespace slung::python {

BuiltConfig Build(const ex::ConfigOptions& options) {
  BuiltConfig built;
  std::ostringstream messages;
  built.code = ex::BuildConfig(ex::ExperimentRegistry::Global(), options, &built.experiment, &built.config, messages,
                               &built.problems);
  built.messages = messages.str();
  return built;
}

ex::RunRequest MakeRequest(const std::string& command_line, StopFlag* flag, std::ostream* messages) {
  ex::RunRequest request;
  request.command_line = command_line;
  request.context.stop_flag = &flag->stop;
  request.context.stop_signal = &flag->signal;
  request.context.progress = nullptr;  // slung.run sets std::cerr, as `slung run`
  request.messages = messages;
  return request;
}

void WaitInterruptibly(const std::function<bool(int)>& wait, StopFlag* flag) {
  for (;;) {
    bool done = false;
    {
      py::gil_scoped_release release;
      done = wait(50);
    }
    if (done) return;
    if (PyErr_CheckSignals() != 0) {
      flag->signal = SIGINT;
      flag->stop = true;
      {
        py::gil_scoped_release release;
        while (!wait(50)) {
        }
      }
      throw py::error_already_set();
    }
  }
}

namespace {

ex::ConfigOptions Options(const std::string& experiment, const std::string& config_file,
                          const std::vector<std::string>& sets, const std::string& t_final,
                          const std::string& seed) {
  return ex::ConfigOptions{experiment, config_file, sets, t_final, seed};
}

py::dict ConfigFailure(const BuiltConfig& built) {
  py::dict out;
  out["code"] = built.code;
  out["messages"] = built.messages;
  out["problems"] = built.problems;
  return out;
}

py::list Experiments() {
  py::list out;
  for (const ex::Experiment* e : ex::ExperimentRegistry::Global().List()) {
    out.append(py::make_tuple(e->name(), e->description()));
  }
  return out;
}

py::dict Config(const std::string& experiment, const std::string& config_file,
                const std::vector<std::string>& sets, const std::string& t_final, const std::string& seed) {
  const BuiltConfig built = Build(Options(experiment, config_file, sets, t_final, seed));
  py::dict out = ConfigFailure(built);
  if (built.code == ex::exit_code::kOk) out["text"] = ex::ToTomlText(built.config);
  return out;
}

// Runs one experiment (into `out`, or into memory when `out` is empty) on a
// thread of its own, the GIL released, so that Ctrl-C can be seen meanwhile.
py::dict Run(const std::string& experiment, const std::string& config_file,
             const std::vector<std::string>& sets, const std::string& t_final, const std::string& seed,
             const std::string& out, bool force, const std::string& command_line, const py::object& outer_loop) {
  const BuiltConfig built = Build(Options(experiment, config_file, sets, t_final, seed));
  if (built.code != ex::exit_code::kOk) return ConfigFailure(built);
  std::ostringstream messages;
  if (!out.empty()) {
    if (int code = ex::CheckOutput(out, force, messages); code != ex::exit_code::kOk) {
      return py::dict(py::arg("code") = code, py::arg("messages") = messages.str());
    }
  }
  StopFlag flag;
  ex::RunRequest request = MakeRequest(command_line, &flag, &messages);
  request.context.progress = &std::cerr;
  if (!outer_loop.is_none()) request.context.failure_reason = OuterLoopFailureReason(outer_loop);
  MemoryRecord record;
  ex::RunOutcome outcome;
  auto work = std::async(std::launch::async, [&] {
    try {
      outcome = out.empty() ? ex::RunToMemory(*built.experiment, built.config, &record, request)
                            : ex::RunToFile(*built.experiment, built.config, out, force, request);
    } catch (const std::exception& e) {
      outcome = {ex::exit_code::kSoftware, std::string("failed: internal error: ") + e.what()};
    }
  });
  WaitInterruptibly([&](int ms) {
    return work.wait_for(std::chrono::milliseconds(ms)) == std::future_status::ready;
  }, &flag);
  py::dict result;
  result["code"] = outcome.code;
  result["status"] = outcome.status;
  result["messages"] = messages.str();
  if (out.empty() && !outcome.status.empty()) result["record"] = RecordToDict(record);
  return result;
}

}  // namespace

}  // namespace slung::python

PYBIND11_MODULE(_core, m) {
  using namespace slung::python;
  m.doc() = "Slung's C++ core: experiments, configurations, runs and rollouts (see the slung package)";
  m.def("experiments", &Experiments, "[(name, description)] as `slung list` prints them");
  m.def("config", &Config, py::arg("experiment"), py::arg("config_file"), py::arg("sets"),
        py::arg("t_final"), py::arg("seed"));
  m.def("run", &Run, py::arg("experiment"), py::arg("config_file"), py::arg("sets"), py::arg("t_final"),
        py::arg("seed"), py::arg("out"), py::arg("force"), py::arg("command_line"),
        py::arg("outer_loop") = py::none());
  BindRollout(m);
  BindEnv(m);
  BindOuterLoop(m);
}
