// UR5e kinematics (standard DH: T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i)), analytic IK, fixed
// gripper/camera links and collision shapes. The URDF mirrors the numbers below.
#include "retrieval_core/ur5e_model.h"

#include "retrieval_core/gripper.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace retrieval_core {

namespace {

constexpr double kD[kNumJoints] = {UR5eModel::kD1, 0.0, 0.0, UR5eModel::kD4, UR5eModel::kD5, UR5eModel::kD6};
constexpr double kA[kNumJoints] = {0.0, UR5eModel::kA2, UR5eModel::kA3, 0.0, 0.0, 0.0};
constexpr double kAlpha[kNumJoints] = {M_PI / 2, 0.0, 0.0, M_PI / 2, -M_PI / 2, 0.0};

// acos/asin arguments slightly outside [-1, 1] from rounding are clamped; beyond this they mean "no solution".
constexpr double kDomainTolerance = 1e-10;

Eigen::Isometry3d rotZ(double angle) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

// The constant part of DH link i: Tz(d) Tx(a) Rx(alpha).
Eigen::Isometry3d fixedPart(int i) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(kA[i], 0.0, kD[i]);
  t.linear() = Eigen::AngleAxisd(kAlpha[i], Eigen::Vector3d::UnitX()).toRotationMatrix();
  return t;
}

Eigen::Isometry3d dhLink(int i, double q) { return rotZ(q) * fixedPart(i); }

bool clampedDomain(double& v) {
  if (std::abs(v) > 1.0 + kDomainTolerance || !std::isfinite(v)) return false;
  v = std::max(-1.0, std::min(1.0, v));
  return true;
}

Eigen::Isometry3d makePose(const Eigen::Vector3d& xyz, const Eigen::Matrix3d& rotation) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = xyz;
  t.linear() = rotation;
  return t;
}

// Rotation taking the local z axis onto `axis` (a coordinate axis of the link frame).
Eigen::Matrix3d zOnto(char axis) {
  if (axis == 'x') return Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  if (axis == 'y') return Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return Eigen::Matrix3d::Identity();
}

LinkShape capsule(const std::string& link, int frame, const Eigen::Vector3d& centre, char axis, double length,
                  double radius) {
  LinkShape s;
  s.link = link;
  s.frame = frame;
  s.type = LinkShape::Type::kCapsule;
  s.local = makePose(centre, zOnto(axis));
  s.length = length;
  s.radius = radius;
  return s;
}

LinkShape box(const std::string& link, int frame, const Eigen::Vector3d& centre, const Eigen::Vector3d& size) {
  LinkShape s;
  s.link = link;
  s.frame = frame;
  s.type = LinkShape::Type::kBox;
  s.local = makePose(centre, Eigen::Matrix3d::Identity());
  s.box_size = size;
  return s;
}

}  // namespace

const std::array<std::string, kNumJoints>& UR5eModel::jointNames() {
  static const std::array<std::string, kNumJoints> names = {"shoulder_pan_joint", "shoulder_lift_joint",
                                                            "elbow_joint",        "wrist_1_joint",
                                                            "wrist_2_joint",      "wrist_3_joint"};
  return names;
}

bool UR5eModel::jointsFromNamed(const std::vector<std::string>& names, const std::vector<double>& positions,
                                JointVector* q) {
  if (names.size() != positions.size()) return false;
  for (int j = 0; j < kNumJoints; ++j) {
    const auto it = std::find(names.begin(), names.end(), jointNames()[j]);
    if (it == names.end() || !std::isfinite(positions[it - names.begin()])) return false;
    (*q)[j] = positions[it - names.begin()];
  }
  return true;
}

UR5eModel::UR5eModel() {
  // UR5e data sheet: every joint +-360 deg, 180 deg/s.
  limits_.lower = JointVector::Constant(-2.0 * M_PI);
  limits_.upper = JointVector::Constant(2.0 * M_PI);
  limits_.max_velocity = JointVector::Constant(M_PI);

  // Gripper TCP between the fingertips, 0.15 m along the flange axis; jaws close along tool0 y.
  tool0_to_grasp_ = makePose(Eigen::Vector3d(0.0, 0.0, Gripper2F85::kTcpFromFlange), Eigen::Matrix3d::Identity());

  // Camera above the gripper (tool0 +x), looking along tool0 +z. camera_link: x = tool z,
  // y = -tool y, z = tool x. Optical frame: z = tool z, x = tool y, y = -tool x, so with tool0 x
  // pointing up the image is upright.
  Eigen::Matrix3d camera_rotation;
  camera_rotation.col(0) = Eigen::Vector3d::UnitZ();
  camera_rotation.col(1) = -Eigen::Vector3d::UnitY();
  camera_rotation.col(2) = Eigen::Vector3d::UnitX();
  tool0_to_camera_ = makePose(Eigen::Vector3d(0.11, 0.0, 0.08), camera_rotation);
  Eigen::Matrix3d optical_rotation;  // camera_link -> optical: rpy (-pi/2, 0, -pi/2)
  optical_rotation.col(0) = -Eigen::Vector3d::UnitY();
  optical_rotation.col(1) = -Eigen::Vector3d::UnitZ();
  optical_rotation.col(2) = Eigen::Vector3d::UnitX();
  tool0_to_optical_ = tool0_to_camera_ * makePose(Eigen::Vector3d::Zero(), optical_rotation);

  // Collision shapes in the DH frames (frames()[i]). Offsets along the parallel joint axes follow
  // the real arm: upper arm 0.138 m, forearm 0.007 m, wrist 1 at d4 = 0.1333 m.
  shapes_.push_back(capsule("base_link", 0, {0.0, 0.0, 0.05}, 'z', 0.06, 0.065));
  shapes_.push_back(capsule("shoulder_link", 1, {0.0, 0.0, 0.07}, 'z', 0.14, 0.06));
  shapes_.push_back(capsule("upper_arm_link", 2, {-kA2 / 2, 0.0, 0.138}, 'x', -kA2, 0.055));
  shapes_.push_back(capsule("upper_arm_link", 2, {0.0, 0.0, 0.07}, 'z', 0.13, 0.05));
  shapes_.push_back(capsule("forearm_link", 3, {-kA3 / 2, 0.0, 0.007}, 'x', -kA3, 0.045));
  shapes_.push_back(capsule("wrist_1_link", 4, {0.0, -0.07, 0.0}, 'y', 0.11, 0.045));
  shapes_.push_back(capsule("wrist_2_link", 5, {0.0, 0.05, 0.0}, 'y', 0.09, 0.045));
  shapes_.push_back(capsule("wrist_3_link", 6, {0.0, 0.0, -0.05}, 'z', 0.06, 0.045));
  // The 2F-85 (gripper.h) with the jaws fully open: the body (palm and finger linkages) from the
  // flange to kPalmBehindTcp behind the TCP, then the two finger pads either side of the TCP.
  using G = Gripper2F85;
  const double palm = G::kTcpFromFlange - G::kPalmBehindTcp;
  shapes_.push_back(box("tool0", 6, {0.0, 0.0, 0.5 * palm}, {0.075, 0.13, palm}));
  const double finger_y = 0.5 * G::kStroke + 0.5 * G::kPadThickness;
  const double pad_z = G::kTcpFromFlange + 0.5 * (G::kPadTip - G::kPadBack), pad_length = G::kPadBack + G::kPadTip;
  shapes_.push_back(box("tool0", 6, {0.0, finger_y, pad_z}, {G::kPadWidth, G::kPadThickness, pad_length}));
  shapes_.push_back(box("tool0", 6, {0.0, -finger_y, pad_z}, {G::kPadWidth, G::kPadThickness, pad_length}));
  // Camera body (lens plane at the camera_link origin) and its bracket on the gripper body.
  shapes_.push_back(box("camera_link", 6, {0.11, 0.0, 0.0675}, {0.025, 0.09, 0.025}));
  shapes_.push_back(box("camera_link", 6, {0.0725, 0.0, 0.045}, {0.07, 0.03, 0.01}));
}

std::array<Eigen::Isometry3d, kNumJoints + 1> UR5eModel::frames(const JointVector& q) const {
  std::array<Eigen::Isometry3d, kNumJoints + 1> out;
  out[0] = Eigen::Isometry3d::Identity();
  for (int i = 0; i < kNumJoints; ++i) out[i + 1] = out[i] * dhLink(i, q[i]);
  return out;
}

Eigen::Isometry3d UR5eModel::forward(const JointVector& q) const { return frames(q)[kNumJoints]; }

bool UR5eModel::withinLimits(const JointVector& q) const {
  for (int i = 0; i < kNumJoints; ++i) {
    if (!std::isfinite(q[i]) || q[i] < limits_.lower[i] || q[i] > limits_.upper[i]) return false;
  }
  return true;
}

std::vector<JointVector> UR5eModel::inverse(const Eigen::Isometry3d& pose, const JointVector& seed) const {
  std::vector<JointVector> solutions;
  if (!pose.matrix().allFinite()) return solutions;
  const Eigen::Matrix3d r06 = pose.linear();
  const Eigen::Vector3d p06 = pose.translation();
  // Wrist centre (frame 5 origin). Its offset along the parallel joint-2..4 axes, z1 = (s1, -c1, 0), is d4.
  const Eigen::Vector3d p05 = p06 - kD6 * r06.col(2);
  const double radial = std::hypot(p05.x(), p05.y());
  if (radial < 1e-12) return solutions;
  double s = kD4 / radial;
  if (!clampedDomain(s)) return solutions;
  const double phi = std::atan2(p05.y(), p05.x());
  const double q1_candidates[2] = {phi + std::asin(s), phi + M_PI - std::asin(s)};

  for (double q1 : q1_candidates) {
    const double s1 = std::sin(q1), c1 = std::cos(q1);
    const Eigen::Vector3d z1(s1, -c1, 0.0);
    // z6 . z1 = cos(q5) (z1 is y4, z6 = z5 = (-s5, c5, 0) in frame 4).
    double c5 = (p06.dot(z1) - kD4) / kD6;
    if (!clampedDomain(c5)) continue;
    const double q5_abs = std::acos(c5);
    for (double q5 : {q5_abs, -q5_abs}) {
      if (q5_abs == 0.0 && q5 < 0.0) continue;  // both signs give the same solution
      const double s5 = std::sin(q5);
      // z1 in frame 6 is (s5 c6, -s5 s6, c5); at the wrist singularity (s5 = 0) q6 is free: keep the seed's.
      const Eigen::Vector3d v = r06.transpose() * z1;
      const double q6 = std::abs(s5) < 1e-12 ? seed[5] : std::atan2(-v.y() / s5, v.x() / s5);
      // Frame 4 in frame 1: the planar 3R chain of joints 2-4.
      const Eigen::Isometry3d t14 =
          dhLink(0, q1).inverse() * pose * dhLink(5, q6).inverse() * dhLink(4, q5).inverse();
      const double px = t14.translation().x(), py = t14.translation().y();
      double c3 = (px * px + py * py - kA2 * kA2 - kA3 * kA3) / (2.0 * kA2 * kA3);
      if (!clampedDomain(c3)) continue;
      const double q3_abs = std::acos(c3);
      for (double q3 : {q3_abs, -q3_abs}) {
        if (q3_abs == 0.0 && q3 < 0.0) continue;
        const double q2 = std::atan2(py, px) - std::atan2(kA3 * std::sin(q3), kA2 + kA3 * std::cos(q3));
        const double q234 = std::atan2(t14.linear()(1, 0), t14.linear()(0, 0));
        JointVector q;
        q << q1, q2, q3, q234 - q2 - q3, q5, q6;
        // Pick, per joint, the representative q + 2k*pi inside the limits nearest to the seed.
        bool valid = true;
        for (int j = 0; j < kNumJoints && valid; ++j) {
          double best = std::numeric_limits<double>::quiet_NaN();
          const double base = std::remainder(q[j], 2.0 * M_PI);
          for (int k = -2; k <= 2; ++k) {
            const double candidate = base + 2.0 * M_PI * k;
            if (candidate < limits_.lower[j] || candidate > limits_.upper[j]) continue;
            if (std::isnan(best) || std::abs(candidate - seed[j]) < std::abs(best - seed[j])) best = candidate;
          }
          valid = !std::isnan(best);
          q[j] = best;
        }
        if (valid) solutions.push_back(q);
      }
    }
  }
  return solutions;
}

std::vector<Eigen::Isometry3d> UR5eModel::shapePoses(const JointVector& q) const {
  const auto f = frames(q);
  std::vector<Eigen::Isometry3d> poses;
  poses.reserve(shapes_.size());
  for (const LinkShape& s : shapes_) poses.push_back(f[s.frame] * s.local);
  return poses;
}

JointVector UR5eModel::homeConfiguration() const {
  // Camera 0.60 m above the base, looking forward 40 deg down, image upright: from there it sees
  // into a cabinet whose opening stands 0.25-0.30 m in front of the base. (A camera level with the
  // opening and on the base's axis would need the wrist centre inside the radius-d4 cylinder
  // around the base axis, which the UR5e cannot reach.)
  const double pitch = 40.0 * M_PI / 180.0;
  Eigen::Matrix3d optical;
  optical.col(0) = -Eigen::Vector3d::UnitY();                                      // image right
  optical.col(1) = Eigen::Vector3d(-std::sin(pitch), 0.0, -std::cos(pitch));       // image down
  optical.col(2) = Eigen::Vector3d(std::cos(pitch), 0.0, -std::sin(pitch));        // view direction
  const Eigen::Isometry3d tool0 =
      makePose(Eigen::Vector3d(0.05, 0.0, 0.60), optical) * tool0_to_optical_.inverse();
  // Elbow up (highest elbow), then the solution with the smallest joint angles.
  JointVector best = JointVector::Zero();
  double best_elbow = -1e9, best_size = 1e9;
  for (const JointVector& q : inverse(tool0)) {
    const double elbow = frames(q)[3].translation().z();
    const double size = q.cwiseAbs().maxCoeff();
    if (elbow > best_elbow + 1e-9 || (elbow > best_elbow - 1e-9 && size < best_size)) {
      best = q;
      best_elbow = elbow;
      best_size = size;
    }
  }
  return best;
}

}  // namespace retrieval_core
