#include "dds/transform_publisher.hpp"

#include "centric/error.hpp"
#include "dds/wire.hpp"

#include "tf2_msgs.h"

#include <algorithm>
#include <chrono>
#include <string>

namespace centric::dds {

TransformPublisher::TransformPublisher(const Participant& participant, const World& world, std::function<double()> now,
                                       double rate)
    : world_(world),
      now_(std::move(now)),
      static_writer_(participant.writer("rt/tf_static", tf2_msgs_msg_dds__TFMessage__desc, QosProfile::static_transforms)),
      dynamic_writer_(participant.writer("rt/tf", tf2_msgs_msg_dds__TFMessage__desc, QosProfile::transforms)) {
  // The object registry is read here only, on the thread that built the cell: the publishing
  // thread reads the frame graph alone (it is the part of the world that is safe to read while
  // the control writes it). Workpieces and fixtures are picked, placed, moved by a timeline.
  for (const PhysicalObject* o : world_.objects())
    if (o->kind() == ObjectKind::Workpiece || o->kind() == ObjectKind::Fixture) moving_bases_.push_back(o->base());
  known_at_start_ = world_.frames().frames();
  publish();
  const auto period = std::chrono::duration<double>(1.0 / rate);
  thread_ = std::thread([this, period] {
    std::unique_lock lock(mutex_);
    while (!wake_.wait_for(lock, period, [this] { return stop_; })) {
      lock.unlock();
      publish();
      lock.lock();
    }
  });
}

TransformPublisher::~TransformPublisher() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

bool TransformPublisher::moves(FrameId f) const {
  const FrameGraph& frames = world_.frames();
  if (frames.relation_kind(f) != RelationKind::Fixed) return true;
  if (std::find(moving_bases_.begin(), moving_bases_.end(), f) != moving_bases_.end()) return true;
  // Added since (a timeline's obstacle): its base hangs from the world and may be moved.
  const bool known = std::find(known_at_start_.begin(), known_at_start_.end(), f) != known_at_start_.end();
  const FrameId parent = frames.parent(f);
  return !known && frames.root(parent) == parent;
}

void TransformPublisher::classify() {
  const FrameGraph& frames = world_.frames();
  static_frames_.clear();
  dynamic_frames_.clear();
  for (FrameId f : frames.frames()) {
    try {
      if (frames.root(f) == f) continue;  // the world (and other roots) have no parent
      (moves(f) ? dynamic_frames_ : static_frames_).push_back(f);
    } catch (const Error&) {
      // removed while the tree was read: the next change of the tree classifies again
    }
  }
}

void TransformPublisher::publish() {
  const std::lock_guard lock(publishing_);
  const FrameGraph& frames = world_.frames();
  const double stamp = now_();
  if (frames.structure_revision() != revision_) {
    revision_ = frames.structure_revision();
    classify();
  }
  const auto links_of = [&](const std::vector<FrameId>& which) {
    std::vector<Link> links;
    links.reserve(which.size());
    for (FrameId f : which) {
      try {
        const FrameId parent = frames.parent(f);
        links.push_back({parent, f, frames.lookup(parent, f)});
      } catch (const Error&) {
        // removed since the tree was read (a timeline's obstacle): the next round has it right
      }
    }
    return links;
  };
  std::vector<Link> statics = links_of(static_frames_);
  const bool changed = statics.size() != sent_static_.size() ||
                       !std::equal(statics.begin(), statics.end(), sent_static_.begin(), [](const Link& a, const Link& b) {
                         return a.parent == b.parent && a.child == b.child && a.X_PC == b.X_PC;
                       });
  if (changed) {
    send(static_writer_, statics, stamp);
    sent_static_ = std::move(statics);
  }
  send(dynamic_writer_, links_of(dynamic_frames_), stamp);
}

void TransformPublisher::send(const Entity& writer, const std::vector<Link>& links, double stamp) {
  const FrameGraph& frames = world_.frames();
  std::vector<std::string> names;  // parent, child per link: the message points into them
  names.reserve(2 * links.size());
  std::vector<geometry_msgs_msg_dds__TransformStamped_> transforms(links.size());
  for (std::size_t i = 0; i < links.size(); ++i) {
    names.push_back(frames.name(links[i].parent));
    names.push_back(frames.name(links[i].child));
  }
  for (std::size_t i = 0; i < links.size(); ++i) {
    geometry_msgs_msg_dds__TransformStamped_& t = transforms[i];
    const Pose& X = links[i].X_PC;
    t.header.stamp = to_time(stamp);
    t.header.frame_id = names[2 * i].data();
    t.child_frame_id = names[2 * i + 1].data();
    t.transform.translation.x = X.translation().x();
    t.transform.translation.y = X.translation().y();
    t.transform.translation.z = X.translation().z();
    t.transform.rotation.w = X.rotation().w();
    t.transform.rotation.x = X.rotation().x();
    t.transform.rotation.y = X.rotation().y();
    t.transform.rotation.z = X.rotation().z();
  }
  tf2_msgs_msg_dds__TFMessage_ msg{};
  msg.transforms._buffer = transforms.data();
  msg.transforms._length = msg.transforms._maximum = static_cast<uint32_t>(transforms.size());
  msg.transforms._release = false;
  check(dds_write(writer.get(), &msg), "sending transforms");
}

}  // namespace centric::dds
