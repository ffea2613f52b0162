#include "view_command.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "campaign_data.h"
#include "exit_codes.h"
#include "hdf5_file.h"
#include "stop_signals.h"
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

// The temporary name of a page being written.
std::string PartialPage(const std::string& out) { return out + ".partial"; }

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

// The input must be a run file or a campaign directory: reading a FIFO or a
// device would block or never end.
int CheckInput(const std::string& input) {
  std::error_code ec;
  if (!fs::exists(input, ec)) {
    std::string hint;
    if (fs::exists(input + ".partial", ec)) {
      hint = "; '" + input + ".partial' exists (an incomplete run): view that";
    }
    std::cerr << "slung: '" << input << "' does not exist" << hint << "\n";
    return exit_code::kNoInput;
  }
  const fs::file_status status = fs::status(input, ec);
  if (!fs::is_regular_file(status) && !fs::is_directory(status)) {
    std::cerr << "slung: '" << input << "' is " << Hdf5File::NonRegularKind(fs::canonical(input, ec).string())
              << "; give a run file or a campaign directory\n";
    return exit_code::kNoInput;
  }
  return exit_code::kOk;
}

// The page and its .partial: only regular files are replaced (with --force),
// never through a symbolic link, as `slung run` does.
int CheckPaths(const ViewOptions& options, const std::string& out) {
  if (int code = CheckInput(options.input); code != exit_code::kOk) return code;
  if (options.max_frames < 2) {
    std::cerr << "slung: --max-frames must be at least 2, got " << options.max_frames << "\n";
    return exit_code::kUsage;
  }
  std::error_code ec;
  for (const std::string& p : {out, PartialPage(out)}) {
    if (const std::string kind = Hdf5File::NonRegularKind(p); !kind.empty()) {
      std::cerr << "slung: output '" << p << "' is " << kind
                << "; slung replaces only regular files: choose another -o\n";
      return exit_code::kCannotCreate;
    }
    if (!options.force && fs::exists(p, ec)) {
      std::cerr << "slung: output '" << p
                << "' already exists; pass --force to overwrite it or choose another -o\n";
      return exit_code::kCannotCreate;
    }
  }
  const fs::path parent = fs::path(out).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    std::cerr << "slung: output directory '" << parent.string()
              << "' does not exist; create it or choose another -o\n";
    return exit_code::kIoError;
  }
  return exit_code::kOk;
}

// Writes `text` to `fd`; returns 0 or the errno of the failure.
int WriteAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return n < 0 ? errno : ENOSPC;
    done += static_cast<std::size_t>(n);
  }
  return ::fsync(fd) == 0 ? 0 : errno;
}

// Writes the page as OUT.partial and renames it to OUT, so OUT is a whole
// page or absent. A stop signal before the rename removes the .partial.
int WritePage(const std::string& out, const std::string& text) {
  const std::string partial = PartialPage(out);
  ::unlink(partial.c_str());  // CheckPaths allowed a regular file (--force)
  const int fd = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0644);
  int error = fd < 0 ? errno : WriteAll(fd, text);
  if (fd >= 0 && ::close(fd) != 0 && error == 0) error = errno;
  if (error == 0 && StopSignals::requested()) {
    ::unlink(partial.c_str());
    std::cerr << "slung: stopped by a signal; no page written\n";
    return StopSignals::ExitCode();
  }
  if (const std::string kind = Hdf5File::NonRegularKind(out); error == 0 && !kind.empty()) {
    ::unlink(partial.c_str());
    std::cerr << "slung: output '" << out << "' became " << kind << " meanwhile; no page written\n";
    return exit_code::kCannotCreate;
  }
  if (error == 0 && ::rename(partial.c_str(), out.c_str()) != 0) error = errno;
  if (error != 0) {
    if (fd >= 0) ::unlink(partial.c_str());
    std::cerr << "slung: cannot write '" << (fd < 0 ? partial : out) << "': " << std::strerror(error) << " (errno "
              << error << "); no page written\n";
    return exit_code::kIoError;
  }
  return exit_code::kOk;
}

}  // namespace

void ViewCommand::Add(CLI::App* app) {
  ViewOptions* options = &options_;
  CLI::App* view = app->add_subcommand(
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
}

int RunView(const ViewOptions& options) {
  StopSignals::Install();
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
  if (StopSignals::requested()) {
    std::cerr << "slung: stopped by a signal; no page written\n";
    return StopSignals::ExitCode();
  }
  const std::string page = Page(HtmlEscape(options.input), json.text(), bundle);
  if (int code = WritePage(out, page); code != exit_code::kOk) return code;
  std::cerr << "slung: wrote " << out << " (" << (page.size() + 512) / 1024 << " KiB)\n";
  return exit_code::kOk;
}

}  // namespace slung::experiments
