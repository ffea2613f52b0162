#pragma once

#include <string>

#include "subcommand.h"

namespace slung::experiments {

/// Options of `slung view`.
struct ViewOptions {
  std::string input;     ///< a run file (also .partial or a compare file) or a campaign DIR.
  std::string out;       ///< the page; default RUN.html beside the run, DIR/view.html.
  bool force = false;    ///< overwrite an existing page.
  int max_frames = 5000; ///< frame budget of the replay (per track).
  std::string color_by = "run";  ///< campaign: the summary.csv column that colours the paths.
};

/// `slung view`: writes one self-contained HTML page (the three.js bundle and
/// the decimated data embedded; no network, no server) that replays a run in
/// 3-D or overlays a campaign's payload paths. The page is written as
/// OUT.partial and renamed, so OUT is a whole page or absent; a stop signal
/// (SIGINT, SIGTERM, SIGHUP) before the rename removes the .partial.
/// Returns the exit code: 0, 64 (bad --color-by), 65 (not a Slung run or
/// campaign), 66 (input missing, or not a regular file or directory), 70 (the
/// bundle was not built), 73 (output or its .partial exists without --force,
/// or is not a regular file: a link, FIFO, device, directory), 74 (I/O),
/// 128 + signal (stopped; no page).
int RunView(const ViewOptions& options);

/// `slung view INPUT [--out OUT] [--force] [--max-frames N] [--color-by COLUMN]`: RunView.
class ViewCommand : public Subcommand {
 public:
  std::string name() const override { return "view"; }
  void Add(CLI::App* app) override;
  int Run() override { return RunView(options_); }

 private:
  ViewOptions options_;
};

}  // namespace slung::experiments
