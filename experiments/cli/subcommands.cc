#include "subcommands.h"

#include <iostream>
#include <utility>

#include <CLI/CLI.hpp>

#include "campaign_command.h"
#include "check_gains_command.h"
#include "config_builder.h"
#include "config_flags.h"
#include "exit_codes.h"
#include "experiment_registry.h"
#include "inspect_command.h"
#include "outer_loop_registry.h"
#include "view_command.h"

namespace slung::experiments {

namespace {

// `slung list`: the experiments, or the outer-loop types, with one line each.
class ListSubcommand : public Subcommand {
 public:
  std::string name() const override { return "list"; }
  void Add(CLI::App* app) override {
    app->add_subcommand("list", "List the experiments (--controllers: the outer-loop types)")
        ->add_flag("--controllers", controllers_, "List the outer-loop types that controller.type selects");
  }
  int Run() override {
    if (controllers_) {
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

 private:
  bool controllers_ = false;
};

// `slung config`: the effective configuration as TOML.
class ConfigSubcommand : public Subcommand {
 public:
  std::string name() const override { return "config"; }
  void Add(CLI::App* app) override {
    AddConfigOptions(app->add_subcommand("config", "Print an experiment's effective configuration as TOML"),
                     &options_);
  }
  int Run() override {
    const Experiment* experiment = nullptr;
    toml::table config;
    if (int code = BuildConfig(ExperimentRegistry::Global(), options_, &experiment, &config);
        code != exit_code::kOk) {
      return code;
    }
    std::cout << ConfigText(config, experiment->OptionalConfig());
    return exit_code::kOk;
  }

 private:
  ConfigOptions options_;
};

}  // namespace

std::vector<std::unique_ptr<Subcommand>> SlungSubcommands(const std::string& command_line,
                                                          campaign::RunMain run_main) {
  std::vector<std::unique_ptr<Subcommand>> table;
  table.push_back(std::make_unique<ListSubcommand>());
  table.push_back(std::make_unique<ConfigSubcommand>());
  table.push_back(MakeRunSubcommand(command_line));
  table.push_back(MakeCompareSubcommand(command_line));
  table.push_back(std::make_unique<InspectCommand>());
  table.push_back(std::make_unique<CheckGainsCommand>());
  table.push_back(std::make_unique<ViewCommand>());
  table.push_back(std::make_unique<campaign::CampaignCommand>(std::move(run_main)));
  return table;
}

}  // namespace slung::experiments
