#include "vector_log_sink.h"

#include <stdexcept>

namespace slung {

VectorLogSink::VectorLogSink(std::string name, int size, double period_s)
    : VectorLogSink(std::move(name), VectorSignal(size), period_s) {}

VectorLogSink::VectorLogSink(std::string name, SignalInfo info, double period_s)
    : LeafSystem(std::move(name)), period_s_(period_s) {
  if (info.size() <= 0) {
    throw std::invalid_argument("VectorLogSink '" + this->name() + "': size must be > 0, got " +
                                std::to_string(info.size()));
  }
  const int size = DeclareInputPort("u", std::move(info)).size();
  log_ = DeclareScratchEntry<VectorLog>("log", [size] { return VectorLog(size); });
  DeclarePeriodicPublish(
      period_s, 0.0,
      [this](const Context& context) {
        MutableLog(context).Append(context.get_time(), EvalInput(context, 0));
      },
      "append (t, u) to the log");
}

const VectorLog& VectorLogSink::GetLog(const Context& context) const { return MutableLog(context); }

void VectorLogSink::ClearLog(const Context& context) const { MutableLog(context).Clear(); }

VectorLog& VectorLogSink::MutableLog(const Context& context) const {
  CheckContext(context);
  return log_.GetMutableScratch(context);
}

}  // namespace slung
