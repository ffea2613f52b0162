#include "slung_main.h"

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "exit_codes.h"
#include "experiment_registry.h"
#include "slung/version.h"
#include "subcommands.h"
#include "text_format.h"

namespace slung::experiments {

namespace {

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

// `slung` in process, for the campaign's local workers: their programs'
// experiments are registered already.
int RunMain(int argc, char** argv) { return SlungMain(argc, argv); }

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
  const std::vector<std::unique_ptr<Subcommand>> table = SlungSubcommands(command_line, RunMain);
  for (const auto& subcommand : table) subcommand->Add(&app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? exit_code::kOk : exit_code::kUsage;
  }
  for (const auto& subcommand : table) {
    if (app.got_subcommand(subcommand->name())) return subcommand->Run();
  }
  return exit_code::kUsage;  // require_subcommand(1) leaves no other case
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
