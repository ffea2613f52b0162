#pragma once

#include <memory>
#include <string>

#include "campaign_worker.h"
#include "subcommand.h"

namespace slung::experiments::campaign {

/// `slung campaign run SPEC.toml --out DIR [...]`, `slung campaign status DIR`,
/// `slung campaign summarize DIR`: many seeded runs of one experiment (see
/// campaign_spec.h for the spec, campaign_layout.h for DIR, campaign_engines.h
/// for the engines).
class CampaignCommand : public Subcommand {
 public:
  /// `run_main` is the program's `slung` in process: the local engine's
  /// workers hand it each run's `slung run` argv.
  explicit CampaignCommand(RunMain run_main);
  ~CampaignCommand() override;
  std::string name() const override { return "campaign"; }
  void Add(CLI::App* app) override;
  /// Runs the selected sub-subcommand; returns the process exit code (74
  /// when a campaign file cannot be written, 75 when runs stay pending).
  int Run() override;

 private:
  int RunUnguarded() const;
  struct Options;
  std::unique_ptr<Options> options_;
  RunMain run_main_;
};

}  // namespace slung::experiments::campaign
