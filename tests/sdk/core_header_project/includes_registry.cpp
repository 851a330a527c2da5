// A plugin that reaches into the core's plugin loader. It must not compile: the header is not
// part of the SDK, so it is not on a plugin's include path.
#include "morphodev/plugin.hpp"
#include "morphodev/plugin_registry.hpp"
