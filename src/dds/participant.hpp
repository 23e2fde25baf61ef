// Participant: a Cyclone DDS domain participant with centric's topics, readers and writers, all
// with explicit QoS (ROS 2's defaults differ between implementations: docs/ros2.md). Private to
// centric_dds: the public headers do not name Cyclone types.
#pragma once

#include <dds/dds.h>

#include <memory>
#include <string>

namespace centric::dds {

/// The XML that keeps a domain on loopback: interface lo, no multicast, the peer 127.0.0.1.
/// Used when the environment sets no CYCLONEDDS_URI.
std::string loopback_config();

/// ROS 2's QoS profiles that centric uses.
enum class QosProfile {
  reliable,     // rmw's default: reliable, volatile, keep last 10
  sensor_data,  // best effort, volatile, keep last 5 (joint states, controller states)
  transforms,         // tf2_ros's /tf: reliable, volatile, keep last 100
  static_transforms,  // tf2_ros's /tf_static: reliable, transient local, keep last 1
};

/// Owns a dds_entity_t (a participant, reader or writer) and deletes it.
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t e) : e_(e) {}
  Entity(Entity&& o) noexcept : e_(o.e_) { o.e_ = 0; }
  Entity& operator=(Entity&& o) noexcept;
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  ~Entity();
  dds_entity_t get() const { return e_; }

 private:
  dds_entity_t e_ = 0;
};

class Participant {
 public:
  /// Joins `domain` (0 to 232); ControlError naming the domain if Cyclone refuses.
  explicit Participant(int domain);
  dds_entity_t get() const { return participant_.get(); }
  /// A writer / reader of `topic` ("rt/joint_states") of the type `desc`, XCDR1.
  Entity writer(const std::string& topic, const dds_topic_descriptor_t& desc, QosProfile profile) const;
  /// `listener` (copied; may be null) is told on Cyclone's own thread.
  Entity reader(const std::string& topic, const dds_topic_descriptor_t& desc, QosProfile profile,
                const dds_listener_t* listener = nullptr) const;

 private:
  dds_entity_t topic(const std::string& name, const dds_topic_descriptor_t& desc) const;
  std::shared_ptr<Entity> domain_;
  Entity participant_;
};

/// ControlError with `what` and Cyclone's text for `rc` unless rc >= 0; returns rc.
dds_return_t check(dds_return_t rc, const std::string& what);

}  // namespace centric::dds
