#include "models/arm/ode_articulated_arm.hpp"

#include <ode/ode.h>

#include <Eigen/Eigenvalues>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace bcisim::arm {

namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

Eigen::Vector3d to_eigen(const dReal* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

Eigen::Matrix3d rotation_of(dBodyID b) {
  const dReal* r = dBodyGetRotation(b);   // row-major 3x4
  Eigen::Matrix3d m;
  m << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  return m;
}

bool is_descendant(const RobotDescription& robot, std::size_t link, std::size_t ancestor) {
  while (true) {
    if (link == ancestor) return true;
    const auto& pj = robot.links[link].parent_joint;
    if (!pj) return false;
    link = robot.joints[*pj].parent_link;
  }
}

// Length of the kinematic path from `ancestor`'s frame origin to `link`'s frame origin: the sum
// of the joint origin offsets on the way, which no joint motion can change.
double path_length_m(const RobotDescription& robot, std::size_t link, std::size_t ancestor) {
  double length = 0.0;
  while (link != ancestor) {
    const JointDescription& j = robot.joints[*robot.links[link].parent_joint];
    length += j.origin.translation().norm();
    link = j.parent_link;
  }
  return length;
}

// The state dWorldStep changes, kept to undo a step that diverged.
struct BodySnapshot {
  std::array<dReal, 3> position{};
  std::array<dReal, 4> quaternion{};
  std::array<dReal, 3> linear_velocity{};
  std::array<dReal, 3> angular_velocity{};
};

BodySnapshot snapshot(dBodyID b) {
  BodySnapshot s;
  const dReal* p = dBodyGetPosition(b);
  const dReal* q = dBodyGetQuaternion(b);
  const dReal* v = dBodyGetLinearVel(b);
  const dReal* w = dBodyGetAngularVel(b);
  for (int k = 0; k < 3; ++k) {
    s.position[k] = p[k];
    s.linear_velocity[k] = v[k];
    s.angular_velocity[k] = w[k];
  }
  for (int k = 0; k < 4; ++k) s.quaternion[k] = q[k];
  return s;
}

void restore(dBodyID b, const BodySnapshot& s) {
  dBodySetPosition(b, s.position[0], s.position[1], s.position[2]);
  dBodySetQuaternion(b, s.quaternion.data());
  dBodySetLinearVel(b, s.linear_velocity[0], s.linear_velocity[1], s.linear_velocity[2]);
  dBodySetAngularVel(b, s.angular_velocity[0], s.angular_velocity[1], s.angular_velocity[2]);
}

}  // namespace

OdeArticulatedArm::OdeArticulatedArm(RobotDescription robot, const Options& options)
    : robot_(std::move(robot)), options_(options) {}

OdeArticulatedArm::~OdeArticulatedArm() = default;

OrError<std::unique_ptr<OdeArticulatedArm>> OdeArticulatedArm::build(
    const RobotDescription& robot, std::span<const double> initial_positions_rad,
    const Options& options) {
  using Result = OrError<std::unique_ptr<OdeArticulatedArm>>;
  const std::string where = robot.source_path + ": ";
  if (initial_positions_rad.size() != robot.joints.size())
    return Result::failure(where + "one initial position per joint is needed");
  for (double q : initial_positions_rad)
    if (!std::isfinite(q)) return Result::failure(where + "initial joint positions must be finite");
  if (!std::isfinite(options.gravity_m_s2) || !std::isfinite(options.erp) ||
      !std::isfinite(options.cfm) || options.erp < 0.0 || options.erp > 1.0 || options.cfm < 0.0)
    return Result::failure(where + "invalid ODE options (gravity, ERP in [0, 1], CFM >= 0)");

  std::unique_ptr<OdeArticulatedArm> arm(new OdeArticulatedArm(robot, options));
  OdeArticulatedArm& a = *arm;
  if (!a.library_.ok()) return Result::failure("ODE initialisation (dInitODE2) failed");
  if (auto why = a.create_world(options)) return Result::failure(*why);
  if (auto why = a.create_bodies(initial_positions_rad)) return Result::failure(*why);
  if (auto why = a.create_hinges(initial_positions_rad)) return Result::failure(*why);
  return Result::success(std::move(arm));
}

std::optional<std::string> OdeArticulatedArm::create_world(const Options& options) {
  world_.reset(dWorldCreate());
  if (!world_) return "dWorldCreate failed";
  dWorldID world = world_.get();
  dWorldSetGravity(world, 0.0, 0.0, -options.gravity_m_s2);
  dWorldSetERP(world, options.erp);
  dWorldSetCFM(world, options.cfm);
  return std::nullopt;
}

// One ODE body per rigid group (links joined by fixed joints), at the group's centre of mass.
std::optional<std::string> OdeArticulatedArm::create_bodies(std::span<const double> initial_positions_rad) {
  const RobotDescription& r = robot_;
  const std::string where = r.source_path + ": ";
  initial_link_poses_ = link_poses(r, initial_positions_rad);
  const std::vector<RigidGroup> groups = rigid_groups(r);
  body_of_link_.assign(r.links.size(), kNone);
  group_root_of_link_.assign(r.links.size(), 0);
  link_in_group_root_.assign(r.links.size(), Eigen::Isometry3d::Identity());
  dWorldID world = world_.get();
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const RigidGroup& group = groups[g];
    const Eigen::Isometry3d& root_pose = initial_link_poses_[group.root_link];
    for (std::size_t l : group.links) {
      group_root_of_link_[l] = group.root_link;
      link_in_group_root_[l] = root_pose.inverse() * initial_link_poses_[l];
    }
    if (g == 0) continue;   // the root group is the world: no body
    const std::string& name = r.links[group.root_link].name;
    const JointDescription& moved_by = r.joints[*r.links[group.root_link].parent_joint];
    if (!group.mass)
      return where + "link " + name + " is moved by joint " + moved_by.name +
             " but has no mass (give it an <inertial> or a closed geometry)";
    if (auto why = check_physical(*group.mass)) return where + "link " + name + ": " + *why;
    const MassProperties& m = *group.mass;
    dMass mass;
    dMassSetZero(&mass);
    const Eigen::Matrix3d& i = m.inertia_kg_m2;
    // ODE wants the COM at the body origin: the body frame is the group root's link frame
    // moved to the COM (same axes).
    dMassSetParameters(&mass, m.mass_kg, 0.0, 0.0, 0.0, i(0, 0), i(1, 1), i(2, 2), i(0, 1),
                       i(0, 2), i(1, 2));
    if (dMassCheck(&mass) == 0) return where + "link " + name + ": ODE rejects its mass properties";
    Body body;
    body.handle.reset(dBodyCreate(world));
    if (!body.handle) return std::string("dBodyCreate failed");
    body.mass_kg = m.mass_kg;
    body.inertia_kg_m2 = i;
    body.com_in_root_m = m.com_m;
    dBodyID b = body.handle.get();
    dBodySetMass(b, &mass);
    const Eigen::Vector3d com_world = root_pose * m.com_m;
    dBodySetPosition(b, com_world.x(), com_world.y(), com_world.z());
    dMatrix3 rot;
    const Eigen::Matrix3d rr = root_pose.linear();
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) rot[4 * row + col] = rr(row, col);
      rot[4 * row + 3] = 0.0;
    }
    dBodySetRotation(b, rot);
    for (std::size_t l : group.links) body_of_link_[l] = bodies_.size();
    bodies_.push_back(std::move(body));
  }
  return std::nullopt;
}

// One ODE hinge per moving joint, with the bound on the inertia it drives.
std::optional<std::string> OdeArticulatedArm::create_hinges(std::span<const double> initial_positions_rad) {
  const RobotDescription& r = robot_;
  dWorldID world = world_.get();
  hinge_of_joint_.assign(r.joints.size(), kNone);
  for (std::size_t j = 0; j < r.joints.size(); ++j) {
    const JointDescription& jd = r.joints[j];
    if (!jd.moves()) continue;
    Hinge h;
    h.joint = j;
    h.child_body = body_of_link_[jd.child_link];
    const std::size_t parent_body = body_of_link_[jd.parent_link];
    h.position_rad = initial_positions_rad[j];
    h.target_rad = h.position_rad;
    h.handle.reset(dJointCreateHinge(world, nullptr));
    if (!h.handle) return std::string("dJointCreateHinge failed");
    dJointID hj = h.handle.get();
    // body1 = child, body2 = parent (0 = the world): ODE's hinge angle and rate are then those of
    // the child relative to the parent about +axis, the URDF's convention.
    dJointAttach(hj, bodies_[h.child_body].handle.get(), parent_body == kNone ? nullptr : bodies_[parent_body].handle.get());
    const Eigen::Isometry3d& child_pose = initial_link_poses_[jd.child_link];
    const Eigen::Vector3d anchor = child_pose.translation();
    const Eigen::Vector3d axis = child_pose.linear() * jd.axis;
    dJointSetHingeAnchor(hj, anchor.x(), anchor.y(), anchor.z());
    dJointSetHingeAxis(hj, axis.x(), axis.y(), axis.z());   // sets ODE's zero angle: now
    dJointSetHingeParam(hj, dParamFMax, dInfinity);
    dJointSetHingeParam(hj, dParamVel, 0.0);
    h.feedback = std::make_unique<dJointFeedback>();
    dJointSetFeedback(hj, h.feedback.get());
    h.ode_angle_rad = dJointGetHingeAngle(hj);

    for (std::size_t l = 0; l < r.links.size(); ++l) {
      const bool starts_body = body_of_link_[l] != kNone && group_root_of_link_[l] == l;
      if (!starts_body || !is_descendant(r, l, jd.child_link)) continue;
      const std::size_t bi = body_of_link_[l];
      h.distal_bodies.push_back(bi);
      const Body& body = bodies_[bi];
      const double reach = path_length_m(r, l, jd.child_link) + body.com_in_root_m.norm();
      const double largest_moment = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(body.inertia_kg_m2).eigenvalues()[2];
      h.inertia_bound_kg_m2 += body.mass_kg * reach * reach + largest_moment;
    }
    hinge_of_joint_[j] = hinges_.size();
    hinges_.push_back(std::move(h));
  }
  return std::nullopt;
}

const OdeArticulatedArm::Hinge& OdeArticulatedArm::hinge(std::size_t joint) const {
  return hinges_[hinge_of_joint_[joint]];
}
OdeArticulatedArm::Hinge& OdeArticulatedArm::hinge(std::size_t joint) {
  return hinges_[hinge_of_joint_[joint]];
}

double OdeArticulatedArm::position_rad(std::size_t joint) const {
  return hinge(joint).position_rad;
}

double OdeArticulatedArm::rate_rad_s(std::size_t joint) const { return hinge(joint).rate_rad_s; }

double OdeArticulatedArm::last_step_work_j(std::size_t joint) const { return hinge(joint).work_j; }

double OdeArticulatedArm::drive_torque_n_m(std::size_t joint) const {
  return hinge(joint).torque_n_m;
}

void OdeArticulatedArm::set_target_rad(std::size_t joint, double target_rad) {
  hinge(joint).target_rad = target_rad;
}

double OdeArticulatedArm::inertia_bound_kg_m2(std::size_t joint) const {
  return hinge(joint).inertia_bound_kg_m2;
}

std::optional<std::string> OdeArticulatedArm::step(double h_s) {
  if (!(h_s > 0.0) || !std::isfinite(h_s)) return std::string("ODE step length must be > 0");
  std::vector<BodySnapshot> before;
  before.reserve(bodies_.size());
  for (const Body& b : bodies_) before.push_back(snapshot(b.handle.get()));
  auto undo = [&] {
    for (std::size_t k = 0; k < bodies_.size(); ++k) restore(bodies_[k].handle.get(), before[k]);
  };

  for (Hinge& h : hinges_)
    dJointSetHingeParam(h.handle.get(), dParamVel, (h.target_rad - h.position_rad) / h_s);
  if (dWorldStep(world_.get(), h_s) == 0) {
    undo();
    return std::string("dWorldStep failed (out of memory)");
  }

  struct Reading {
    double ode_angle_rad;
    double position_rad;
    double rate_rad_s;
    double torque_n_m;
  };
  std::vector<Reading> readings;
  readings.reserve(hinges_.size());
  bool finite = true;
  for (const Body& b : bodies_) {
    const dBodyID id = b.handle.get();
    finite = finite && to_eigen(dBodyGetPosition(id)).allFinite() &&
             to_eigen(dBodyGetLinearVel(id)).allFinite() &&
             to_eigen(dBodyGetAngularVel(id)).allFinite();
  }
  for (const Hinge& h : hinges_) {
    dJointID hj = h.handle.get();
    const double angle = dJointGetHingeAngle(hj);
    // Unwrap: ODE reports the angle in (-pi, pi]; one step moves a joint far less than pi.
    const double delta = std::remainder(angle - h.ode_angle_rad, 2.0 * std::numbers::pi);
    dVector3 anchor;
    dVector3 axis;
    dJointGetHingeAnchor(hj, anchor);
    dJointGetHingeAxis(hj, axis);
    // Torque about the axis through the anchor that the joint applied to the child (body 1).
    // The hinge's positional rows act at the anchor, so they drop out of this moment; its two
    // rotational rows are perpendicular to the axis; what remains is the motor row.
    const Eigen::Vector3d c1 = to_eigen(dBodyGetPosition(bodies_[h.child_body].handle.get()));
    const Eigen::Vector3d f1 = to_eigen(h.feedback->f1);
    const Eigen::Vector3d t1 = to_eigen(h.feedback->t1);
    const Eigen::Vector3d a = to_eigen(axis);
    const double torque = a.dot(t1 + (c1 - to_eigen(anchor)).cross(f1));
    const double rate = dJointGetHingeAngleRate(hj);
    readings.push_back({angle, h.position_rad + delta, rate, torque});
    finite = finite && std::isfinite(angle) && std::isfinite(rate) && std::isfinite(torque);
  }
  if (!finite) {
    undo();
    return std::string("ODE step produced a non-finite state");
  }
  for (std::size_t k = 0; k < hinges_.size(); ++k) {
    Hinge& h = hinges_[k];
    const Reading& now = readings[k];
    h.work_j = now.torque_n_m * h_s * 0.5 * (h.rate_rad_s + now.rate_rad_s);
    h.position_rad = now.position_rad;
    h.rate_rad_s = now.rate_rad_s;
    h.ode_angle_rad = now.ode_angle_rad;
    h.torque_n_m = now.torque_n_m;
  }
  return std::nullopt;
}

double OdeArticulatedArm::holding_torque_n_m(std::size_t joint) const {
  const Hinge& h = hinge(joint);
  dVector3 anchor;
  dVector3 axis;
  dJointGetHingeAnchor(h.handle.get(), anchor);
  dJointGetHingeAxis(h.handle.get(), axis);
  const Eigen::Vector3d p = to_eigen(anchor);
  const Eigen::Vector3d g(0.0, 0.0, -options_.gravity_m_s2);
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (std::size_t bi : h.distal_bodies) {
    const Body& b = bodies_[bi];
    const Eigen::Vector3d c = to_eigen(dBodyGetPosition(b.handle.get()));
    moment += (c - p).cross(b.mass_kg * g);
  }
  return -to_eigen(axis).dot(moment);
}

double OdeArticulatedArm::kinetic_energy_j() const {
  double e = 0.0;
  for (const Body& b : bodies_) {
    const dBodyID id = b.handle.get();
    const Eigen::Vector3d v = to_eigen(dBodyGetLinearVel(id));
    const Eigen::Vector3d w = to_eigen(dBodyGetAngularVel(id));
    const Eigen::Matrix3d r = rotation_of(id);
    const Eigen::Matrix3d i_world = r * b.inertia_kg_m2 * r.transpose();
    e += 0.5 * b.mass_kg * v.squaredNorm() + 0.5 * w.dot(i_world * w);
  }
  return e;
}

double OdeArticulatedArm::potential_energy_j() const {
  double e = 0.0;
  for (const Body& b : bodies_)
    e += b.mass_kg * options_.gravity_m_s2 * dBodyGetPosition(b.handle.get())[2];
  return e;
}

Eigen::Isometry3d OdeArticulatedArm::link_pose(std::size_t link) const {
  const std::size_t bi = body_of_link_[link];
  if (bi == kNone) return initial_link_poses_[link];   // welded to the world
  const Body& b = bodies_[bi];
  const dBodyID id = b.handle.get();
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  body.linear() = rotation_of(id);
  body.translation() = to_eigen(dBodyGetPosition(id));
  // Body frame = group root's frame moved to the COM; then the link's place in its group.
  return body * Eigen::Translation3d(-b.com_in_root_m) * link_in_group_root_[link];
}

}  // namespace bcisim::arm
