#pragma once

#include <string>

#include "leaf_system.h"

namespace slung {

/// Sums its inputs with direct feedthrough:
///
///   y = Σ_{i=0}^{N−1} u_i.
///
/// Ports: inputs "u0" .. "u{N−1}" (each of size n), output "y" (n). No state.
class Adder final : public LeafSystem {
 public:
  Adder(std::string name, int num_inputs, int size);
};

}  // namespace slung
