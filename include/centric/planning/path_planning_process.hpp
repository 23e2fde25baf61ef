// OMPL's process-wide settings, which every search of plan_joint_path shares: its log level and
// the seed of its random numbers (the path simplifier's and the search's draws besides the
// sampler's own seed). OMPL keeps them per process, so they are made once: by the program where
// it starts, or with these defaults at the first search of a program that does not.
#pragma once

namespace centric {

struct PathPlanningProcess {
  bool quiet = true;  // OMPL prints errors only (its informs and warnings stay in the planner)
  unsigned seed = 1;  // a program that plans the same problems in the same order gets the same paths
};

/// Makes the settings now. InvalidState if they were made already with other values (by an
/// earlier call, or by a search that ran with the defaults): OMPL's seed cannot change once
/// drawn from.
void set_path_planning_process(const PathPlanningProcess& settings = {});

}  // namespace centric
