#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hdf5_file.h"
#include "leaf_system.h"
#include "signal_info.h"

namespace slung {

/// One signal logged by an Hdf5Logger: dataset name and what it carries.
struct Hdf5LoggedSignal {
  std::string name;
  SignalInfo info;
};

/// A group of signals sampled together: HDF5 group `/<name>` (by convention
/// the name of the system whose outputs are logged), sampling period, signals.
struct Hdf5LogGroup {
  std::string name;
  double period_s = 0.0;
  std::vector<Hdf5LoggedSignal> signals;
};

/// Samples its inputs periodically into a RecordSink: an Hdf5File, or a
/// MemoryRecord for runs kept in memory.
///
/// For each group g with period T_g, a periodic publish at t_k = k·T_g
/// (k = 0, 1, ...) appends t_k to `/<g>/t` (shape (n,), units s) and the value
/// of each input to `/<g>/<signal>` (shape (n, *info.shape), units and frame
/// from the SignalInfo). Publishes run after the discrete updates of their
/// instant, so discrete outputs are logged with their post-update value.
///
/// Ports: one input "<g>/<signal>" per logged signal (size info.size(),
/// units/frame from info). No outputs, no state.
///
/// The datasets are created in the constructor. The logger writes into the
/// file it shares (an external sink, like a file descriptor): use one logger
/// per simulation. After the file is closed, further publishes throw.
class Hdf5Logger final : public LeafSystem {
 public:
  /// Throws std::invalid_argument for an empty or duplicated group or signal
  /// name, a name containing '/', a signal named "t", or a period that is not
  /// finite and positive.
  Hdf5Logger(std::shared_ptr<RecordSink> file, std::vector<Hdf5LogGroup> groups,
             std::string name = "hdf5_logger");

  const std::vector<Hdf5LogGroup>& groups() const { return groups_; }
  /// The input port logging `signal` of `group`.
  const InputPort& GetLoggedInputPort(const std::string& group, const std::string& signal) const;

 private:
  void Publish(const Context& context, int group) const;

  std::shared_ptr<RecordSink> file_;
  std::vector<Hdf5LogGroup> groups_;
  // Per group: the time series and, per signal, its series and input port index.
  struct GroupSeries {
    TimeSeriesSink* time = nullptr;
    std::vector<TimeSeriesSink*> signals;
    std::vector<int> input_ports;
  };
  std::vector<GroupSeries> series_;
};

}  // namespace slung
