#include "run_command.h"

#include <cstdint>
#include <filesystem>

#include "config_builder.h"
#include "exit_codes.h"
#include "hdf5_file.h"
#include "slung/version.h"
#include "text_format.h"

namespace slung::experiments {

namespace {

// 128 + the stop signal when a stop was requested before anything ran, else 0.
int StoppedBeforeStart(const RunContext::Options& options) {
  if (options.stop_flag == nullptr || !options.stop_flag->load()) return 0;
  const int signal = options.stop_signal != nullptr ? options.stop_signal->load() : 0;
  return signal > 0 ? 128 + signal : exit_code::kSigInt;
}

}  // namespace

int CheckOutput(const std::string& out, bool force, std::ostream& messages) {
  std::error_code ec;
  const std::string partial = Hdf5File::PartialPathFor(out);
  for (const std::string& p : {out, partial}) {
    if (const std::string kind = Hdf5File::NonRegularKind(p); !kind.empty()) {
      messages << "slung: output '" << p << "' is " << kind
               << "; slung replaces only regular files: choose another --out\n";
      return exit_code::kCannotCreate;
    }
    if (!force && std::filesystem::exists(p, ec)) {
      messages << "slung: output '" << p
               << "' already exists; pass --force to overwrite it or choose another --out\n";
      return exit_code::kCannotCreate;
    }
  }
  const std::filesystem::path parent = std::filesystem::path(out).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec)) {
    messages << "slung: output directory '" << parent.string()
             << "' does not exist; create it or choose another --out\n";
    return exit_code::kIoError;
  }
  return exit_code::kOk;
}

void WriteRunHeader(RecordSink& file, const Experiment& experiment, const toml::table& config,
                    const std::string& command_line) {
  file.SetAttribute("command_line", command_line);
  file.SetAttribute("experiment", experiment.name());
  if (const auto seed = config["seed"].value<std::int64_t>()) file.SetAttribute("seed", *seed);
  file.WriteText("/config", ToTomlText(config));
}

RunOutcome RunToFile(const Experiment& experiment, const toml::table& config, const std::string& out,
                     bool force, const RunRequest& request) {
  std::ostream& messages = *request.messages;
  if (const int code = StoppedBeforeStart(request.context)) return {code, ""};  // before any file
  std::shared_ptr<Hdf5File> file;
  try {
    file = std::make_shared<Hdf5File>(out, force);
    WriteRunHeader(*file, experiment, config, request.command_line);
    file->Flush();
  } catch (const Hdf5FileBusy& e) {
    messages << "slung: " << e.what() << "\n";
    return {exit_code::kCannotCreate, ""};
  } catch (const std::exception& e) {
    messages << "slung: cannot write '" << out << "': " << e.what() << "\n";
    if (file && !file->write_error().empty()) {
      try {
        file->Close("");  // keeps the skeleton readable with status "failed: I/O error: …"
      } catch (const std::exception& c) {
        messages << "slung: " << c.what() << "\n";
      }
    }
    return {exit_code::kIoError, ""};
  }
  RunContext context(file, request.context);
  int code = context.RunGuarded([&] { return experiment.Run(config, context); });
  try {
    file->Close(context.status());
  } catch (const std::exception& e) {
    messages << "slung: " << context.status() << "\n";
    messages << "slung: cannot finish '" << out << "': " << e.what() << "\n";
    const bool kept = code == exit_code::kOk || code == exit_code::kNumericalFailure;
    return {kept ? exit_code::kIoError : code, context.status()};
  }
  if (code != exit_code::kOk) messages << "slung: " << context.status() << "\n";
  messages << "slung: wrote " << out << " (status: " << context.status() << ")\n";
  return {code, context.status()};
}

RunOutcome RunToMemory(const Experiment& experiment, const toml::table& config, MemoryRecord* record,
                       const RunRequest& request) {
  if (const int code = StoppedBeforeStart(request.context)) return {code, ""};
  // Shared with the caller, who keeps the record: the context must not free it.
  std::shared_ptr<RecordSink> sink(std::shared_ptr<void>(), record);
  record->SetAttribute("slung_version", SLUNG_VERSION_STRING);
  WriteRunHeader(*record, experiment, config, request.command_line);
  RunContext context(sink, request.context);
  const int code = context.RunGuarded([&] { return experiment.Run(config, context); });
  record->SetAttribute("status", context.status());
  return {code, context.status()};
}

}  // namespace slung::experiments
