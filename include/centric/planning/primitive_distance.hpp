// Closed-form distances between the primitives robot cells are made of: segments (a capsule is a
// segment grown by its radius, a sphere one of zero length) and boxes. CollisionWorld checks those
// pairs with them instead of FCL's GJK, and gets from them the gaps behind free_motion and
// free_span at little more than the cost of a yes-or-no check.
#pragma once

#include <Eigen/Core>

namespace centric::primitive {

/// The shortest distance between the segments p0-p1 and q0-q1 [m] (either may be a point).
double segment_segment(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                       const Eigen::Vector3d& q1);

/// The shortest distance between the segment p0-p1 and the solid box with half extents `half`
/// centred at `centre` with axes R's columns [m]; 0 where the segment touches or enters it.
double segment_box(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Matrix3d& R,
                   const Eigen::Vector3d& centre, const Eigen::Vector3d& half);

/// The largest gap between the two boxes' projections onto any of their 15 separating axes [m]:
/// > 0 exactly when they are apart, and never more than their distance (a lower bound of it,
/// equal when a face's plane separates them).
double box_box_gap(const Eigen::Matrix3d& Ra, const Eigen::Vector3d& ca, const Eigen::Vector3d& ha,
                   const Eigen::Matrix3d& Rb, const Eigen::Vector3d& cb, const Eigen::Vector3d& hb);

}  // namespace centric::primitive
