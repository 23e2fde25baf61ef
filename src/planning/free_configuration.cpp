#include "centric/planning/free_configuration.hpp"

#include "centric/robot/robot.hpp"

namespace centric {

FreeConfiguration free_configuration(const CollisionWorld& world, const Robot& robot, const Pose& X_BG,
                                     const JointVector& seed, const Pose& X_FP) {
  IkSolver::Candidates all;
  const int n = robot.ik().candidates(X_BG, seed, all, X_FP, IkSolver::exact());
  const std::span<const JointVector> candidates(all.data(), static_cast<std::size_t>(n));
  FreeConfiguration out;
  if (candidates.empty()) return out;
  out.nearest = candidates.front();
  if (const auto free = first_free(world, robot, candidates)) {
    out.q = candidates[*free];
    return out;
  }
  out.blocking = world.collisions_at(robot, candidates.front());
  return out;
}

std::optional<std::size_t> first_free(const CollisionWorld& world, const Robot& robot,
                                      std::span<const JointVector> candidates) {
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (world.is_free(robot, candidates[i])) return i;
  return std::nullopt;
}

}  // namespace centric
