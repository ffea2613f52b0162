// slung._core's environment sessions (python/slung/env.py wraps them): one
// ClosedLoopSession per environment, stepped alone or a batch at a time on a
// pool of C++ threads with the GIL released.
#include <memory>
#include <sstream>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "campaign_sampler.h"
#include "campaign_spec.h"
#include "closed_loop_session.h"
#include "config_builder.h"
#include "exit_codes.h"
#include "experiment_registry.h"
#include "py_request.h"
#include "worker_pool.h"

namespace py = pybind11;
namespace ex = slung::experiments;

namespace slung::python {

namespace {

// One environment: its options and its current episode (null before reset).
struct EnvSession {
  const ex::Experiment* experiment = nullptr;
  ex::SessionOptions options;
  std::unique_ptr<ex::ClosedLoopSession> episode;
  std::string error;  ///< what the last batch call threw for this env

  void Reset(const std::string& config_text, const std::string& out) {
    episode.reset();  // closes the previous episode's file first
    ex::SessionOptions o = options;
    o.out = out;
    episode = std::make_unique<ex::ClosedLoopSession>(*experiment, toml::parse(config_text), o);
  }
  ex::ClosedLoopSession& Episode() {
    if (!episode) throw std::logic_error("call reset() before step()");
    return *episode;
  }
};

std::shared_ptr<EnvSession> MakeSession(const std::string& experiment, const std::string& mode, bool yaw,
                                        const std::map<std::string, double>& weights, bool force,
                                        const std::string& command_line) {
  auto s = std::make_shared<EnvSession>();
  s->experiment = ex::ExperimentRegistry::Global().Find(experiment);
  if (s->experiment == nullptr) throw std::invalid_argument("no experiment named '" + experiment + "'");
  s->options.mode = mode == "direct" ? ex::ActionOuterLoop::Mode::kDirect : ex::ActionOuterLoop::Mode::kResidual;
  s->options.yaw = yaw;
  ex::RewardWeights& w = s->options.reward;
  const std::map<std::string, double*> fields{{"position", &w.position}, {"velocity", &w.velocity},
                                              {"attitude", &w.attitude}, {"effort", &w.effort},
                                              {"slack", &w.slack},       {"tension", &w.tension},
                                              {"tension_limit_N", &w.tension_limit_N}};
  for (const auto& [name, value] : weights) *fields.at(name) = value;
  s->options.force = force;
  s->options.command_line = command_line;
  return s;
}

py::dict Info(const ex::StepResult& r) {
  py::dict info;
  info["status"] = r.status;
  info["time_s"] = r.time_s;
  info["segment_index"] = r.segment_index;
  info["paper_command"] = r.paper_command;
  info["applied_command"] = r.applied_command;
  info["reward_terms"] = r.terms;
  return info;
}

py::tuple Result(const ex::StepResult& r) {
  return py::make_tuple(Eigen::VectorXd(r.observation), r.reward, r.terminated, r.truncated, Info(r));
}

// sets: the env's config keys; spec: a campaign spec text (experiment, seed,
// runs, [base] = the sets, [[vary]]); run: the episode's index.
py::dict Sample(const std::string& experiment, const std::vector<std::string>& sets, const std::string& spec_text,
                std::int64_t run) {
  const BuiltConfig built = Build(ex::ConfigOptions{experiment, "", sets, "", ""});
  py::dict out;
  out["code"] = built.code;
  out["messages"] = built.messages;
  out["problems"] = built.problems;
  if (built.code != ex::exit_code::kOk) return out;
  std::vector<std::string> problems;
  toml::table config = built.config;
  if (!spec_text.empty()) {
    const ex::campaign::CampaignSpec spec = ex::campaign::ParseCampaignSpec(spec_text, "vary", &problems);
    if (problems.empty()) config = ex::campaign::RunConfig(spec, built.config, ex::campaign::SampleRun(spec, run), &problems);
  }
  if (!problems.empty()) {
    out["code"] = ex::exit_code::kDataError;
    out["problems"] = problems;
    out["messages"] = "the vary entries: " + problems.front();
    return out;
  }
  out["text"] = ex::ToTomlText(config);
  return out;
}

WorkerPool& EnvPool(int threads) {
  static std::unique_ptr<WorkerPool> pool;
  if (!pool || pool->size() != threads) {
    pool.reset();
    pool = std::make_unique<WorkerPool>(threads);
  }
  return *pool;
}

// Steps (or, where configs[i] is not empty, resets) every env on `threads`
// threads; returns the stacked arrays and one info per env.
py::tuple StepMany(const std::vector<std::shared_ptr<EnvSession>>& envs,
                   const Eigen::Ref<const Eigen::MatrixXd>& actions, const std::vector<std::string>& configs,
                   int threads) {
  const std::size_t m = envs.size();
  {
    py::gil_scoped_release release;
    JobLatch latch(m);
    WorkerPool& pool = EnvPool(std::max(1, threads));
    for (std::size_t i = 0; i < m; ++i) {
      pool.Submit([&, i] {
        EnvSession& e = *envs[i];
        e.error.clear();
        try {
          if (!configs[i].empty()) {
            e.Reset(configs[i], "");
          } else {
            e.Episode().Step(actions.row(static_cast<Eigen::Index>(i)).transpose());
          }
        } catch (const std::exception& ex) {
          e.error = ex.what();
        }
        latch.Done();
      });
    }
    while (!latch.WaitFor(1000)) {
    }
  }
  for (std::size_t i = 0; i < m; ++i) {
    if (!envs[i]->error.empty()) throw std::invalid_argument("env " + std::to_string(i) + ": " + envs[i]->error);
  }
  const int n_obs = envs.empty() ? 0 : envs[0]->episode->observation_size();
  Eigen::MatrixXd obs(m, n_obs);
  Eigen::VectorXd reward(m);
  std::vector<bool> terminated(m), truncated(m);
  py::list infos;
  for (std::size_t i = 0; i < m; ++i) {
    const ex::StepResult& r = envs[i]->episode->last();
    obs.row(static_cast<Eigen::Index>(i)) = r.observation.transpose();
    reward(static_cast<Eigen::Index>(i)) = configs[i].empty() ? r.reward : 0.0;
    terminated[i] = configs[i].empty() && r.terminated;
    truncated[i] = configs[i].empty() && r.truncated;
    infos.append(Info(r));
  }
  return py::make_tuple(obs, reward, terminated, truncated, infos);
}

}  // namespace

void BindEnv(py::module_& m) {
  py::class_<EnvSession, std::shared_ptr<EnvSession>>(m, "EnvSession")
      .def(py::init(&MakeSession), py::arg("experiment"), py::arg("mode"), py::arg("yaw"), py::arg("weights"),
           py::arg("force"), py::arg("command_line"))
      .def("reset",
           [](EnvSession& s, const std::string& config_text, const std::string& out) {
             {
               py::gil_scoped_release release;
               s.Reset(config_text, out);
             }
             return Result(s.episode->last());
           })
      .def("step",
           [](EnvSession& s, const Eigen::VectorXd& action) {
             {
               py::gil_scoped_release release;
               s.Episode().Step(action);
             }
             return Result(s.episode->last());
           })
      .def("close", [](EnvSession& s) { s.episode.reset(); })
      .def_property_readonly("observation_size", [](EnvSession& s) { return s.Episode().observation_size(); })
      .def_property_readonly("action_size", [](EnvSession& s) { return s.Episode().action_size(); })
      .def_property_readonly("num_quads", [](EnvSession& s) { return s.Episode().num_quads(); })
      .def_property_readonly("period_s", [](EnvSession& s) { return s.Episode().period_s(); })
      .def_property_readonly("t_final_s", [](EnvSession& s) { return s.Episode().t_final_s(); })
      .def_property_readonly("hover_force_N", [](EnvSession& s) { return s.Episode().hover_force_N(); });
  m.def("env_sample", &Sample, py::arg("experiment"), py::arg("sets"), py::arg("spec"), py::arg("run"));
  m.def("env_step_many", &StepMany, py::arg("envs"), py::arg("actions"), py::arg("configs"), py::arg("threads"));
}

}  // namespace slung::python
