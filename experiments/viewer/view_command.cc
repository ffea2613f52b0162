#include "view_command.h"

#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "campaign_data.h"
#include "exit_codes.h"
#include "view_data.h"

namespace slung::experiments {

namespace {

namespace fs = std::filesystem;

// The bundle: $SLUNG_VIEWER_BUNDLE, else ../share/slung/viewer.js beside the
// executable (build/bin/slung -> build/share/slung/viewer.js).
fs::path BundlePath() {
  if (const char* env = std::getenv("SLUNG_VIEWER_BUNDLE"); env != nullptr && *env != '\0') {
    return env;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return exe.parent_path().parent_path() / "share" / "slung" / "viewer.js";
}

std::string DefaultOutput(const std::string& input, bool campaign) {
  if (campaign) return (fs::path(input) / "view.html").string();
  std::string stem = input;
  for (const std::string suffix : {".partial", ".h5"}) {
    if (stem.size() > suffix.size() && stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0) {
      stem.resize(stem.size() - suffix.size());
    }
  }
  return stem + ".html";
}

// '</script' inside the bundle's string literals would end the element early.
std::string EscapeScript(std::string text) {
  for (std::size_t at = 0; (at = text.find("</", at)) != std::string::npos; at += 3) {
    text.replace(at, 2, "<\\/");
  }
  return text;
}

std::string Page(const std::string& title, const std::string& json, const std::string& bundle) {
  std::ostringstream page;
  page << "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       << "<title>slung view</title>\n</head>\n<body>\n"
       << "<noscript>This replay of " << title << " needs JavaScript and WebGL.</noscript>\n"
       << "<script type=\"application/json\" id=\"slung-data\">" << json << "</script>\n"
       << "<script>" << EscapeScript(bundle) << "</script>\n</body>\n</html>\n";
  return page.str();
}

std::string HtmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

int CheckPaths(const ViewOptions& options, const std::string& out) {
  std::error_code ec;
  if (!fs::exists(options.input, ec)) {
    std::string hint;
    if (fs::exists(options.input + ".partial", ec)) {
      hint = "; '" + options.input + ".partial' exists (an incomplete run): view that";
    }
    std::cerr << "slung: '" << options.input << "' does not exist" << hint << "\n";
    return exit_code::kNoInput;
  }
  if (options.max_frames < 2) {
    std::cerr << "slung: --max-frames must be at least 2, got " << options.max_frames << "\n";
    return exit_code::kUsage;
  }
  if (!options.force && fs::exists(out, ec)) {
    std::cerr << "slung: output '" << out
              << "' already exists; pass --force to overwrite it or choose another -o\n";
    return exit_code::kCannotCreate;
  }
  const fs::path parent = fs::path(out).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    std::cerr << "slung: output directory '" << parent.string()
              << "' does not exist; create it or choose another -o\n";
    return exit_code::kIoError;
  }
  return exit_code::kOk;
}

}  // namespace

CLI::App* AddViewCommand(CLI::App& app, ViewOptions* options) {
  CLI::App* view = app.add_subcommand(
      "view", "Write a self-contained HTML page replaying a run in 3-D (or a campaign's paths)");
  view->add_option("input", options->input,
                   "Run file (slung run/compare output, also .partial) or campaign directory")
      ->required();
  view->add_option("--out,-o", options->out,
                   "Output HTML page (default: RUN.html beside the run, DIR/view.html)");
  view->add_flag("--force", options->force, "Overwrite an existing page");
  view->add_option("--max-frames", options->max_frames,
                   "Frame budget: longer runs are decimated to this many frames")
      ->capture_default_str();
  view->add_option("--color-by", options->color_by,
                   "Campaign: the summary.csv column (a metric or varied key) colouring the paths")
      ->capture_default_str();
  return view;
}

int RunView(const ViewOptions& options) {
  std::error_code ec;
  const bool campaign = fs::is_directory(options.input, ec);
  const std::string out = options.out.empty() ? DefaultOutput(options.input, campaign) : options.out;
  if (int code = CheckPaths(options, out); code != exit_code::kOk) return code;
  const fs::path bundle_path = BundlePath();
  std::ifstream bundle_in(bundle_path, std::ios::binary);
  if (!bundle_in) {
    std::cerr << "slung: the viewer bundle '" << bundle_path.string()
              << "' is missing; build the target slung_viewer_bundle (needs npm) or set "
                 "SLUNG_VIEWER_BUNDLE\n";
    return exit_code::kSoftware;
  }
  const std::string bundle((std::istreambuf_iterator<char>(bundle_in)), std::istreambuf_iterator<char>());
  JsonWriter json;
  try {
    if (campaign) {
      std::vector<std::string> skipped;
      WriteCampaignData(options.input, options.color_by, static_cast<std::size_t>(options.max_frames),
                        &json, &skipped);
      if (!skipped.empty()) {
        std::cerr << "slung: " << skipped.size() << " run(s) of the summary have no run file yet; "
                  << "first: " << skipped.front() << "\n";
      }
    } else {
      WriteRunData(options.input, static_cast<std::size_t>(options.max_frames), &json);
    }
  } catch (const ViewUsageError& e) {
    std::cerr << "slung: " << e.what() << "\n";
    return exit_code::kUsage;
  } catch (const ViewInputError& e) {
    std::cerr << "slung: " << e.what() << "\n";
    return exit_code::kDataError;
  } catch (const std::exception& e) {
    std::cerr << "slung: cannot read '" << options.input << "': " << e.what() << "\n";
    return exit_code::kIoError;
  }
  std::ofstream page(out, std::ios::binary | std::ios::trunc);
  page << Page(HtmlEscape(options.input), json.text(), bundle);
  page.close();
  if (!page) {
    std::cerr << "slung: cannot write '" << out << "'\n";
    return exit_code::kIoError;
  }
  std::cerr << "slung: wrote " << out << " (" << (fs::file_size(out, ec) + 512) / 1024 << " KiB)\n";
  return exit_code::kOk;
}

}  // namespace slung::experiments
