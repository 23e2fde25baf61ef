// Sample-count checks the run's writers make before reading a Recording, so a track that is
// shorter than Recording::t is reported by name instead of read out of bounds.
#pragma once

#include "centric/recording.hpp"

#include <string_view>

namespace centric::app {

/// Every joint track has t.size() positions (and velocities and accelerations when
/// `with_derivatives`); otherwise centric::Error naming `output` and the track ("robot.joint").
void require_joint_samples(const Recording& recording, std::string_view output, bool with_derivatives);

/// Every moving body has t.size() poses and every fixed body exactly one; otherwise
/// centric::Error naming `output` and the body.
void require_pose_samples(const Recording& recording, std::string_view output);

}  // namespace centric::app
