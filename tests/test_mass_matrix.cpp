// The step's joint-space inertia (sim/mass_matrix.hpp, sim/joint_space_inertia.hpp) against
// Bullet's own articulated-body sweep, the independent computation of the same responses: for any
// generalised force f, M⁻¹ f from the composite-rigid-body matrix must be what
// btMultiBody::calcAccelerationDeltasMultiDof gives, and a joint row's response with the rotors'
// armature must be (M + E X Eᵀ)⁻¹ Jᵀ solved densely.
#include <gtest/gtest.h>

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <Eigen/Cholesky>
#include <filesystem>
#include <random>

#include "app/files/robot_file.hpp"
#include "sim/bullet_world.hpp"

namespace omnicaster {
namespace {

namespace fs = std::filesystem;
using sim_detail::MassMatrix;

struct Moving {
  RobotParams params;
  std::unique_ptr<sim_detail::BulletWorld> world;
};

// paper-4-motors (or `robot`) a few steps into a motion with every joint turning: the poses and
// caches are general, not the symmetric start
Moving moving(const std::string& robot = "paper-4-motors") {
  Moving m;
  m.params = load_robot_file(fs::path(OMNICASTER_ASSET_DIR) / ("robots/" + robot + ".toml"));
  m.world = sim_detail::build_world(m.params, vehicle_masses(m.params), World{},
                                    Pose2(0.1, -0.2, 0.3), 1e-3);
  btMultiBody& body = *m.world->body;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> rate(-2.0, 2.0);
  body.setBaseOmega(btVector3(0.05, -0.03, 0.4));
  body.setBaseVel(btVector3(0.3, -0.2, 0.01));
  for (int k = 0; k < body.getNumLinks(); ++k) {
    if (body.getLink(k).m_dofCount == 1) body.setJointVel(k, rate(random));
  }
  for (int s = 0; s < 20; ++s) {
    m.world->inertia->begin_step();
    m.world->dynamics->stepSimulation(1e-3, 0);
  }
  // the links' poses and the articulated-body factors at this configuration, as a step's free
  // motion makes them, the velocities left as they are
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  body.forwardKinematics(world_to_local, local_origin);
  btAlignedObjectArray<btScalar> r;
  btAlignedObjectArray<btVector3> v;
  btAlignedObjectArray<btMatrix3x3> mats;
  body.computeAccelerationsArticulatedBodyAlgorithmMultiDof(0.0, r, v, mats, false, false, false);
  return m;
}

Eigen::VectorXd bullet_response(const btMultiBody& body, const Eigen::VectorXd& force) {
  btAlignedObjectArray<btScalar> r;
  btAlignedObjectArray<btVector3> v;
  Eigen::VectorXd out(force.size());
  body.calcAccelerationDeltasMultiDof(force.data(), out.data(), r, v);
  return out;
}

TEST(MassMatrix, ItsInverseIsBulletsResponseToEveryForce) {
  for (const char* robot : {"paper-4-motors", "paper-4", "paper-3"}) {
    SCOPED_TRACE(robot);
    const Moving m = moving(robot);
    const btMultiBody& body = *m.world->body;
    MassMatrix mass;
    sim_detail::JointMotions motions;
    sim_detail::mass_matrix(body, mass, motions);
    const int n = 6 + body.getNumDofs();
    ASSERT_EQ(mass.rows(), n);
    EXPECT_LT((mass - mass.transpose()).norm(), 1e-12 * mass.norm());
    const Eigen::LLT<MassMatrix> factor(mass);
    ASSERT_EQ(factor.info(), Eigen::Success);
    std::mt19937 random(11);
    std::normal_distribution<double> normal;
    for (int trial = 0; trial < n + 4; ++trial) {
      Eigen::VectorXd force = Eigen::VectorXd::Zero(n);
      if (trial < n) {
        force[trial] = 1.0;  // each column of M⁻¹
      } else {
        for (int i = 0; i < n; ++i) force[i] = normal(random);
      }
      const Eigen::VectorXd expected = bullet_response(body, force);
      const Eigen::VectorXd ours = factor.solve(force);
      EXPECT_LT((ours - expected).norm(), 1e-9 * expected.norm()) << "force " << trial;
    }
  }
}

TEST(MassMatrix, AJointRowsResponseCarriesTheArmature) {
  const Moving m = moving();
  btMultiBody& body = *m.world->body;
  const int n = 6 + body.getNumDofs();
  // rotors on the first two forks and one wheel, inertias of a geared motor's order
  const std::vector<int> links = {m.world->layout.steer(0), m.world->layout.steer(1),
                                  m.world->layout.wheel(2)};
  const std::vector<double> inertias = {0.05, 0.02, 0.01};
  sim_detail::JointSpaceInertia inertia(&body, links, inertias);
  inertia.begin_step();
  inertia.prepare_step();  // no free motion since begin_step: nothing to correct

  MassMatrix mass;
  sim_detail::JointMotions motions;
  sim_detail::mass_matrix(body, mass, motions);
  for (std::size_t k = 0; k < links.size(); ++k) {
    const int i = 6 + body.getLink(links[k]).m_dofOffset;
    mass(i, i) += inertias[k];
  }
  const Eigen::LLT<MassMatrix> with_rotors(mass);
  std::mt19937 random(3);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 8; ++trial) {
    Eigen::VectorXd jacobian(n);
    for (int i = 0; i < n; ++i) jacobian[i] = normal(random);
    if (trial < 3) {  // a joint row: its coordinate alone
      jacobian.setZero();
      jacobian[6 + body.getLink(links[static_cast<std::size_t>(trial)]).m_dofOffset] = 1.0;
    }
    Eigen::VectorXd ours(n);
    inertia.response(jacobian.data(), ours.data());
    const Eigen::VectorXd expected = with_rotors.solve(jacobian);
    EXPECT_LT((ours - expected).norm(), 1e-10 * expected.norm()) << "row " << trial;
  }
}

TEST(MassMatrix, AContactsJacobianIsBullets) {
  const Moving m = moving();
  btMultiBody& body = *m.world->body;
  const int n = 6 + body.getNumDofs();
  sim_detail::JointSpaceInertia inertia(&body, {}, {});
  inertia.begin_step();
  inertia.prepare_step();
  std::mt19937 random(5);
  std::normal_distribution<double> normal;
  btAlignedObjectArray<btScalar> r;
  btAlignedObjectArray<btVector3> v;
  btAlignedObjectArray<btMatrix3x3> mats;
  for (int link = -1; link < body.getNumLinks(); ++link) {
    const btVector3 centre =
        link < 0 ? body.getBasePos() : body.getLink(link).m_cachedWorldTransform.getOrigin();
    const btVector3 point =
        centre + btVector3(normal(random), normal(random), normal(random)) * 0.1;
    const btVector3 direction =
        btVector3(normal(random), normal(random), normal(random)).normalized();
    Eigen::VectorXd ours(n), bullets(n);
    inertia.contact_jacobian(link, point, direction, ours.data());
    body.fillContactJacobianMultiDof(link, point, direction, bullets.data(), r, v, mats);
    EXPECT_LT((ours - bullets).norm(), 1e-12 * bullets.norm()) << "link " << link;
  }
}

}  // namespace
}  // namespace omnicaster
