#include "fastdds_peer.hpp"

#include "sensor_msgsPubSubTypes.h"
#include "trajectory_msgsPubSubTypes.h"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

namespace centric::test_support {

namespace fdds = eprosima::fastdds::dds;
namespace msg_sensor = sensor_msgs::msg::dds_;
namespace msg_traj = trajectory_msgs::msg::dds_;

struct FastDdsPeer::Impl {
  fdds::DomainParticipant* participant = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  fdds::Publisher* publisher = nullptr;
  fdds::Topic* states_topic = nullptr;
  fdds::Topic* trajectory_topic = nullptr;
  fdds::DataReader* reader = nullptr;
  fdds::DataWriter* writer = nullptr;
};

namespace {

// Loopback only: no builtin transports, one UDPv4 transport on 127.0.0.1, and Cyclone's
// unicast discovery ports (7400 + 250 domain + 10 + 2 index) as initial peers.
fdds::DomainParticipantQos loopback_qos(int domain) {
  fdds::DomainParticipantQos qos;
  qos.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.push_back("127.0.0.1");
  qos.transport().user_transports.push_back(udp);
  for (int index = 0; index < 5; ++index) {
    eprosima::fastrtps::rtps::Locator_t peer;
    eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, 127, 0, 0, 1);
    peer.port = static_cast<uint32_t>(7400 + 250 * domain + 10 + 2 * index);
    qos.wire_protocol().builtin.initialPeersList.push_back(peer);
  }
  return qos;
}

// Every QoS explicit (implementations' defaults differ): reliable, volatile, keep last 10, XCDR1.
template <class Qos>
void ros_default(Qos& qos) {
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 10;
}

void xcdr1(fdds::DataRepresentationQosPolicy& representation) {
  representation.m_value.clear();
  representation.m_value.push_back(fdds::XCDR_DATA_REPRESENTATION);
}

}  // namespace

FastDdsPeer::FastDdsPeer(int domain, const std::string& robot) : impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  im.participant = factory->create_participant(static_cast<fdds::DomainId_t>(domain), loopback_qos(domain));
  if (!im.participant) throw std::runtime_error("Fast DDS refused the participant");
  fdds::TypeSupport states(new msg_sensor::JointState_PubSubType());
  fdds::TypeSupport trajectories(new msg_traj::JointTrajectory_PubSubType());
  states.register_type(im.participant);
  trajectories.register_type(im.participant);
  im.states_topic = im.participant->create_topic("rt/joint_states", states.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  im.trajectory_topic =
      im.participant->create_topic("rt/" + robot + "/joint_trajectory", trajectories.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  im.subscriber = im.participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  im.publisher = im.participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::DataReaderQos rq = fdds::DATAREADER_QOS_DEFAULT;
  ros_default(rq);
  xcdr1(rq.type_consistency().representation);
  rq.history().depth = 1000;  // keep every joint state between two take() calls
  im.reader = im.subscriber->create_datareader(im.states_topic, rq);
  fdds::DataWriterQos wq = fdds::DATAWRITER_QOS_DEFAULT;
  ros_default(wq);
  xcdr1(wq.representation());
  im.writer = im.publisher->create_datawriter(im.trajectory_topic, wq);
  if (!im.reader || !im.writer) throw std::runtime_error("Fast DDS refused a reader or writer");
}

FastDdsPeer::~FastDdsPeer() {
  Impl& im = *impl_;
  im.participant->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(im.participant);
}

bool FastDdsPeer::wait_matched(double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    fdds::SubscriptionMatchedStatus r;
    fdds::PublicationMatchedStatus w;
    impl_->reader->get_subscription_matched_status(r);
    impl_->writer->get_publication_matched_status(w);
    if (r.current_count > 0 && w.current_count > 0) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

std::vector<PeerJointState> FastDdsPeer::take() {
  std::vector<PeerJointState> out;
  msg_sensor::JointState_ m;
  fdds::SampleInfo info;
  while (impl_->reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK)
    if (info.valid_data)
      out.push_back({m.header().stamp().sec() + 1e-9 * m.header().stamp().nanosec(), m.name(), m.position(), m.velocity()});
  return out;
}

void FastDdsPeer::send(const std::vector<std::string>& joints, const std::vector<PeerPoint>& points) {
  msg_traj::JointTrajectory_ m;
  m.joint_names(joints);
  for (const PeerPoint& p : points) {
    msg_traj::JointTrajectoryPoint_ point;
    point.positions(p.q);
    point.velocities(p.qd);
    point.accelerations(p.qdd);
    const auto ns = static_cast<long long>(std::llround(p.time_from_start * 1e9));
    point.time_from_start().sec(static_cast<int32_t>(ns / 1000000000));
    point.time_from_start().nanosec(static_cast<uint32_t>(ns % 1000000000));
    m.points().push_back(std::move(point));
  }
  if (!impl_->writer->write(&m)) throw std::runtime_error("Fast DDS did not write the trajectory");
}

}  // namespace centric::test_support
