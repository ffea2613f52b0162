#pragma once

#include <memory>

#include <CLI/CLI.hpp>

namespace slung::experiments::campaign {

/// `slung campaign run SPEC.toml --out DIR [...]`, `slung campaign status DIR`,
/// `slung campaign summarize DIR`: many seeded runs of one experiment (see
/// campaign_spec.h for the spec, campaign_layout.h for DIR, campaign_engines.h
/// for the engines).
class CampaignCommand {
 public:
  explicit CampaignCommand(CLI::App* app);
  ~CampaignCommand();
  bool selected() const;
  /// Runs the selected sub-subcommand; returns the process exit code (74
  /// when a campaign file cannot be written, 75 when runs stay pending).
  int Run() const;

 private:
  int RunUnguarded() const;
  struct Options;
  std::unique_ptr<Options> options_;
};

}  // namespace slung::experiments::campaign
