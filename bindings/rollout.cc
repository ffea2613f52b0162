// slung._core.rollout: many in-memory runs on a reused pool of C++ threads.
#include <algorithm>
#include <map>
#include <memory>
#include <sstream>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "exit_codes.h"
#include "py_request.h"
#include "record_convert.h"
#include "worker_pool.h"

namespace py = pybind11;
namespace ex = slung::experiments;

namespace slung::python {

namespace {

// What a rollout keeps of one run: its outcome and the kept datasets.
struct RunResult {
  ex::RunOutcome outcome;
  std::string messages;
  std::map<std::string, MemoryRecord::Dataset> kept;  // by path without the leading '/'
  std::vector<std::string> available;  // every dataset path of the run
};

WorkerPool& Pool(int threads) {
  static std::unique_ptr<WorkerPool> pool;
  if (!pool || pool->size() != threads) {
    pool.reset();  // joins the idle workers of the previous size
    pool = std::make_unique<WorkerPool>(threads);
  }
  return *pool;
}

// One run of the rollout, on a worker thread: no Python, no HDF5.
void RunOne(const BuiltConfig& built, const std::vector<std::string>& keep,
            const std::string& command_line, StopFlag* flag, RunResult* result) {
  std::ostringstream messages;
  try {
    MemoryRecord record;
    const ex::RunRequest request = MakeRequest(command_line, flag, &messages);
    result->outcome = ex::RunToMemory(*built.experiment, built.config, &record, request);
    for (const auto& [path, dataset] : record.datasets()) result->available.push_back(path.substr(1));
    for (const std::string& path : keep) {
      const auto it = record.datasets().find("/" + path);
      if (it != record.datasets().end()) result->kept[path] = std::move(it->second);
    }
  } catch (const std::exception& e) {
    result->outcome = {ex::exit_code::kSoftware, std::string("failed: internal error: ") + e.what()};
  }
  result->messages = messages.str();
}

py::dict Results(const std::vector<RunResult>& results) {
  py::list codes, statuses, messages, kept;
  for (const RunResult& r : results) {
    codes.append(r.outcome.code);
    statuses.append(r.outcome.status);
    messages.append(r.messages);
    py::dict data;
    for (const auto& [path, dataset] : r.kept) data[py::str(path)] = DatasetValue(dataset);
    kept.append(data);
  }
  py::dict out;
  out["code"] = 0;
  out["codes"] = codes;
  out["statuses"] = statuses;
  out["messages"] = messages;
  out["kept"] = kept;
  out["available"] = results.empty() ? std::vector<std::string>{} : results.front().available;
  return out;
}

// configs: one list of "key=value" assignments per run, as `set` gives them.
py::dict Rollout(const std::string& experiment, const std::vector<std::vector<std::string>>& configs,
                 const std::vector<std::string>& keep, int threads, const std::string& command_line) {
  std::vector<BuiltConfig> built;
  for (std::size_t i = 0; i < configs.size(); ++i) {
    built.push_back(Build(ex::ConfigOptions{experiment, "", configs[i], "", ""}));
    const BuiltConfig& b = built.back();
    if (b.code != ex::exit_code::kOk) {
      py::dict out;
      out["code"] = b.code;
      out["run"] = i;
      out["messages"] = b.messages;
      out["problems"] = b.problems;
      return out;
    }
  }
  std::vector<RunResult> results(configs.size());
  StopFlag flag;
  JobLatch latch(configs.size());
  WorkerPool& pool = Pool(std::max(1, threads));
  for (std::size_t i = 0; i < configs.size(); ++i) {
    pool.Submit([&, i] {
      RunOne(built[i], keep, command_line, &flag, &results[i]);
      latch.Done();
    });
  }
  if (!configs.empty()) WaitInterruptibly([&](int ms) { return latch.WaitFor(ms); }, &flag);
  return Results(results);
}

}  // namespace

void BindRollout(py::module_& m) {
  m.def("rollout", &Rollout, py::arg("experiment"), py::arg("configs"), py::arg("keep"),
        py::arg("threads"), py::arg("command_line"));
}

}  // namespace slung::python
