#pragma once

#include <string>

#include "subcommand.h"

namespace slung::experiments {

/// `slung inspect FILE`: describes an HDF5 file (also a .partial one) on
/// stdout. Returns 66 for a missing file (naming its .partial when that
/// exists), 74 for an unreadable one, else 0.
int RunInspect(const std::string& path);

/// `slung inspect FILE`: RunInspect.
class InspectCommand : public Subcommand {
 public:
  std::string name() const override { return "inspect"; }
  void Add(CLI::App* app) override;
  int Run() override { return RunInspect(path_); }

 private:
  std::string path_;
};

}  // namespace slung::experiments
