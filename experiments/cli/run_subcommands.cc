// `slung run` and `slung compare`: an experiment's run into one file, and its
// runs on both plants with their deviations.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "config_flags.h"
#include "exit_codes.h"
#include "experiment_registry.h"
#include "hdf5_file.h"
#include "plant_comparison.h"
#include "run_command.h"
#include "stop_signals.h"
#include "subcommands.h"

namespace slung::experiments {

namespace {

// The config pipeline on the experiments of this program.
int Build(const ConfigOptions& options, const Experiment** experiment, toml::table* config) {
  return BuildConfig(ExperimentRegistry::Global(), options, experiment, config);
}

// `slung run`'s options on a validated configuration; messages on stderr.
int RunConfig(const Experiment* experiment, const toml::table& config, const std::string& out,
              bool force, bool timing, const std::string& command_line, double max_wall_s = 0.0) {
  RunRequest request;
  request.command_line = command_line;
  request.context.stop_flag = StopSignals::flag();
  request.context.stop_signal = StopSignals::signal();
  request.context.timing = timing;
  request.context.max_wall_s = max_wall_s;
  return RunToFile(*experiment, config, out, force, request).code;
}

int RunExperiment(const ConfigOptions& options, const std::string& out, bool force, bool timing,
                  const std::string& command_line, double max_wall_s) {
  StopSignals::Install();
  const Experiment* experiment = nullptr;
  toml::table config;
  if (int code = Build(options, &experiment, &config); code != exit_code::kOk) return code;
  if (int code = CheckOutput(out, force, std::cerr); code != exit_code::kOk) return code;
  return RunConfig(experiment, config, out, force, timing, command_line, max_wall_s);
}

struct CompareTolerances {
  double position_m = 0.0;  ///< 0 = not checked.
  double attitude_rad = 0.0;
  double cable_tip_m = 0.0;
  double tension_N = 0.0;
};

// Runs the experiment on the Simbody plant and on the Kane model (same
// configuration otherwise, so the same inputs for an open-loop experiment)
// and writes both trajectories and their deviations into `out`.
// Both runs use `accuracy`, so their integration errors stay below the plant deviation.
int Compare(const ConfigOptions& options, const std::string& out, bool force, bool timing,
            double accuracy, const CompareTolerances& tol, const std::string& command_line) {
  StopSignals::Install();
  const Experiment* experiment = nullptr;
  toml::table config;
  if (int code = Build(options, &experiment, &config); code != exit_code::kOk) return code;
  if (!config.contains("plant")) {
    std::cerr << "slung: experiment '" << experiment->name()
              << "' has no 'plant' key, so it cannot be compared across plants\n";
    return exit_code::kUsage;
  }
  for (const std::string& set : options.sets) {
    if (set.rfind("simulator.accuracy", 0) == 0) {
      std::cerr << "slung: compare sets simulator.accuracy itself; use --accuracy instead of --set "
                << set << "\n";
      return exit_code::kUsage;
    }
  }
  if (auto* sim = config["simulator"].as_table()) sim->insert_or_assign("accuracy", accuracy);
  if (int code = CheckOutput(out, force, std::cerr); code != exit_code::kOk) return code;
  const std::string labels[2] = {"simbody", "kane"};
  std::string runs[2];
  for (int i = 0; i < 2; ++i) {
    toml::table c = config;
    c.insert_or_assign("plant", labels[i]);
    std::vector<std::string> problems = experiment->Validate(c);
    if (!problems.empty()) {
      for (const auto& p : problems) std::cerr << "slung: config error (plant = " << labels[i] << "): " << p << "\n";
      return exit_code::kDataError;
    }
    runs[i] = out + "." + labels[i] + ".run.h5";
    std::cerr << "slung: running " << experiment->name() << " on plant = " << labels[i] << "\n";
    const int code = RunConfig(experiment, c, runs[i], /*force=*/true, timing, command_line);
    if (code != exit_code::kOk) {
      std::cerr << "slung: the " << labels[i] << " run did not finish; its file is kept: " << runs[i] << "\n";
      return code;
    }
  }
  PlantDeviation deviation;
  try {
    Hdf5File file(out, force);
    WriteRunHeader(file, *experiment, config, command_line);
    deviation = WritePlantComparison(runs[0], labels[0], runs[1], labels[1], &file);
    file.Close("ok");
  } catch (const std::exception& e) {
    std::cerr << "slung: cannot write '" << out << "': " << e.what() << "\n";
    return exit_code::kIoError;
  }
  for (const auto& r : runs) std::filesystem::remove(r);
  deviation.Print(std::cout);
  std::cerr << "slung: wrote " << out << "\n";
  bool exceeded = false;
  auto check = [&](const char* name, double value, double limit) {
    if (limit > 0.0 && !(value <= limit)) {
      std::cerr << "slung: " << name << " = " << value << " exceeds the tolerance " << limit << "\n";
      exceeded = true;
    }
  };
  check("max_position_deviation_m", deviation.max_position_deviation_m, tol.position_m);
  check("max_attitude_deviation_rad", deviation.max_attitude_deviation_rad, tol.attitude_rad);
  check("max_cable_tip_deviation_m", deviation.max_cable_tip_deviation_m, tol.cable_tip_m);
  check("max_tension_deviation_N", deviation.max_tension_deviation_N, tol.tension_N);
  return exceeded ? exit_code::kToleranceExceeded : exit_code::kOk;
}

class RunSubcommand : public Subcommand {
 public:
  explicit RunSubcommand(std::string command_line) : command_line_(std::move(command_line)) {}
  std::string name() const override { return "run"; }

  void Add(CLI::App* app) override {
    CLI::App* run = app->add_subcommand("run", "Run an experiment into an HDF5 file");
    AddConfigOptions(run, &config_);
    run->add_option("--out,-o", out_,
                    "Output HDF5 file; written as OUT.partial and renamed when the run ends")
        ->required()
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    run->add_flag("--force", force_, "Overwrite an existing output");
    run->add_flag("--timing", timing_, "Print simulator statistics as key: value lines");
    run->add_option("--max-wall-s", max_wall_s_,
                    "Stop after this much wall time, s: status 'failed: WALL_LIMIT', exit 3")
        ->check([](const std::string& text) -> std::string {
          char* end = nullptr;
          const double s = std::strtod(text.c_str(), &end);  // CLI::Range lets nan through
          if (end != text.c_str() && *end == '\0' && s >= 1e-3 && s <= 1e9) return "";
          return "--max-wall-s " + text.substr(0, 40) + ": give a wall time in seconds from 0.001 to 1e9";
        });
  }

  int Run() override { return RunExperiment(config_, out_, force_, timing_, command_line_, max_wall_s_); }

 private:
  std::string command_line_;
  ConfigOptions config_;
  std::string out_;
  bool force_ = false;
  bool timing_ = false;
  double max_wall_s_ = 0.0;
};

// The check of the --tol-* options.
std::string CheckFinitePositive(const std::string& text) {
  try {
    const double v = std::stod(text);
    if (std::isfinite(v) && v > 0.0) return "";
  } catch (const std::exception&) {
  }
  return "must be a finite number > 0, got '" + text + "'";
}

class CompareSubcommand : public Subcommand {
 public:
  explicit CompareSubcommand(std::string command_line) : command_line_(std::move(command_line)) {}
  std::string name() const override { return "compare"; }

  void Add(CLI::App* app) override {
    CLI::App* compare = app->add_subcommand(
        "compare", "Run an experiment on the Simbody plant and the Kane model; write both and their deviations");
    AddConfigOptions(compare, &config_);
    compare->add_option("--out,-o", out_, "Output HDF5 file (/simbody, /kane, /deviation)")->required();
    compare->add_flag("--force", force_, "Overwrite an existing output");
    compare->add_flag("--timing", timing_, "Print simulator statistics of each run");
    compare->add_option("--accuracy", accuracy_,
                        "simulator.accuracy of both runs (default 1e-9: each run's own integration "
                        "error stays below the plant deviation; overrides --config)")
        ->check(CLI::PositiveNumber);
    CompareTolerances& tol = tolerances_;
    compare->add_option("--tol-position", tol.position_m, "Fail (exit 1) above this payload position deviation, m")
        ->check(CheckFinitePositive);
    compare->add_option("--tol-attitude", tol.attitude_rad, "Fail (exit 1) above this payload attitude deviation, rad")
        ->check(CheckFinitePositive);
    compare->add_option("--tol-cable-tip", tol.cable_tip_m, "Fail (exit 1) above this cable tip deviation, m")
        ->check(CheckFinitePositive);
    compare->add_option("--tol-tension", tol.tension_N, "Fail (exit 1) above this tension deviation, N")
        ->check(CheckFinitePositive);
  }

  int Run() override {
    return Compare(config_, out_, force_, timing_, accuracy_, tolerances_, command_line_);
  }

 private:
  std::string command_line_;
  ConfigOptions config_;
  std::string out_;
  bool force_ = false;
  bool timing_ = false;
  double accuracy_ = 1e-9;
  CompareTolerances tolerances_;
};

}  // namespace

std::unique_ptr<Subcommand> MakeRunSubcommand(const std::string& command_line) {
  return std::make_unique<RunSubcommand>(command_line);
}

std::unique_ptr<Subcommand> MakeCompareSubcommand(const std::string& command_line) {
  return std::make_unique<CompareSubcommand>(command_line);
}

}  // namespace slung::experiments
