#include "models/arm/ode_articulated_arm.hpp"

#include <ode/ode.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace bcisim::arm {

namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

// What dWorldStep is given and what it may give back (issue 17, an ODE simulation that
// explodes). ODE does not return a non-finite state: it asserts, and aborts the process, as soon
// as a body's orientation quaternion turns NaN, which an overflowing step makes it do. So a step
// is refused before it is taken when a servo would be asked for a rate beyond kMaxServoRateRadS,
// and undone when it leaves a body turning or moving faster than the bounds below, before a
// next step could overflow; the gravity, whose constraint forces could overflow inside the step,
// is bounded when the world is built. The bounds are far beyond any motor-driven arm (the papers'
// links turn below 10 rad/s; a 24 V Table I motor without a gear, 390 rad/s) and far below where
// double arithmetic on them overflows.
constexpr double kMaxServoRateRadS = 1e4;
constexpr double kMaxBodyRateRadS = 1e4;
constexpr double kMaxBodySpeedMS = 1e4;
constexpr double kMaxGravityMS2 = 1e3;   // about 100 g: nothing on Earth's surface needs more
// A body's centre of mass farther than this from the root is refused: no arm is a kilometre
// long, and ODE's step loses every digit of a body at 1e44 m (its quaternion goes to NaN inside
// dWorldStep: fuzz_urdf_loader, tests/arm/data/far_mesh_link.urdf).
constexpr double kMaxReachM = 1e3;

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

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

using BodySnapshot = OdeArticulatedArm::BodySnapshot;
static_assert(std::is_same_v<dReal, double>, "ODE built in double precision");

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
    : robot_(std::move(robot)), options_(options) {
  welded_ = robot_;
  locked_.assign(robot_.joints.size(), false);
  locked_rad_.assign(robot_.joints.size(), 0.0);
}

OdeArticulatedArm::~OdeArticulatedArm() {
  if (!broken_.empty() && world_ && threading_) {
    // ODE failed inside a step (an OdeError thrown from within dWorldStep): the threading
    // implementation still holds the jobs of that step, and freeing it would trip ODE's own
    // assertion (m_job_list == NULL) in its destructor, i.e. abort(). It is detached from the
    // world and left allocated instead: one small object per such failure, which only an ODE
    // internal error (itself refused by build() where it can be foreseen) produces.
    dWorldSetStepThreadingImplementation(world_.get(), nullptr, nullptr);
    (void)threading_.release();
  }
}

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
  if (std::abs(options.gravity_m_s2) > kMaxGravityMS2)
    return Result::failure(where + "gravity " + number(options.gravity_m_s2) + " m/s^2 is beyond " + number(kMaxGravityMS2) +
                           " m/s^2 (its constraint forces could overflow inside ODE)");

  std::unique_ptr<OdeArticulatedArm> arm(new OdeArticulatedArm(robot, options));
  OdeArticulatedArm& a = *arm;
  for (const std::string& name : options.leveled_joints) {
    const auto j = robot.joint_index(name);
    if (!j || !robot.joints[*j].moves())
      return Result::failure(where + "leveled joint " + name + " is not a moving joint");
    a.leveled_joint_indices_.push_back(*j);
  }
  // At most one leveled joint on a path from the root: a leveled joint's child must not descend
  // from another leveled joint's child (the holding torques assume one linkage per branch).
  for (std::size_t upper : a.leveled_joint_indices_)
    for (std::size_t lower : a.leveled_joint_indices_)
      if (upper != lower && is_descendant(robot, robot.joints[lower].child_link,
                                          robot.joints[upper].child_link))
        return Result::failure(where + "leveled joint " + robot.joints[lower].name +
                               " is below leveled joint " + robot.joints[upper].name +
                               " (at most one on any path from the root)");
  for (const std::string& name : options.locked_joints) {
    const auto j = robot.joint_index(name);
    if (!j || !robot.joints[*j].moves())
      return Result::failure(where + "locked joint " + name + " is not a moving joint");
    if (!a.leveled_joint_indices_.empty())
      return Result::failure(where + "locked joint " + name + ": an arm with leveled joints locks none");
    // The child frame is origin * R(axis, q): at the lock, a fixed joint with that origin.
    JointDescription& welded = a.welded_.joints[*j];
    welded.origin = welded.origin * Eigen::AngleAxisd(initial_positions_rad[*j], welded.axis);
    welded.kind = JointKind::kFixed;
    a.locked_[*j] = true;
    a.locked_rad_[*j] = initial_positions_rad[*j];
  }
  if (!a.library_.ok()) return Result::failure("ODE initialisation (dInitODE2) failed");
  try {
    if (auto why = a.create_world(options)) return Result::failure(*why);
    if (auto why = a.create_bodies(initial_positions_rad)) return Result::failure(*why);
    if (auto why = a.create_hinges(initial_positions_rad)) return Result::failure(*why);
  } catch (const OdeError& e) {
    return Result::failure(where + "ODE refused the arm: " + e.what());
  }
  return Result::success(std::move(arm));
}

std::optional<std::string> OdeArticulatedArm::create_world(const Options& options) {
  world_.reset(dWorldCreate());
  if (!world_) return "dWorldCreate failed";
  dWorldID world = world_.get();
  // Without one of its own, a world steps through ODE's process-wide default threading
  // implementation, whose job list is not guarded (it aborts when two threads step two worlds,
  // as subjects simulated side by side do: engine/run/parallel.hpp). A self-threaded
  // implementation per world runs the step in the calling thread, as the default does.
  threading_.reset(dThreadingAllocateSelfThreadedImplementation());
  if (!threading_) return "dThreadingAllocateSelfThreadedImplementation failed";
  dWorldSetStepThreadingImplementation(world, dThreadingImplementationGetFunctions(threading_.get()), threading_.get());
  dWorldSetGravity(world, 0.0, 0.0, -options.gravity_m_s2);
  dWorldSetERP(world, options.erp);
  dWorldSetCFM(world, options.cfm);
  return std::nullopt;
}

// One ODE body per rigid group (links joined by fixed joints), at the group's centre of mass.
std::optional<std::string> OdeArticulatedArm::create_bodies(std::span<const double> initial_positions_rad) {
  const RobotDescription& r = welded_;
  const std::string where = r.source_path + ": ";
  initial_link_poses_ = link_poses(r, initial_positions_rad, leveled_joint_indices_);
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
    if (!(com_world.norm() <= kMaxReachM))
      return where + "link " + name + ": its centre of mass is " + number(com_world.norm()) + " m from the root, beyond " + number(kMaxReachM) +
             " m (not an arm ODE can step)";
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
  const RobotDescription& r = welded_;   // locked joints are fixed there: no hinge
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
    h.leveled = std::find(leveled_joint_indices_.begin(), leveled_joint_indices_.end(), j) !=
                leveled_joint_indices_.end();
    if (h.leveled) {
      if (auto why = create_leveled(h, jd, parent_body)) return why;
      add_distal_bodies(h, jd);
      hinge_of_joint_[j] = hinges_.size();
      hinges_.push_back(std::move(h));
      continue;
    }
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
    add_distal_bodies(h, jd);
    hinge_of_joint_[j] = hinges_.size();
    hinges_.push_back(std::move(h));
  }
  leveling_hinge_of_body_.assign(bodies_.size(), kNone);
  for (std::size_t k = 0; k < hinges_.size(); ++k)
    if (hinges_[k].leveled)
      for (std::size_t bi : hinges_[k].distal_bodies) leveling_hinge_of_body_[bi] = k;
  return std::nullopt;
}

// The bodies a joint moves, and the bound on their inertia about its axis. For a leveled joint
// the bound is also valid for the joints above it: the path length through the anchor bounds
// the distance of a leveled body's COM from any axis above, and its own rotation (about the
// world axis only) cannot exceed its largest principal moment.
void OdeArticulatedArm::add_distal_bodies(Hinge& h, const JointDescription& jd) {
  const RobotDescription& r = robot_;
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
}

// A leveled joint (header): ball joint child-parent at the anchor, angular motor child-world
// with the two tilt rows and the drive row, all three axes fixed in the world.
std::optional<std::string> OdeArticulatedArm::create_leveled(Hinge& h, const JointDescription& jd,
                                                             std::size_t parent_body) {
  const RobotDescription& r = robot_;
  dWorldID world = world_.get();
  const std::vector<double> zeros(r.joints.size(), 0.0);
  const Eigen::Matrix3d zero_rotation =
      link_poses(r, zeros, leveled_joint_indices_)[jd.child_link].linear();
  h.world_axis = (zero_rotation * jd.axis).normalized();
  h.tilt_axis_1 = h.world_axis.unitOrthogonal();
  h.tilt_axis_2 = h.world_axis.cross(h.tilt_axis_1);
  h.zero_rotation = zero_rotation;
  dBodyID child = bodies_[h.child_body].handle.get();
  h.handle.reset(dJointCreateBall(world, nullptr));
  if (!h.handle) return std::string("dJointCreateBall failed");
  dJointAttach(h.handle.get(), child,
               parent_body == kNone ? nullptr : bodies_[parent_body].handle.get());
  const Eigen::Vector3d anchor = initial_link_poses_[jd.child_link].translation();
  dJointSetBallAnchor(h.handle.get(), anchor.x(), anchor.y(), anchor.z());
  h.level_motor.reset(dJointCreateAMotor(world, nullptr));
  if (!h.level_motor) return std::string("dJointCreateAMotor failed");
  dJointID m = h.level_motor.get();
  dJointAttach(m, child, nullptr);   // body 2 = the world: the linkage's ground is the base
  dJointSetAMotorMode(m, dAMotorUser);
  dJointSetAMotorNumAxes(m, 3);
  const Eigen::Vector3d axes[3] = {h.tilt_axis_1, h.tilt_axis_2, h.world_axis};
  for (int k = 0; k < 3; ++k)
    dJointSetAMotorAxis(m, k, 0, axes[k].x(), axes[k].y(), axes[k].z());   // rel 0: world
  dJointSetAMotorParam(m, dParamFMax, dInfinity);
  dJointSetAMotorParam(m, dParamFMax2, dInfinity);
  dJointSetAMotorParam(m, dParamFMax3, dInfinity);
  dJointSetAMotorParam(m, dParamVel, 0.0);
  dJointSetAMotorParam(m, dParamVel2, 0.0);
  dJointSetAMotorParam(m, dParamVel3, 0.0);
  h.feedback = std::make_unique<dJointFeedback>();
  dJointSetFeedback(m, h.feedback.get());
  h.ode_angle_rad = leveled_angle_rad(h, child);
  return std::nullopt;
}

double OdeArticulatedArm::leveled_angle_rad(const Hinge& h, dxBody* child) {
  // The child's rotation relative to its zero pose is a turn about the world axis (plus the
  // tilt error, ~1e-12 rad): its angle from what it does to a vector perpendicular to the axis.
  const Eigen::Matrix3d turn = rotation_of(child) * h.zero_rotation.transpose();
  const Eigen::Vector3d u = h.tilt_axis_1;
  const Eigen::Vector3d v = turn * u;
  return std::atan2(h.world_axis.dot(u.cross(v)), u.dot(v));
}

double OdeArticulatedArm::leveled_rate_rad_s(const Hinge& h, dxBody* child) {
  return h.world_axis.dot(to_eigen(dBodyGetAngularVel(child)));
}

Eigen::Vector3d OdeArticulatedArm::anchor_m(const Hinge& h) const {
  dVector3 anchor;
  if (h.leveled)
    dJointGetBallAnchor(h.handle.get(), anchor);
  else
    dJointGetHingeAnchor(h.handle.get(), anchor);
  return to_eigen(anchor);
}

Eigen::Vector3d OdeArticulatedArm::axis_world(const Hinge& h) const {
  if (h.leveled) return h.world_axis;
  dVector3 axis;
  dJointGetHingeAxis(h.handle.get(), axis);
  return to_eigen(axis);
}

const OdeArticulatedArm::Hinge& OdeArticulatedArm::hinge(std::size_t joint) const {
  return hinges_[hinge_of_joint_[joint]];
}
OdeArticulatedArm::Hinge& OdeArticulatedArm::hinge(std::size_t joint) {
  return hinges_[hinge_of_joint_[joint]];
}

double OdeArticulatedArm::position_rad(std::size_t joint) const {
  return locked_[joint] ? locked_rad_[joint] : hinge(joint).position_rad;
}

double OdeArticulatedArm::rate_rad_s(std::size_t joint) const {
  return locked_[joint] ? 0.0 : hinge(joint).rate_rad_s;
}

double OdeArticulatedArm::last_step_work_j(std::size_t joint) const {
  return locked_[joint] ? 0.0 : hinge(joint).work_j;
}

double OdeArticulatedArm::drive_torque_n_m(std::size_t joint) const {
  return locked_[joint] ? locked_holding_torque_n_m(joint) : hinge(joint).torque_n_m;
}

void OdeArticulatedArm::set_target_rad(std::size_t joint, double target_rad) {
  if (locked_[joint]) return;   // welded at its lock angle
  hinge(joint).target_rad = target_rad;
}

double OdeArticulatedArm::inertia_bound_kg_m2(std::size_t joint) const {
  if (locked_[joint]) throw std::logic_error("OdeArticulatedArm::inertia_bound_kg_m2: joint " + robot_.joints[joint].name + " is locked");
  return hinge(joint).inertia_bound_kg_m2;
}

std::optional<std::string> OdeArticulatedArm::step(double h_s) {
  if (!broken_.empty()) return broken_;
  if (!(h_s > 0.0) || !std::isfinite(h_s)) return std::string("ODE step length must be > 0");
  // Refused before anything changes: a servo rate ODE cannot step (see kMaxServoRateRadS).
  for (const Hinge& h : hinges_) {
    const double rate = (h.target_rad - h.position_rad) / h_s;
    if (!(std::abs(rate) <= kMaxServoRateRadS))
      return "joint " + robot_.joints[h.joint].name + " exploded: its servo was asked for " + number(rate) + " rad/s (target " +
             number(h.target_rad) + " rad), beyond " + number(kMaxServoRateRadS) + " rad/s";
  }
  std::vector<BodySnapshot>& before = step_snapshots_;   // members: no allocation per step
  before.clear();
  for (const Body& b : bodies_) before.push_back(snapshot(b.handle.get()));
  auto undo = [&] {
    for (std::size_t k = 0; k < bodies_.size(); ++k) restore(bodies_[k].handle.get(), before[k]);
  };

  for (Hinge& h : hinges_) {
    if (!h.leveled) {
      dJointSetHingeParam(h.handle.get(), dParamVel, (h.target_rad - h.position_rad) / h_s);
      continue;
    }
    // Tilt rows: the rotation vector that brings the child's axis back onto the world axis,
    // over one step; drive row: the servo of a hinge.
    const Eigen::Matrix3d turn =
        rotation_of(bodies_[h.child_body].handle.get()) * h.zero_rotation.transpose();
    const Eigen::Vector3d tilt = (turn * h.world_axis).cross(h.world_axis);
    dJointID m = h.level_motor.get();
    dJointSetAMotorParam(m, dParamVel, h.tilt_axis_1.dot(tilt) / h_s);
    dJointSetAMotorParam(m, dParamVel2, h.tilt_axis_2.dot(tilt) / h_s);
    dJointSetAMotorParam(m, dParamVel3, (h.target_rad - h.position_rad) / h_s);
  }
  try {
    if (dWorldStep(world_.get(), h_s) == 0) {
      undo();
      return std::string("dWorldStep failed (out of memory)");
    }
  } catch (const OdeError& e) {
    // ODE stopped inside the step (e.g. a quaternion it could not normalise: the bodies' state
    // overflowed within the step): the world is left mid-step, so this arm steps no more.
    broken_ = std::string("ODE step failed: ") + e.what();
    return broken_;
  }

  std::vector<Reading>& readings = step_readings_;
  readings.clear();
  bool finite = true;
  double fastest_rad_s = 0.0, fastest_m_s = 0.0;
  for (const Body& b : bodies_) {
    const dBodyID id = b.handle.get();
    finite = finite && to_eigen(dBodyGetPosition(id)).allFinite() &&
             to_eigen(dBodyGetLinearVel(id)).allFinite() &&
             to_eigen(dBodyGetAngularVel(id)).allFinite();
    fastest_rad_s = std::max(fastest_rad_s, to_eigen(dBodyGetAngularVel(id)).norm());
    fastest_m_s = std::max(fastest_m_s, to_eigen(dBodyGetLinearVel(id)).norm());
  }
  if (finite && (fastest_rad_s > kMaxBodyRateRadS || fastest_m_s > kMaxBodySpeedMS)) {
    undo();
    return "ODE step exploded: a body reached " + number(fastest_rad_s) + " rad/s and " + number(fastest_m_s) + " m/s, beyond " +
           number(kMaxBodyRateRadS) + " rad/s or " + number(kMaxBodySpeedMS) + " m/s";
  }
  for (const Hinge& h : hinges_) {
    dJointID hj = h.handle.get();
    dBodyID child = bodies_[h.child_body].handle.get();
    const double angle = h.leveled ? leveled_angle_rad(h, child) : dJointGetHingeAngle(hj);
    // Unwrap: ODE reports the angle in (-pi, pi]; one step moves a joint far less than pi.
    const double delta = std::remainder(angle - h.ode_angle_rad, 2.0 * std::numbers::pi);
    // Torque about the axis through the anchor that the joint applied to the child (body 1).
    // The hinge's positional rows act at the anchor, so they drop out of this moment; its two
    // rotational rows are perpendicular to the axis; what remains is the motor row.
    // A leveled joint's feedback is its angular motor's: torques only (f1 = 0), the tilt rows'
    // perpendicular to the axis.
    const Eigen::Vector3d c1 = to_eigen(dBodyGetPosition(child));
    const Eigen::Vector3d f1 = to_eigen(h.feedback->f1);
    const Eigen::Vector3d t1 = to_eigen(h.feedback->t1);
    const Eigen::Vector3d a = axis_world(h);
    const double torque = a.dot(t1 + (c1 - anchor_m(h)).cross(f1));
    const double rate = h.leveled ? leveled_rate_rad_s(h, child) : dJointGetHingeAngleRate(hj);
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

double OdeArticulatedArm::locked_holding_torque_n_m(std::size_t joint) const {
  // Minus the moment of the weights of the links beyond the joint about its axis; a locked joint
  // may sit inside a body, so the links are summed, not the bodies (no leveled joints here).
  const JointDescription& jd = robot_.joints[joint];
  const Eigen::Isometry3d child = link_pose(jd.child_link);
  const Eigen::Vector3d p = child.translation();
  const Eigen::Vector3d axis = child.linear() * jd.axis;
  const Eigen::Vector3d g(0.0, 0.0, -options_.gravity_m_s2);
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (std::size_t l = 0; l < robot_.links.size(); ++l) {
    const auto& mass = robot_.links[l].mass;
    if (!mass || !is_descendant(robot_, l, jd.child_link)) continue;
    const Eigen::Vector3d c = link_pose(l) * mass->com_m;
    moment += (c - p).cross(mass->mass_kg * g);
  }
  return -axis.dot(moment);
}

double OdeArticulatedArm::holding_torque_n_m(std::size_t joint) const {
  if (locked_[joint]) return locked_holding_torque_n_m(joint);
  const Hinge& h = hinge(joint);
  const Eigen::Vector3d p = anchor_m(h);
  const Eigen::Vector3d g(0.0, 0.0, -options_.gravity_m_s2);
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (std::size_t bi : h.distal_bodies) {
    const Body& b = bodies_[bi];
    // Beyond a leveled joint below this one, the weight reaches this joint through the
    // leveled anchor; its moment about the anchor goes to the leveling linkage (header).
    const std::size_t lh = leveling_hinge_of_body_[bi];
    const bool through_linkage = lh != kNone && &hinges_[lh] != &h;
    const Eigen::Vector3d c = through_linkage ? anchor_m(hinges_[lh])
                                              : to_eigen(dBodyGetPosition(b.handle.get()));
    moment += (c - p).cross(b.mass_kg * g);
  }
  return -axis_world(h).dot(moment);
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
