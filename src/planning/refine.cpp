// Path refinement: coordinate descent over the crossing parameters of the corridor.
#include "refine.hpp"

namespace osmag::planning {

void refine_corridor(const model::AreaGraph&, std::vector<Leg>&) {}

}  // namespace osmag::planning
