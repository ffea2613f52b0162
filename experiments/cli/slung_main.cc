#include "slung_main.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "check_gains_command.h"
#include "campaign/campaign_command.h"
#include "config_builder.h"
#include "config_options.h"
#include "exit_codes.h"
#include "experiment_registry.h"
#include "hdf5_error.h"
#include "hdf5_file.h"
#include "inspect_command.h"
#include "outer_loop_registry.h"
#include "plant_comparison.h"
#include "run_command.h"
#include "run_context.h"
#include "view_command.h"
#include "slung/version.h"
#include "stop_signals.h"

#include "text_format.h"

namespace slung::experiments {

namespace {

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
  if (int code = BuildConfig(options, &experiment, &config); code != exit_code::kOk) return code;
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
  if (int code = BuildConfig(options, &experiment, &config); code != exit_code::kOk) return code;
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

struct RunOptions {
  ConfigOptions config;
  std::string out;
  bool force = false;
  bool timing = false;
  double max_wall_s = 0.0;
};

CLI::App* AddRunCommand(CLI::App& app, RunOptions* o) {
  CLI::App* run = app.add_subcommand("run", "Run an experiment into an HDF5 file");
  AddConfigOptions(run, &o->config);
  run->add_option("--out,-o", o->out,
                  "Output HDF5 file; written as OUT.partial and renamed when the run ends")
      ->required()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  run->add_flag("--force", o->force, "Overwrite an existing output");
  run->add_flag("--timing", o->timing, "Print simulator statistics as key: value lines");
  run->add_option("--max-wall-s", o->max_wall_s,
                  "Stop after this much wall time, s: status 'failed: WALL_LIMIT', exit 3")
      ->check([](const std::string& text) -> std::string {
        char* end = nullptr;
        const double s = std::strtod(text.c_str(), &end);  // CLI::Range lets nan through
        if (end != text.c_str() && *end == '\0' && s >= 1e-3 && s <= 1e9) return "";
        return "--max-wall-s " + text.substr(0, 40) + ": give a wall time in seconds from 0.001 to 1e9";
      });
  return run;
}

struct CompareOptions {
  ConfigOptions config;
  std::string out;
  bool force = false;
  bool timing = false;
  double accuracy = 1e-9;
  CompareTolerances tolerances;
};

CLI::App* AddCompareCommand(CLI::App& app, CompareOptions* o) {
  CLI::App* compare = app.add_subcommand(
      "compare", "Run an experiment on the Simbody plant and the Kane model; write both and their deviations");
  AddConfigOptions(compare, &o->config);
  compare->add_option("--out,-o", o->out, "Output HDF5 file (/simbody, /kane, /deviation)")->required();
  compare->add_flag("--force", o->force, "Overwrite an existing output");
  compare->add_flag("--timing", o->timing, "Print simulator statistics of each run");
  compare->add_option("--accuracy", o->accuracy,
                      "simulator.accuracy of both runs (default 1e-9: each run's own integration "
                      "error stays below the plant deviation; overrides --config)")
      ->check(CLI::PositiveNumber);
  auto finite_positive = [](const std::string& text) -> std::string {
    try {
      const double v = std::stod(text);
      if (std::isfinite(v) && v > 0.0) return "";
    } catch (const std::exception&) {
    }
    return "must be a finite number > 0, got '" + text + "'";
  };
  CompareTolerances& tolerances = o->tolerances;
  compare->add_option("--tol-position", tolerances.position_m, "Fail (exit 1) above this payload position deviation, m")
      ->check(finite_positive);
  compare->add_option("--tol-attitude", tolerances.attitude_rad, "Fail (exit 1) above this payload attitude deviation, rad")
      ->check(finite_positive);
  compare->add_option("--tol-cable-tip", tolerances.cable_tip_m, "Fail (exit 1) above this cable tip deviation, m")
      ->check(finite_positive);
  compare->add_option("--tol-tension", tolerances.tension_N, "Fail (exit 1) above this tension deviation, N")
      ->check(finite_positive);
  return compare;
}

// `slung list`: the experiments, or the outer-loop types, with one line each.
int RunList(bool controllers) {
  if (controllers) {
    for (const auto& type : OuterLoopRegistry::Global().List()) {
      std::cout << type->name << "  " << type->description << "\n";
    }
  } else {
    for (const Experiment* e : ExperimentRegistry::Global().List()) {
      std::cout << e->name() << "  " << e->description() << "\n";
    }
  }
  return exit_code::kOk;
}

// Registers the program's own experiments; false, with the message on
// stderr, when a name is taken.
bool RegisterExperiments(std::vector<std::unique_ptr<Experiment>> experiments) {
  try {
    for (auto& e : experiments) ExperimentRegistry::Global().Register(std::move(e));
  } catch (const std::logic_error& e) {
    std::cerr << "slung: " << e.what() << "\n";
    return false;
  }
  return true;
}

}  // namespace

// SlungMain without its last-resort handler.
int SlungMainUnguarded(int argc, char** argv, std::vector<std::unique_ptr<Experiment>> extra_experiments) {
  if (!RegisterExperiments(std::move(extra_experiments))) return exit_code::kSoftware;
  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + ShellQuote(argv[i]);

  CLI::App app{"slung: cooperative slung-load transport simulations"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "slung " SLUNG_VERSION_STRING);
  app.footer(exit_code::Footer());

  bool list_controllers = false;
  app.add_subcommand("list", "List the experiments (--controllers: the outer-loop types)")
      ->add_flag("--controllers", list_controllers, "List the outer-loop types that controller.type selects");

  ConfigOptions config_options;
  CLI::App* config_command =
      app.add_subcommand("config", "Print an experiment's effective configuration as TOML");
  AddConfigOptions(config_command, &config_options);

  RunOptions run_options;
  CLI::App* run = AddRunCommand(app, &run_options);

  CompareOptions compare_options;
  CLI::App* compare = AddCompareCommand(app, &compare_options);

  std::string inspect_path;
  CLI::App* inspect =
      app.add_subcommand("inspect", "Describe an HDF5 file (also an incomplete .partial one)");
  inspect->add_option("file", inspect_path, "HDF5 file")->required();

  CheckGainsOptions check_gains_options;
  CLI::App* check_gains = AddCheckGainsCommand(app, &check_gains_options);
  ViewOptions view_options;
  CLI::App* view = AddViewCommand(app, &view_options);
  const campaign::CampaignCommand campaign_command(&app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? exit_code::kOk : exit_code::kUsage;
  }

  if (app.got_subcommand("list")) return RunList(list_controllers);
  if (app.got_subcommand(config_command)) {
    const Experiment* experiment = nullptr;
    toml::table config;
    if (int code = BuildConfig(config_options, &experiment, &config); code != exit_code::kOk) {
      return code;
    }
    std::cout << ConfigText(config, experiment->OptionalConfig());
    return exit_code::kOk;
  }
  if (app.got_subcommand(check_gains)) return RunCheckGains(check_gains_options, std::cout, std::cerr);
  if (campaign_command.selected()) return campaign_command.Run();
  if (app.got_subcommand(run)) {
    const RunOptions& o = run_options;
    return RunExperiment(o.config, o.out, o.force, o.timing, command_line, o.max_wall_s);
  }
  if (app.got_subcommand(compare)) {
    const CompareOptions& o = compare_options;
    return Compare(o.config, o.out, o.force, o.timing, o.accuracy, o.tolerances, command_line);
  }
  if (app.got_subcommand(view)) return RunView(view_options);
  return RunInspect(inspect_path);
}

int SlungMain(int argc, char** argv, std::vector<std::unique_ptr<Experiment>> extra_experiments) {
  // No command ends in an uncaught exception (abort, exit 134): what a
  // command did not handle is reported with its message.
  try {
    return SlungMainUnguarded(argc, argv, std::move(extra_experiments));
  } catch (const std::bad_alloc&) {
    std::cerr << "slung: out of memory\n";
    return exit_code::kOutOfMemory;
  } catch (const std::exception& e) {
    std::cerr << "slung: internal error: " << e.what() << " (please report it)\n";
    return exit_code::kSoftware;
  }
}

}  // namespace slung::experiments
