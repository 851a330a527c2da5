#pragma once

/// @file
/// Reading the one kind of Python pickle morphodev meets: a protocol-0 (text) pickle of an
/// object of an extension class whose state is one string, as Boost.Python's pickle support
/// writes it (MultiNEAT's pickled genomes). Only the opcodes such a pickle uses are read;
/// anything else is refused, nothing is executed.

#include <string>

namespace morphodev {

/// A pickled object: its class and the state string passed to __setstate__.
struct PickledObject {
  /// Module of the class ("MultiNEAT._MultiNEAT").
  std::string module;
  /// Class name ("Genome").
  std::string name;
  /// The state string (bytes, after the pickle's escapes are decoded).
  std::string state;
};

/// Whether the bytes start like a protocol-0 pickle of a global (the GLOBAL opcode 'c').
bool looks_like_protocol0_pickle(const std::string& bytes);

/// Reads a protocol-0 pickle whose result is `GLOBAL(...)` called with a tuple of strings or
/// None and then given one string as its state (REDUCE, then BUILD). Opcodes read: GLOBAL c,
/// MARK (, TUPLE t, EMPTY_TUPLE ), NONE N, STRING S, PUT p, GET g, REDUCE R, BUILD b, STOP .
/// @throws InputError(file, "/", "byte N: ...") for any other opcode, a damaged or truncated
/// stream, or a result of another shape.
PickledObject read_protocol0_pickle(const std::string& bytes, const std::string& file);

}  // namespace morphodev
