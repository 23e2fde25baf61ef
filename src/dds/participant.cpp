#include "dds/participant.hpp"

#include "centric/control/robot_control.hpp"

#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>

namespace centric::dds {

std::string loopback_config() {
  return "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
         "<AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex>"
         "<MaxAutoParticipantIndex>20</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers>"
         "</Discovery></Domain></CycloneDDS>";
}

dds_return_t check(dds_return_t rc, const std::string& what) {
  if (rc < 0) throw ControlError("DDS: " + what + ": " + dds_strretcode(rc));
  return rc;
}

Entity& Entity::operator=(Entity&& o) noexcept {
  if (this != &o) {
    if (e_ > 0) dds_delete(e_);
    e_ = o.e_;
    o.e_ = 0;
  }
  return *this;
}

Entity::~Entity() {
  if (e_ > 0) dds_delete(e_);
}

namespace {

// Deleting a domain deletes its participants: the participants of one process that share a
// domain share its handle, and the last one deletes it.
std::shared_ptr<Entity> loopback_domain(dds_domainid_t id) {
  static std::mutex mutex;
  static std::map<dds_domainid_t, std::weak_ptr<Entity>> domains;
  const std::lock_guard lock(mutex);
  if (auto d = domains[id].lock()) return d;
  auto d = std::make_shared<Entity>(
      check(dds_create_domain(id, loopback_config().c_str()), "creating domain " + std::to_string(id)));
  domains[id] = d;
  return d;
}

}  // namespace

Participant::Participant(int domain) {
  if (domain < 0 || domain > 232) throw ControlError("DDS: domain " + std::to_string(domain) + " is outside 0 to 232");
  const auto id = static_cast<dds_domainid_t>(domain);
  // Without CYCLONEDDS_URI the domain is kept on loopback; with it, Cyclone reads that.
  if (std::getenv("CYCLONEDDS_URI") == nullptr) domain_ = loopback_domain(id);
  participant_ = Entity(check(dds_create_participant(id, nullptr, nullptr), "joining domain " + std::to_string(domain)));
}

dds_entity_t Participant::topic(const std::string& name, const dds_topic_descriptor_t& desc) const {
  return check(dds_create_topic(get(), &desc, name.c_str(), nullptr, nullptr), "topic " + name);
}

namespace {

using QosPtr = std::unique_ptr<dds_qos_t, decltype(&dds_delete_qos)>;

QosPtr make_qos(QosProfile profile) {
  QosPtr q(dds_create_qos(), &dds_delete_qos);
  const bool reliable = profile != QosProfile::sensor_data;
  const int depth = profile == QosProfile::reliable      ? 10
                    : profile == QosProfile::sensor_data ? 5
                    : profile == QosProfile::transforms  ? 100
                                                         : 1;
  dds_qset_reliability(q.get(), reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT, DDS_MSECS(100));
  dds_qset_durability(q.get(), profile == QosProfile::static_transforms ? DDS_DURABILITY_TRANSIENT_LOCAL
                                                                         : DDS_DURABILITY_VOLATILE);
  dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, depth);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(q.get(), 1, &xcdr1);
  return q;
}

}  // namespace

Entity Participant::writer(const std::string& name, const dds_topic_descriptor_t& desc, QosProfile profile) const {
  const QosPtr q = make_qos(profile);
  return Entity(check(dds_create_writer(get(), topic(name, desc), q.get(), nullptr), "writer of " + name));
}

Entity Participant::reader(const std::string& name, const dds_topic_descriptor_t& desc, QosProfile profile,
                           const dds_listener_t* listener) const {
  const QosPtr q = make_qos(profile);
  return Entity(check(dds_create_reader(get(), topic(name, desc), q.get(), listener), "reader of " + name));
}

}  // namespace centric::dds
