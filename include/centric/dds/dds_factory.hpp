// A scene cell whose robots and grippers are remote: the ControlFactory that puts DdsControl
// around the cell's SimControl (which must be paced at wall time: it is DdsControl's clock).
//
//   scene::SceneCell cell(description, Pacing::wall_time, dds::dds_factory({.domain = 7}));
#pragma once

#include "centric/dds/dds_control.hpp"
#include "centric/scene/scene_cell.hpp"

namespace centric::dds {

/// The factory throws as DdsControl's constructor does (so SceneCell's constructor does).
scene::ControlFactory dds_factory(DdsControlOptions options);

}  // namespace centric::dds
