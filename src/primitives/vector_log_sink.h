#pragma once

#include <string>

#include "leaf_system.h"
#include "signal_info.h"
#include "vector_log.h"

namespace slung {

/// Records its input at a fixed rate: a periodic publish at t_k = k·period_s
/// appends (t_k, u(t_k)) to a VectorLog. Publishes run after the discrete
/// updates of the same instant, so the log sees their result.
///
/// The log lives in the Context's scratch (slot 0), not in the System, so the
/// System stays const and one sink can log several Contexts.
///
/// Ports: input "u" (n; units and frame from `info`). No outputs, no state.
class VectorLogSink final : public LeafSystem {
 public:
  VectorLogSink(std::string name, int size, double period_s);
  VectorLogSink(std::string name, SignalInfo info, double period_s);

  double period_s() const { return period_s_; }

  /// The log of this sink's `context` (empty before the first publish).
  const VectorLog& GetLog(const Context& context) const;
  /// Empties the log of `context`.
  void ClearLog(const Context& context) const;

 private:
  VectorLog& MutableLog(const Context& context) const;

  double period_s_;
  CacheEntry<VectorLog> log_;
};

}  // namespace slung
