// TransformPublisher: the cell's frames on ROS 2's /tf and /tf_static (tf2_msgs/TFMessage), so
// that RViz or any tf2 listener sees the cell as the commander's world model has it.
//   rt/tf_static  (reliable, transient local, keep last 1: a listener that joins late gets it)
//                 every frame whose pose in its parent cannot change: scene frames, robot mounts,
//                 tools on flanges, a piece's own frames (grip sites, faces) in its base; sent
//                 again whenever one of them changed (a frame added, a box resized);
//   rt/tf         (reliable, volatile, keep last 100) at `rate` per second of wall time: the
//                 frames that move: joints (robot links), the bases of workpieces and fixtures
//                 (picked, placed, moved by a timeline) in their current parent.
// Frame ids are centric's frame names ("ur10e/link3", "box1/grip_top"); stamps the control time
// of `now`. A thread of its own: the commander's clock cycles only while something runs. It reads
// the world's frame graph only (safe while the control writes it), the objects once when made.
#pragma once

#include "centric/world/world.hpp"
#include "dds/participant.hpp"

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace centric::dds {

class TransformPublisher {
 public:
  TransformPublisher(const Participant& participant, const World& world, std::function<double()> now, double rate);
  ~TransformPublisher();
  TransformPublisher(const TransformPublisher&) = delete;
  TransformPublisher& operator=(const TransformPublisher&) = delete;

  /// One round now (also what the thread does each period): /tf_static if it changed, /tf.
  void publish();

 private:
  struct Link {
    FrameId parent, child;
    Pose X_PC;
  };
  bool moves(FrameId f) const;  // on /tf rather than /tf_static
  void classify();              // after the frame tree changed
  void send(const Entity& writer, const std::vector<Link>& links, double stamp);

  const World& world_;
  std::function<double()> now_;
  Entity static_writer_, dynamic_writer_;
  std::uint64_t revision_ = ~std::uint64_t{0};
  std::vector<FrameId> static_frames_, dynamic_frames_;
  std::vector<FrameId> moving_bases_;    // workpieces' and fixtures' base frames
  std::vector<FrameId> known_at_start_;  // every frame when it was made
  std::vector<Link> sent_static_;
  std::mutex publishing_;  // one round at a time
  std::mutex mutex_;       // stop_
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace centric::dds
