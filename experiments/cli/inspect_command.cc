#include "inspect_command.h"

#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "exit_codes.h"
#include "hdf5_file.h"
#include "hdf5_inspector.h"

namespace slung::experiments {

void InspectCommand::Add(CLI::App* app) {
  app->add_subcommand("inspect", "Describe an HDF5 file (also an incomplete .partial one)")
      ->add_option("file", path_, "HDF5 file")
      ->required();
}

int RunInspect(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    std::string hint;
    if (const std::string partial = Hdf5File::PartialPathFor(path); std::filesystem::exists(partial, ec)) {
      hint = "; '" + partial + "' exists (an incomplete run): inspect that";
    }
    std::cerr << "slung: file '" << path << "' does not exist" << hint << "\n";
    return exit_code::kNoInput;
  }
  // stat, not lstat: a link names its target. A FIFO or a device would block the reader.
  if (const std::filesystem::file_status st = std::filesystem::status(path, ec);
      !std::filesystem::is_regular_file(st)) {
    std::cerr << "slung: '" << path << "' is "
              << Hdf5File::NonRegularKind(std::filesystem::canonical(path, ec).string())
              << "; give an HDF5 file\n";
    return exit_code::kNoInput;
  }
  try {
    Hdf5Inspector inspector(path);
    inspector.Print(std::cout);
  } catch (const std::exception& e) {
    std::cerr << "slung: cannot read '" << path << "': " << e.what() << "\n";
    return exit_code::kIoError;
  }
  return exit_code::kOk;
}

}  // namespace slung::experiments
