// Inverse dynamics: one evaluation of centric's InverseDynamics (recursive Newton-Euler, base
// frame) and of Orocos KDL's ChainIdSolver_RNE on the same chains, built-in UR10e (6 axes) and
// iiwa14 (7 axes) given seeded random link masses, a rotor inertia on every joint and a carried
// box, at 1024 seeded random (q, qd, qdd) cycled through (medians of 5 repetitions); and torque_scaling of a 2 s PTP-like
// motion sampled at 1 ms (two evaluations per sample).
//
//   dynamics               Google Benchmark's own report
//   dynamics --summary     one JSON object: {"ur10e": {"centric_ns", "kdl_ns", "kdl_over_centric"},
//                          "iiwa14": {...}, "torque_scaling_2s_ms"}
#include "bench_support.hpp"
#include "centric/motion/torque_scaling.hpp"
#include "centric/robot/inverse_dynamics.hpp"
#include "kdl_peer.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace centric;
using centric::bench::JsonObject;
using centric::bench::SummaryReporter;

constexpr int kStates = 1024;

struct Arm {
  RobotModel model;
  std::vector<double> armature;
  std::vector<CarriedBody> carried;
  std::vector<JointVector> q, qd, qdd;
};

Arm make_arm(const char* name) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Arm a{RobotModel::builtin(name), {}, {}, {}, {}, {}};
  for (LinkModel& l : a.model.links) {
    l.mass = MassProperties::solid_box(5.0 + 4.0 * u(rng), Eigen::Vector3d(0.2, 0.15, 0.3));
    l.mass->p_BCom = Eigen::Vector3d(0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng));
  }
  a.armature.assign(static_cast<std::size_t>(a.model.dof()), 0.1);
  a.carried.push_back({MassProperties::solid_box(8.0, Eigen::Vector3d(0.3, 0.3, 0.2)), Pose::from_translation(0, 0, 0.15)});
  for (int s = 0; s < kStates; ++s) {
    JointVector q(a.model.dof()), qd(a.model.dof()), qdd(a.model.dof());
    for (int i = 0; i < a.model.dof(); ++i) {
      q[i] = 2.5 * u(rng);
      qd[i] = 2.0 * u(rng);
      qdd[i] = 8.0 * u(rng);
    }
    a.q.push_back(q);
    a.qd.push_back(qd);
    a.qdd.push_back(qdd);
  }
  return a;
}

const Arm& arm(int which) {
  static const Arm ur = make_arm("ur10e"), iiwa = make_arm("iiwa14");
  return which == 6 ? ur : iiwa;
}

const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

void BM_centric(benchmark::State& state) {
  const Arm& a = arm(static_cast<int>(state.range(0)));
  const InverseDynamics dynamics(Kinematics(a.model), a.armature, a.carried);
  JointVector tau;
  std::size_t s = 0;
  for (auto _ : state) {
    dynamics.torques(a.q[s], a.qd[s], a.qdd[s], kGravity, tau);
    benchmark::DoNotOptimize(tau.data());
    s = (s + 1) % kStates;
  }
}

void BM_kdl(benchmark::State& state) {
  const Arm& a = arm(static_cast<int>(state.range(0)));
  peers::KdlArm kdl = peers::KdlArm::from_robot_model(a.model, {}, {a.armature, a.carried, kGravity});
  std::vector<KDL::JntArray> q, qd, qdd;
  for (int s = 0; s < kStates; ++s) {
    q.push_back(peers::KdlArm::to_kdl(a.q[static_cast<std::size_t>(s)]));
    qd.push_back(peers::KdlArm::to_kdl(a.qd[static_cast<std::size_t>(s)]));
    qdd.push_back(peers::KdlArm::to_kdl(a.qdd[static_cast<std::size_t>(s)]));
  }
  KDL::JntArray tau(static_cast<unsigned int>(a.model.dof()));
  std::size_t s = 0;
  for (auto _ : state) {
    if (kdl.inverse_dynamics(q[s], qd[s], qdd[s], tau) < 0) state.SkipWithError("ChainIdSolver_RNE failed");
    benchmark::DoNotOptimize(tau.data.data());
    s = (s + 1) % kStates;
  }
}

// A smooth rest-to-rest motion of every axis by 1 rad in 2 s (a quintic), knots every 10 ms.
void BM_torque_scaling(benchmark::State& state) {
  const Arm& a = arm(6);
  const InverseDynamics dynamics(Kinematics(a.model), a.armature, a.carried);
  const Trajectory motion = SampledTrajectory::from_function(6, 2.0, 0.01, [](double t, JointVector& q, JointVector& qd, JointVector& qdd) {
    const double x = t / 2.0;
    const double p = x * x * x * (10 - 15 * x + 6 * x * x), v = 30 * x * x * (1 - x) * (1 - x) / 2.0,
                 acc = 60 * x * (1 - x) * (1 - 2 * x) / 4.0;
    q.setConstant(p);
    qd.setConstant(v);
    qdd.setConstant(acc);
  });
  for (auto _ : state) {
    const TorqueScaling r = torque_scaling(dynamics, motion);
    benchmark::DoNotOptimize(r.speed_fraction);
  }
}

BENCHMARK(BM_centric)->Arg(6)->Arg(7)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_kdl)->Arg(6)->Arg(7)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_torque_scaling)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);

void print_summary(const SummaryReporter& r) {
  JsonObject json;
  for (const auto& [name, dof] : {std::pair{"ur10e", 6}, std::pair{"iiwa14", 7}}) {
    const std::string arg = std::to_string(dof);
    const double ours = r.ns("BM_centric/" + arg + "/repeats:5"), theirs = r.ns("BM_kdl/" + arg + "/repeats:5");
    json.object(name, JsonObject()
                          .number("centric_ns", ours, 1)
                          .number("kdl_ns", theirs, 1)
                          .number("kdl_over_centric", ours > 0 ? theirs / ours : -1.0, 2));
  }
  json.number("torque_scaling_2s_ms", r.ns("BM_torque_scaling/repeats:3") * 1e-6, 3);
  json.print();
}

}  // namespace

int main(int argc, char** argv) {
  bool summary = false;
  const auto args = centric::bench::benchmark_arguments(argc, argv, [&](int i) {
    if (std::strcmp(argv[i], "--summary") != 0) return false;
    summary = true;
    return true;
  });
  if (!centric::bench::initialize(args)) return 1;
  centric::bench::run(summary, [](const SummaryReporter& r) { print_summary(r); });
  return 0;
}
