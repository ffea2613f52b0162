#pragma once

#include <memory>
#include <string>
#include <vector>

#include "campaign_worker.h"
#include "subcommand.h"

namespace slung::experiments {

/// The table of `slung`'s subcommands, in the order of `slung --help`: list,
/// config, run, compare, inspect, check-gains, view, campaign.
/// `command_line` (the shell-quoted argv) is recorded in the files that run
/// and compare write; `run_main` is `slung` in process, which the campaign's
/// local workers call for each run.
std::vector<std::unique_ptr<Subcommand>> SlungSubcommands(const std::string& command_line,
                                                          campaign::RunMain run_main);

/// `slung run` and `slung compare` (run_subcommands.cc).
std::unique_ptr<Subcommand> MakeRunSubcommand(const std::string& command_line);
std::unique_ptr<Subcommand> MakeCompareSubcommand(const std::string& command_line);

}  // namespace slung::experiments
