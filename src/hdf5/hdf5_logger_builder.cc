#include "hdf5_logger_builder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include "text_format.h"

namespace slung {

Hdf5LoggerBuilder::Hdf5LoggerBuilder(std::shared_ptr<RecordSink> file) : file_(std::move(file)) {
  if (!file_) throw std::invalid_argument("Hdf5LoggerBuilder: file is null; pass an open Hdf5File or MemoryRecord");
}

bool Hdf5LoggerBuilder::Selection::Keeps(const std::string& group, const std::string& signal) const {
  for (const std::string& entry : keep) {
    if (entry == "*" || entry == group || entry == group + "/" + signal) return true;
  }
  return false;
}

double Hdf5LoggerBuilder::Selection::Period(double own_period_s) const {
  // k = max(1, ceil(period_s / own)): k = 1 (the own period) for every
  // period_s <= own, 0 included. A relative margin so that 0.1 / 0.01 counts
  // as 10, not 11.
  return own_period_s * std::max(1.0, std::ceil(period_s / own_period_s - 1e-9));
}

void Hdf5LoggerBuilder::Log(const OutputPort& port, double own_period_s, const std::string& group,
                            const std::string& signal) {
  const std::string g = group.empty() ? port.system().name() : group;
  const std::string s = signal.empty() ? port.name() : signal;
  if (!selection_.Keeps(g, s)) return;
  const double period_s = selection_.Period(own_period_s);
  Hdf5LogGroup* target = nullptr;
  for (auto& existing : groups_) {
    if (existing.name == g) target = &existing;
  }
  if (target == nullptr) {
    groups_.push_back(Hdf5LogGroup{g, period_s, {}});
    target = &groups_.back();
  } else if (target->period_s != period_s) {
    throw std::invalid_argument("Hdf5LoggerBuilder: group '" + g + "' is logged every " +
                                FormatNumber(target->period_s) + " s; cannot also log '" + s +
                                "' every " + FormatNumber(period_s) +
                                " s there; use another group name");
  }
  for (const auto& existing : target->signals) {
    if (existing.name == s) {
      throw std::invalid_argument("Hdf5LoggerBuilder: '/" + g + "/" + s +
                                  "' is logged twice; pass a distinct signal name");
    }
  }
  target->signals.push_back(Hdf5LoggedSignal{s, port.info()});
  entries_.push_back(Entry{&port, g, s});
}

Hdf5Logger& Hdf5LoggerBuilder::AddTo(DiagramBuilder* builder, const std::string& name) {
  auto& logger = builder->AddSystem(std::make_unique<Hdf5Logger>(file_, groups_, name));
  for (const Entry& entry : entries_) {
    builder->Connect(*entry.port, logger.GetLoggedInputPort(entry.group, entry.signal));
  }
  groups_.clear();
  entries_.clear();
  return logger;
}

}  // namespace slung
