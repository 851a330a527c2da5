// A plugin that reaches into the core's NEAT API. It must not compile: the header is not part of
// the SDK, so it is not on a plugin's include path.
#include "morphodev/neat/genome.hpp"
#include "morphodev/plugin.hpp"
