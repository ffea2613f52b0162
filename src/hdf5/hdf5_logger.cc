#include "hdf5_logger.h"

#include <cmath>
#include <set>
#include <stdexcept>
#include "text_format.h"

namespace slung {

namespace {

void CheckName(const std::string& name, const std::string& what) {
  if (name.empty() || name.find('/') != std::string::npos) {
    throw std::invalid_argument("Hdf5Logger: " + what + " name '" + name +
                                "' is invalid; use a non-empty name without '/'");
  }
}

}  // namespace

Hdf5Logger::Hdf5Logger(std::shared_ptr<RecordSink> file, std::vector<Hdf5LogGroup> groups,
                       std::string name)
    : LeafSystem(std::move(name)), file_(std::move(file)), groups_(std::move(groups)) {
  if (!file_) throw std::invalid_argument("Hdf5Logger: file is null; pass an open Hdf5File or MemoryRecord");
  // Validate everything before creating datasets, so a rejected logger leaves the file unchanged.
  std::set<std::string> group_names;
  for (const Hdf5LogGroup& group : groups_) {
    CheckName(group.name, "group");
    if (!group_names.insert(group.name).second) {
      throw std::invalid_argument("Hdf5Logger: group '" + group.name +
                                  "' is listed twice; merge its signals into one group");
    }
    if (!std::isfinite(group.period_s) || group.period_s <= 0.0) {
      throw std::invalid_argument("Hdf5Logger: group '" + group.name + "' period_s = " +
                                  FormatNumber(group.period_s) +
                                  " is invalid; use a finite period > 0");
    }
    std::set<std::string> signal_names;
    for (const Hdf5LoggedSignal& signal : group.signals) {
      CheckName(signal.name, "signal");
      if (signal.name == "t") {
        throw std::invalid_argument("Hdf5Logger: group '" + group.name +
                                    "' has a signal named 't', which is reserved for time; "
                                    "rename the signal");
      }
      if (!signal_names.insert(signal.name).second) {
        throw std::invalid_argument("Hdf5Logger: signal '" + signal.name +
                                    "' appears twice in group '" + group.name +
                                    "'; give each signal a unique name");
      }
    }
  }
  for (size_t g = 0; g < groups_.size(); ++g) {
    const Hdf5LogGroup& group = groups_[g];
    const std::string prefix = "/" + group.name;
    GroupSeries series;
    series.time = &file_->CreateTimeSeries(
        prefix + "/t",
        SignalInfo{{}, "s", "", "simulation time of each row of the datasets in " + prefix},
        prefix + "/t");
    for (const Hdf5LoggedSignal& signal : group.signals) {
      series.signals.push_back(
          &file_->CreateTimeSeries(prefix + "/" + signal.name, signal.info, prefix + "/t"));
      series.input_ports.push_back(
          DeclareInputPort(group.name + "/" + signal.name, signal.info).index());
    }
    series_.push_back(std::move(series));
    DeclarePeriodicPublish(
        group.period_s, 0.0, [this, g](const Context& context) { Publish(context, static_cast<int>(g)); },
        "log " + prefix);
  }
}

const InputPort& Hdf5Logger::GetLoggedInputPort(const std::string& group,
                                                const std::string& signal) const {
  return GetInputPort(group + "/" + signal);
}

void Hdf5Logger::Publish(const Context& context, int group) const {
  const GroupSeries& series = series_[group];
  series.time->Append(context.get_time());
  for (size_t k = 0; k < series.signals.size(); ++k) {
    series.signals[k]->Append(EvalInput(context, series.input_ports[k]).data());
  }
  file_->MaybeFlush();
}

}  // namespace slung
