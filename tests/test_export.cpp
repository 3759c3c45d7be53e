// The URDF and MJCF exports of every shipped robot (README.md, Export): URDF parsed by urdfdom and
// checked by check_urdf, MJCF loaded by MuJoCo without errors or warnings, and both with the
// joints of the project's conventions: a steer angle φ_i puts the wheel over the contact point
// C_i = S_i − b u_i of core's kinematics, and ρ̇ > 0 rolls the wheel along +u_i.
#include <gtest/gtest.h>
#include <unistd.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "app/export/mjcf_export.hpp"
#include "app/export/urdf_export.hpp"
#include "app/files/robot_file.hpp"
#include "app/files/world_file.hpp"
#include "core/kinematics/module_kinematics.hpp"
#include "sim/vehicle_masses.hpp"
#include "tests/support/mujoco_run.hpp"

namespace omnicaster {
namespace {

namespace fs = std::filesystem;
using testing::load_mujoco;
using testing::Mujoco;

std::vector<fs::path> shipped(const char* folder) {
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(fs::path(OMNICASTER_ASSET_DIR) / folder)) {
    if (entry.path().extension() == ".toml") out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<RobotParams> shipped_robots() {
  std::vector<RobotParams> out;
  for (const fs::path& p : shipped("robots")) out.push_back(load_robot_file(p));
  return out;
}

// a few steer angles, including the awkward ones
constexpr double kSteerAngles[] = {0.0, 0.7, -2.1, M_PI};

// ---- URDF

Eigen::Isometry3d transform(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z));
  t.rotate(Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z));
  return t;
}

Eigen::Vector3d axis(const urdf::Joint& j) {
  return {j.axis.x, j.axis.y, j.axis.z};
}

// the chassis → joint transform after the joint moves by q (prismatic: along, revolute: about)
Eigen::Isometry3d moved(const urdf::Joint& j, double q) {
  Eigen::Isometry3d t = transform(j.parent_to_joint_origin_transform);
  if (j.type == urdf::Joint::PRISMATIC) {
    t.translate(q * axis(j));
  } else {
    t.rotate(Eigen::AngleAxisd(q, axis(j)));
  }
  return t;
}

TEST(UrdfExport, EveryShippedRobotParsesWithTheBulletBodiesAndTheLimits) {
  for (const RobotParams& p : shipped_robots()) {
    const std::string text = urdf_text(p);
    const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text);
    ASSERT_TRUE(model) << p.name;
    EXPECT_EQ(model->getRoot()->name, "chassis");
    const VehicleMasses masses = vehicle_masses(p);
    double total = 0.0;
    std::vector<urdf::LinkSharedPtr> links;
    model->getLinks(links);
    for (const auto& link : links) total += link->inertial ? link->inertial->mass : 0.0;
    EXPECT_NEAR(total, masses.total_mass, 1e-12 * masses.total_mass) << p.name;
    EXPECT_EQ(static_cast<int>(links.size()), 1 + 3 * p.geometry.count);
    for (int i = 0; i < p.geometry.count; ++i) {
      const auto suspension = model->getJoint("suspension_" + std::to_string(i));
      const auto steer = model->getJoint("steer_" + std::to_string(i));
      const auto wheel = model->getJoint("wheel_" + std::to_string(i));
      ASSERT_TRUE(suspension && steer && wheel) << p.name << " module " << i;
      EXPECT_EQ(suspension->type, urdf::Joint::PRISMATIC);
      EXPECT_EQ(steer->type, urdf::Joint::CONTINUOUS);
      EXPECT_EQ(wheel->type, urdf::Joint::CONTINUOUS);
      EXPECT_EQ(steer->parent_link_name, "suspension_" + std::to_string(i));
      EXPECT_DOUBLE_EQ(steer->limits->effort, p.limits.steer_torque);
      EXPECT_DOUBLE_EQ(steer->limits->velocity, p.limits.steer_rate);
      EXPECT_DOUBLE_EQ(wheel->limits->effort, p.limits.drive_torque);
      EXPECT_DOUBLE_EQ(wheel->limits->velocity, p.limits.drive_rate);
      EXPECT_GT(suspension->dynamics->damping, 0.0);
      EXPECT_LT(suspension->limits->lower, suspension->limits->upper);
      const auto wheel_link = model->getLink("wheel_" + std::to_string(i));
      ASSERT_TRUE(wheel_link->collision);
      EXPECT_EQ(wheel_link->collision->geometry->type, urdf::Geometry::SPHERE);
      EXPECT_EQ(wheel_link->visual->geometry->type, urdf::Geometry::CYLINDER);
    }
  }
}

TEST(UrdfExport, SteerAnglePutsTheWheelOverTheContactPointAndTheAxleAlongUPerp) {
  for (const RobotParams& p : shipped_robots()) {
    const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_text(p));
    ASSERT_TRUE(model);
    const double sag = model->getJoint("suspension_0")->limits->lower +
                       0.5 * (model->getJoint("suspension_0")->limits->upper -
                              model->getJoint("suspension_0")->limits->lower);
    for (int i = 0; i < p.geometry.count; ++i) {
      const std::string k = std::to_string(i);
      for (const double phi : kSteerAngles) {
        // the wheel centre and the axle in the chassis frame, with the spring at its sag
        const Eigen::Isometry3d t = moved(*model->getJoint("suspension_" + k), sag) *
                                    moved(*model->getJoint("steer_" + k), phi) *
                                    moved(*model->getJoint("wheel_" + k), 0.0);
        const ModuleGeometry g = module_geometry(p, i);
        const Eigen::Vector2d c = contact_point(g, phi);
        EXPECT_NEAR((t.translation() - Eigen::Vector3d(c.x(), c.y(), 0)).norm(), 0, 1e-12)
            << p.name << " module " << i << " phi " << phi;
        const Eigen::Vector3d axle = t.linear() * axis(*model->getJoint("wheel_" + k));
        const double psi = heading(g, phi);
        EXPECT_NEAR((axle - Eigen::Vector3d(-std::sin(psi), std::cos(psi), 0)).norm(), 0, 1e-12);
      }
    }
  }
}

TEST(UrdfExport, CheckUrdfAcceptsEveryShippedRobot) {
  const fs::path dir = fs::temp_directory_path() / ("omnicaster_urdf_" + std::to_string(getpid()));
  fs::create_directories(dir);
  for (const RobotParams& p : shipped_robots()) {
    const fs::path file = dir / (p.name + ".urdf");
    std::ofstream(file) << urdf_text(p);
    const std::string command =
        std::string(CHECK_URDF) + " '" + file.string() + "' > '" + file.string() + ".log' 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << p.name;
    std::ifstream log(file.string() + ".log");
    const std::string text((std::istreambuf_iterator<char>(log)), {});
    EXPECT_NE(text.find("Successfully Parsed XML"), std::string::npos) << text;
    const std::string root =
        "root Link: chassis has " + std::to_string(p.geometry.count) + " child(ren)";
    EXPECT_NE(text.find(root), std::string::npos) << text;
  }
  fs::remove_all(dir);
}

// ---- MJCF

TEST(MjcfExport, EveryShippedRobotInEveryShippedWorldLoadsAndStepsWithoutWarnings) {
  for (const RobotParams& p : shipped_robots()) {
    for (const fs::path& w : shipped("worlds")) {
      const WorldFile world = load_world(w.string(), {}, "test", 0, "world");
      testing::take_mujoco_warning_texts();
      Mujoco mj = load_mujoco(mjcf_text(p, world.world));
      ASSERT_TRUE(mj.model) << p.name << " in " << w << ": " << mj.error;
      EXPECT_EQ(mj.error, "") << p.name << " in " << w;
      EXPECT_EQ(mj.model->nu, 4 * p.geometry.count);
      EXPECT_EQ(mj.model->nsensor, 6 * p.geometry.count);
      mj_forward(mj.model.get(), mj.data.get());
      for (int k = 0; k < 300; ++k) mj_step(mj.model.get(), mj.data.get());
      EXPECT_EQ(testing::mujoco_warnings(*mj.data), 0) << p.name << " in " << w;
      for (const std::string& text : testing::take_mujoco_warning_texts()) ADD_FAILURE() << text;
      // it stands on its wheels: the chassis frame stays near the wheel centres' height
      EXPECT_NEAR(mj.data->qpos[2], p.geometry.wheel_radius, 0.01) << p.name << " in " << w;
    }
  }
}

TEST(MjcfExport, SteerAnglePutsTheWheelOverTheContactPointAndForwardRollsAlongU) {
  for (const RobotParams& p : shipped_robots()) {
    Mujoco mj = load_mujoco(mjcf_text(p, World{}));
    ASSERT_TRUE(mj.model) << mj.error;
    mjModel* m = mj.model.get();
    mjData* d = mj.data.get();
    const double r = p.geometry.wheel_radius;
    for (int i = 0; i < p.geometry.count; ++i) {
      for (const double phi : kSteerAngles) {
        mj_resetData(m, d);
        d->qpos[mj.steer_qpos[static_cast<std::size_t>(i)]] = phi;
        d->qvel[mj.wheel_dof[static_cast<std::size_t>(i)]] = 1.0;  // ρ̇ = 1 rad/s, chassis still
        mj_forward(m, d);
        const int body = mj_name2id(m, mjOBJ_BODY, ("wheel_" + std::to_string(i)).c_str());
        const ModuleGeometry g = module_geometry(p, i);
        const Eigen::Vector2d c = contact_point(g, phi);
        const Eigen::Vector3d centre(d->xpos[3 * body], d->xpos[3 * body + 1],
                                     d->xpos[3 * body + 2]);
        EXPECT_NEAR((centre - Eigen::Vector3d(c.x(), c.y(), r)).norm(), 0, 1e-12)
            << p.name << " module " << i << " phi " << phi;
        // the wheel's lowest material point moves backwards, -r ρ̇ u: on the floor, the wheel
        // rolls forwards along +u
        mjtNum point[3] = {centre.x(), centre.y(), 0.0};
        std::vector<mjtNum> jacp(static_cast<std::size_t>(3 * m->nv));
        mj_jac(m, d, jacp.data(), nullptr, point, body);
        Eigen::Vector3d v = Eigen::Vector3d::Zero();
        for (int a = 0; a < 3; ++a) {
          for (int b = 0; b < m->nv; ++b)
            v[a] += jacp[static_cast<std::size_t>(a * m->nv + b)] * d->qvel[b];
        }
        const double psi = heading(g, phi);
        EXPECT_NEAR((v + r * Eigen::Vector3d(std::cos(psi), std::sin(psi), 0)).norm(), 0, 1e-12)
            << p.name << " module " << i << " phi " << phi;
      }
    }
  }
}

}  // namespace
}  // namespace omnicaster
