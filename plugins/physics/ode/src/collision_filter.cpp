#include "collision_filter.hpp"

namespace morphodev::ode {

void filter_self_collision_pairs(const RobotInstance& robot, const std::vector<dGeomID>& geoms,
                                 const std::vector<int>& body_of_geom) {
  constexpr size_t kBits = 8 * sizeof(unsigned long);
  if (!robot.self_collision || geoms.size() > kBits) return;
  for (size_t i = 0; i < geoms.size(); ++i) {
    unsigned long collide = 0;
    for (size_t j = 0; j < geoms.size(); ++j) {
      if (j != i && dGeomGetBody(geoms[i]) != dGeomGetBody(geoms[j]) &&
          bodies_collide(robot, body_of_geom[i], body_of_geom[j])) {
        collide |= 1ul << j;
      }
    }
    dGeomSetCategoryBits(geoms[i], 1ul << i);
    dGeomSetCollideBits(geoms[i], collide);
  }
}

}  // namespace morphodev::ode
