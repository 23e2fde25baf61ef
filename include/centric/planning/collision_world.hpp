// CollisionWorld: the cell's collision geometry, read off the world model: every link of the
// robots given (their models' collision geometry), and every other object's shapes (grippers,
// workpieces, fixtures, obstacles). Boxes, capsules and spheres are checked in closed form
// (primitive_distance.hpp), other shapes and penetration depths by FCL; a mesh (STL, OBJ, DAE) is
// loaded once (load_mesh) and checked as its convex hull, by FCL's GJK against anything. The world
// model stays the single source of truth: update() reads the poses again, and which pieces hang
// from which gripper.
//
// Allowed contacts (never reported): a robot's adjacent links and the link pairs that overlap in
// the configuration the robots are in when the CollisionWorld is built (a capsule cover overlaps
// at the joints); a gripper and the link it is mounted on; a held piece and its gripper (every
// holder, with track_grippers). Touching
// is not colliding: two bodies collide only when their shapes, each moved inwards by half of
// CollisionOptions::contact_tolerance, still overlap (they penetrate by more than about the
// tolerance; a box standing on another touches it).
//
// Queries at the current poses (collisions, min_distance) and for one robot at a configuration
// q with everything else where it is (is_free, first_collision): the robot's links and whatever
// hangs below its flange move, computed from its kinematics without touching the frame graph,
// so a planner can ask from any thread while the world is read-only. update() is not
// thread-safe against queries. A mesh file that cannot be used (missing, unreadable, empty, flat)
// is an error when the shapes are made (construction, update()), naming the path and the body.
#pragma once

#include "centric/motion/trajectory.hpp"
#include "centric/planning/assumed_state.hpp"
#include "centric/robot/kinematics.hpp"

#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace centric {

class Gripper;
class Robot;
class World;

struct CollisionOptions {
  double contact_tolerance = 1e-4;  // [m] penetration up to about this is contact, not collision
  double clearance = 0.0;           // [m] the distance is_clear() keeps (pairs of min_clearance)
};

/// Two bodies and how far apart they are: `distance` < 0 is a penetration depth. Bodies are
/// named by object ("box1") or robot link ("ur10e/link3").
struct CollisionPair {
  std::string a, b;
  double distance = 0.0;  // [m]
  std::string describe() const;  // "ur10e/link3 and wall: 2 mm deep"
};

class CollisionWorld {
 public:
  CollisionWorld(const World& world, std::vector<const Robot*> robots, CollisionOptions options = {});
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// Reads every body's pose and what hangs from what again (after attaching, releasing,
  /// moving, adding or removing objects: their bodies are added or dropped; an object whose
  /// geometry changed, a box measured again, gets new shapes).
  void update();

  /// Pairs that penetrate deeper than the tolerance now (allowed pairs excluded).
  std::vector<CollisionPair> collisions() const;
  /// The same, of body `name` only (none if it is no body).
  std::vector<CollisionPair> collisions_with(std::string_view name) const;
  /// The closest pair that may not touch, with its distance (negative if they penetrate);
  /// only pairs whose bounds come within `within` [m] of each other are measured (none: nullopt).
  std::optional<CollisionPair> min_distance(double within = std::numeric_limits<double>::infinity()) const;

  /// The robots' clearance now: the closest pair, as min_distance, of a robot's link and any
  /// body it does not carry, or of what a robot carries (its tools, held pieces) and an obstacle
  /// (set_obstacles) or another robot's body. Left out are the contacts a task makes on
  /// purpose (a tool or a held piece touching a workpiece or a fixture: gripping, placing), a
  /// robot's bodies among themselves (its wrist links sit millimetres apart by design; self
  /// collisions are still collisions), and bodies no robot moves (a box resting on another).
  std::optional<CollisionPair> min_clearance(double within = std::numeric_limits<double>::infinity()) const;
  /// The bodies that are obstacles (scene obstacles): what a robot's tools and held pieces keep
  /// clear of (fixtures and workpieces they may touch: they grip and place on them).
  void set_obstacles(std::vector<std::string> names);

  /// `robot` at joint values q, everything else where it is: true if nothing collides.
  bool is_free(const Robot& robot, const JointVector& q) const;
  /// The first collision found for `robot` at q, if any.
  std::optional<CollisionPair> first_collision(const Robot& robot, const JointVector& q) const;
  /// Every pair that collides with `robot` at q (its bodies against everything else).
  std::vector<CollisionPair> collisions_at(const Robot& robot, const JointVector& q) const;
  /// is_free, and the pairs of min_clearance at least CollisionOptions::clearance apart (their
  /// shapes padded by it: a box's corners count as sharp, so up to sqrt(3) times that there).
  bool is_clear(const Robot& robot, const JointVector& q) const;
  double clearance() const;

  /// How far [m] every point of `robot`'s moving bodies may move away from q (any motion that
  /// moves none of them further) with it still free, or with `clear` still clear as is_clear: a
  /// lower bound, the smallest gap between one of its bodies and another body (half the gap
  /// between two of its own, which both move), at most `up_to` (no pair farther than that is
  /// measured). Negative when the robot at q is not free (not clear). With motion_radii: a
  /// joint-space segment moving no point further than this from q needs no further check.
  double free_motion(const Robot& robot, const JointVector& q, double up_to, bool clear = false) const;
  /// Along the straight joint-space motion q + s dq, how far in s (either way) the robot stays
  /// free (clear): a lower bound, at most `up_to`; negative when not free at q. Tighter than
  /// free_motion over |dq|'s motion bound: each shape's own speed along dq (the joints that move
  /// it, its distance from their axes), and a pair closes at the sum of its two speeds.
  double free_span(const Robot& robot, const JointVector& q, const JointVector& dq, double up_to,
                   bool clear = false) const;

  /// A collision found along a trajectory: the pair and the time [s] into the trajectory.
  struct TrajectoryCollision {
    CollisionPair pair;
    double time = 0.0;
  };

  /// Per joint i, how far a point of `robot`'s moving bodies (its links and what they carry as
  /// of the last update()) can move per unit of q[i] [m/rad; 1 for a prismatic joint], for any
  /// configuration: a change dq moves no such point further than sum_i r[i] |dq[i]|. Taken from
  /// the chain's lengths (the distances between consecutive joint axes' points do not change)
  /// and the bodies' bounding boxes.
  std::vector<double> motion_radii(const Robot& robot) const;

  /// The earliest collision along `trajectory`, checked densely enough that no point of the
  /// robot's moving bodies travels more than `max_move` [m] between two checks (motion_radii
  /// applied to the joints' travel, summed cycle by cycle at `cycle` [s]), and at the end.
  /// InvalidArgument for max_move or cycle not > 0, or a trajectory of another robot's size.
  std::optional<TrajectoryCollision> first_collision_within(const Robot& robot, const Trajectory& trajectory,
                                                            double max_move, double cycle = 1e-3) const;

  /// The same for several robots moving at once, robots[r] along trajectories[r] (one that
  /// ends first rests at its goal): their links and what they carry against everything else and
  /// against each other; the check spacing is set by the fastest of them.
  std::optional<TrajectoryCollision> first_collision_within(std::span<const Robot* const> robots,
                                                            std::span<const Trajectory> trajectories, double max_move,
                                                            double cycle = 1e-3) const;

  /// The same, looking only at the pairs with one of the bodies named `involving` in them: after
  /// a change to those bodies alone (an obstacle put down or moved), what else was free stays
  /// free, and a check costs what those bodies' pairs cost, however many others there are.
  /// Names of no body are none.
  std::optional<TrajectoryCollision> first_collision_involving(std::span<const Robot* const> robots,
                                                               std::span<const Trajectory> trajectories,
                                                               std::span<const std::string> involving, double max_move,
                                                               double cycle = 1e-3) const;

  /// The work done so far, counted: pairs of bodies considered when listing the pairs a query
  /// looks at (update(), a query for several robots), and pairs looked at by the queries (at
  /// each configuration). What an update or a check costs, without a clock.
  struct Counts {
    long pairs_listed = 0;
    long pairs_looked_at = 0;
  };
  Counts counts() const;

  /// The cell's grippers: a piece counts as held by every one of them that holds it (a second
  /// holder of a shared piece holds it as a constraint, which the frame graph does not show).
  /// Read at every update().
  void track_grippers(std::vector<const Gripper*> grippers);

  /// Until the next update(): the pieces and robots of `state` as it says instead of as read
  /// (a piece held, and whatever rests on it, moves with the holder's robot and may touch the
  /// holder; a piece placed rests there, held by nothing; an absent robot with what it carries,
  /// and an absent object, are in no one's way). A piece without shapes is not a body and is
  /// left alone.
  /// InvalidArgument for a null piece or tool, or a tool that is not a body a robot carries.
  void assume(const AssumedState& state);

  /// Never report contacts between bodies `a` and `b` (object or link names).
  void allow(std::string_view a, std::string_view b);
  /// Names of the bodies checked.
  std::vector<std::string> bodies() const;
  /// The robots' links that have no collision geometry, so nothing is checked for them
  /// ("ur5/link0"); objects without shapes are frames, not bodies, and are not named.
  const std::vector<std::string>& skipped() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::optional<TrajectoryCollision> first_collision_of(std::span<const Robot* const> robots,
                                                        std::span<const Trajectory> trajectories, double max_move,
                                                        double cycle, const std::vector<std::size_t>* involving) const;
};

}  // namespace centric
