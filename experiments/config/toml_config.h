#pragma once

// Every Slung file includes toml++ through this header.
//
// toml++ checks internal invariants with assert() unless NDEBUG is defined,
// and Slung never defines NDEBUG (Debian's Simbody needs that). Some malformed
// inputs (a NUL byte or "[[[" in a table header) then abort the process from
// inside the parser instead of producing a parse error; the fuzzer found both.
// Disabling toml++'s own assertions gives the behaviour of its release builds:
// the parser reports the syntax error.
#define TOML_ASSERT(expr) static_assert(true)
#include <toml++/toml.h>
