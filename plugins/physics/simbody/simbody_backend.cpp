#include "simbody_backend.hpp"

#include "morphodev/plugin.hpp"

using morphodev::simbody::SimbodyBackend;

MORPHODEV_REGISTER_PLUGIN(SimbodyBackend, "physics.simbody", "1.0.0",
                          morphodev::simbody::kParametersSchema,
                          "Simbody: Hunt-Crossley sphere contacts at box corners, fixed-step "
                          "semi-explicit Euler, servos as mobility forces")
