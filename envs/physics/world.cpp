#include "envs/physics/world.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <stdexcept>

namespace mb {

namespace {

/// How near (rad or m) a joint must come to a limit before the limit's solver rows are made.
constexpr double kLimitMargin = 0.05;

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d eig(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
btQuaternion bt(const Eigen::Quaterniond& q) { return btQuaternion(q.x(), q.y(), q.z(), q.w()); }
Eigen::Quaterniond eig(const btQuaternion& q) { return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()); }
btTransform bt(const Eigen::Isometry3d& t) {
  return btTransform(bt(Eigen::Quaterniond(t.linear())), bt(Eigen::Vector3d(t.translation())));
}
Eigen::Isometry3d eig(const btTransform& t) {
  Eigen::Isometry3d r = Eigen::Isometry3d::Identity();
  r.linear() = eig(t.getRotation()).normalized().toRotationMatrix();
  r.translation() = eig(t.getOrigin());
  return r;
}

/// A joint limit whose two solver rows are only made while the joint is near either bound. A row
/// of a bound farther away than the joint can travel in a few sub-steps can only clamp to a zero
/// impulse, so leaving it out changes no number (every task's demonstrations stayed
/// byte-identical) and saves the solver its rows (micro-open ran 3-4 % faster).
class NearJointLimit : public btMultiBodyJointLimitConstraint {
 public:
  NearJointLimit(btMultiBody* body, int link, double lower, double upper, double margin)
      : btMultiBodyJointLimitConstraint(body, link, lower, upper), margin_(margin) {}

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override {
    const double q = m_bodyA->getJointPos(m_linkA);
    // The distance the joint can cover before the next row update, with a safety factor of 4 on
    // its speed, plus a fixed margin (rad or m).
    const double reach = 4.0 * std::abs(m_bodyA->getJointVel(m_linkA)) * info.m_timeStep + margin_;
    if (q - m_lowerBound > reach && m_upperBound - q > reach) return;
    btMultiBodyJointLimitConstraint::createConstraintRows(rows, data, info);
  }

 private:
  double margin_;
};

std::unique_ptr<btCollisionShape> makeShape(const Geometry& g) {
  switch (g.kind) {
    case Geometry::Kind::Box: return std::make_unique<btBoxShape>(bt(Eigen::Vector3d(g.size * 0.5)));
    case Geometry::Kind::Sphere: return std::make_unique<btSphereShape>(g.size.x());
    case Geometry::Kind::Cylinder:
      return std::make_unique<btCylinderShapeZ>(btVector3(g.size.x(), g.size.x(), g.size.y() * 0.5));
    case Geometry::Kind::Mesh: {
      auto hull = std::make_unique<btConvexHullShape>();
      for (const auto& v : g.vertices) hull->addPoint(btVector3(v.x(), v.y(), v.z()), false);
      hull->recalcLocalAabb();
      hull->optimizeConvexHull();
      hull->setMargin(0.001);
      return hull;
    }
  }
  return nullptr;
}

/// Work arrays of addGravityCompensation, kept between sub-steps so that they are not reallocated.
struct GravityScratch {
  std::vector<double> jac, tau;
  btAlignedObjectArray<btScalar> r;
  btAlignedObjectArray<btVector3> v;
  btAlignedObjectArray<btMatrix3x3> m;
};

}  // namespace

/// Bullet objects of one build; destroyed and rebuilt by setState.
struct World::Impl {
  struct Body {
    btMultiBody* mb = nullptr;
    std::vector<int> dof_links;          // BodyModel link index of each movable joint
    std::vector<btMultiBodyJointMotor*> actuators;
    std::vector<double> targets;
  };
  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btBroadphaseInterface> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::vector<std::unique_ptr<btMultiBody>> multibodies;
  std::vector<Body> bodies;
  GravityScratch gravity_scratch;
  double time = 0;

  ~Impl() {
    if (world) {
      for (auto& c : constraints) world->removeMultiBodyConstraint(c.get());
      for (auto& c : colliders) world->removeCollisionObject(c.get());
      for (auto& m : multibodies) world->removeMultiBody(m.get());
    }
    constraints.clear();
    colliders.clear();
    multibodies.clear();
    world.reset();
  }
};

int Scene::bodyIndex(const std::string& name) const {
  for (size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == name) return static_cast<int>(i);
  throw std::runtime_error("scene has no body named '" + name + "'");
}

World::World(std::shared_ptr<const Scene> scene) : scene_(std::move(scene)) { build(); }
World::~World() = default;

void World::build() {
  impl_ = std::make_unique<Impl>();
  Impl& w = *impl_;
  w.config = std::make_unique<btDefaultCollisionConfiguration>();
  w.dispatcher = std::make_unique<btCollisionDispatcher>(w.config.get());
  w.broadphase = std::make_unique<btDbvtBroadphase>();
  w.solver = std::make_unique<btMultiBodyConstraintSolver>();
  w.world = std::make_unique<btMultiBodyDynamicsWorld>(w.dispatcher.get(), w.broadphase.get(), w.solver.get(),
                                                      w.config.get());
  w.world->setGravity(btVector3(0, 0, -scene_->gravity));
  w.world->getSolverInfo().m_numIterations = scene_->solver_iterations;
  w.world->getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;

  for (size_t bi = 0; bi < scene_->bodies.size(); ++bi) {
    const BodySpec& spec = scene_->bodies[bi];
    const BodyModel& model = *spec.model;
    const LinkModel& base = model.links[0];
    const int n = static_cast<int>(model.links.size()) - 1;
    auto mbody = std::make_unique<btMultiBody>(n, base.mass, bt(base.inertia), model.fixed_base, false);
    btMultiBody* mb = mbody.get();
    Impl::Body body;
    body.mb = mb;
    for (int i = 1; i <= n; ++i) {
      const LinkModel& l = model.links[i];
      const LinkModel& p = model.links[l.parent];
      const btQuaternion rot = bt(Eigen::Quaterniond(l.parent_to_joint.linear()).conjugate());
      const btVector3 e = bt(Eigen::Vector3d(l.parent_to_joint.translation() - p.com));
      const btVector3 d = bt(l.com);
      const int parent = l.parent - 1;
      switch (l.joint) {
        case JointType::Revolute:
          mb->setupRevolute(i - 1, l.mass, bt(l.inertia), parent, rot, bt(l.axis), e, d, true);
          break;
        case JointType::Prismatic:
          mb->setupPrismatic(i - 1, l.mass, bt(l.inertia), parent, rot, bt(l.axis), e, d, true);
          break;
        default: mb->setupFixed(i - 1, l.mass, bt(l.inertia), parent, rot, e, d); break;
      }
      if (l.movable()) body.dof_links.push_back(i);
    }
    mb->finalizeMultiDof();
    mb->setHasSelfCollision(false);
    mb->setCanSleep(false);
    mb->setLinearDamping(0);
    mb->setAngularDamping(0);
    mb->setUseGyroTerm(true);
    Eigen::Isometry3d com_pose = spec.pose * Eigen::Translation3d(base.com);
    mb->setBaseWorldTransform(bt(com_pose));
    w.world->addMultiBody(mb);

    for (int i = 0; i <= n; ++i) {
      const LinkModel& l = model.links[i];
      const bool collides = spec.collides.empty() || spec.collides[i];
      if (l.collisions.empty() || !collides) continue;
      auto compound = std::make_unique<btCompoundShape>();
      for (const auto& g : l.collisions) {
        w.shapes.push_back(makeShape(g));
        compound->addChildShape(bt(Eigen::Isometry3d(Eigen::Translation3d(-l.com) * g.origin)), w.shapes.back().get());
      }
      auto col = std::make_unique<btMultiBodyLinkCollider>(mb, i - 1);
      col->setCollisionShape(compound.get());
      w.shapes.push_back(std::move(compound));
      col->setFriction(spec.friction);
      col->setRestitution(spec.restitution);
      col->setRollingFriction(spec.rolling_friction);
      col->setSpinningFriction(spec.spinning_friction);
      col->setUserIndex(static_cast<int>(bi));
      col->setUserIndex2(i);
      col->setActivationState(DISABLE_DEACTIVATION);
      const bool is_static = model.fixed_base && i == 0;
      const int group = is_static ? int(btBroadphaseProxy::StaticFilter) : int(btBroadphaseProxy::DefaultFilter);
      const int mask = is_static ? int(btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter)
                                 : int(btBroadphaseProxy::AllFilter);
      w.world->addCollisionObject(col.get(), group, mask);
      if (i == 0)
        mb->setBaseCollider(col.get());
      else
        mb->getLink(i - 1).m_collider = col.get();
      w.colliders.push_back(std::move(col));
    }

    const double dt = scene_->timestep;
    for (int i = 1; i <= n; ++i) {
      const LinkModel& l = model.links[i];
      if (l.limited()) {
        w.constraints.push_back(std::make_unique<NearJointLimit>(mb, i - 1, l.lower, l.upper, kLimitMargin));
        w.world->addMultiBodyConstraint(w.constraints.back().get());
      }
      if (l.movable() && l.friction > 0) {
        w.constraints.push_back(std::make_unique<btMultiBodyJointMotor>(mb, i - 1, 0.0, l.friction * dt));
        w.world->addMultiBodyConstraint(w.constraints.back().get());
      }
    }
    for (const ActuatorSpec& a : spec.actuators) {
      if (a.link < 1 || a.link > n || !model.links[a.link].movable())
        throw std::runtime_error(model.source + ": actuator on link " + std::to_string(a.link) +
                                 " of body '" + spec.name + "', which has no movable joint");
      auto motor = std::make_unique<btMultiBodyJointMotor>(mb, a.link - 1, 0, 0.0, a.max_force * dt);
      motor->setPositionTarget(0, a.kp);
      motor->setVelocityTarget(0, a.kd);
      body.actuators.push_back(motor.get());
      body.targets.push_back(0);
      w.world->addMultiBodyConstraint(motor.get());
      w.constraints.push_back(std::move(motor));
    }
    w.multibodies.push_back(std::move(mbody));
    w.bodies.push_back(body);
  }
  w.world->forwardKinematics();
  for (auto& b : w.bodies) {
    btAlignedObjectArray<btQuaternion> q;
    btAlignedObjectArray<btVector3> m;
    b.mb->updateCollisionObjectWorldTransforms(q, m);
  }
}

namespace {

/// Adds to every joint of `mb` the torque (N m) or force (N) that cancels the weight of its links
/// at the current joint positions: tau = sum over links of m g J_z^T, J_z the row of the link's
/// centre of mass's vertical velocity (world frame, z up) in the joint velocities. Bullet's
/// inverse dynamics library would compute it too, but Debian ships its headers incomplete.
void addGravityCompensation(btMultiBody* mb, double gravity, GravityScratch& g) {
  const int dofs = mb->getNumDofs();
  g.jac.assign(6 + dofs, 0.0);
  g.tau.assign(dofs, 0.0);
  for (int i = 0; i < mb->getNumLinks(); ++i) {
    const double mass = mb->getLinkMass(i);
    if (!(mass > 0)) continue;
    const btVector3 com = mb->localPosToWorld(i, btVector3(0, 0, 0));  // link frames sit at the centre of mass
    mb->fillContactJacobianMultiDof(i, com, btVector3(0, 0, 1), g.jac.data(), g.r, g.v, g.m);
    for (int k = 0; k < dofs; ++k) g.tau[k] += mass * gravity * g.jac[6 + k];
  }
  for (int i = 0; i < mb->getNumLinks(); ++i)
    for (int d = 0; d < mb->getLink(i).m_dofCount; ++d) mb->addJointTorqueMultiDof(i, d, g.tau[mb->getLink(i).m_dofOffset + d]);
}

}  // namespace

void World::step(int substeps) {
  Impl& w = *impl_;
  const double dt = scene_->timestep;
  for (int s = 0; s < substeps; ++s) {
    for (size_t bi = 0; bi < w.bodies.size(); ++bi) {
      const BodySpec& spec = scene_->bodies[bi];
      btMultiBody* mb = w.bodies[bi].mb;
      for (int link : w.bodies[bi].dof_links) {
        const double damping = spec.model->links[link].damping;
        if (damping > 0) mb->addJointTorque(link - 1, -damping * mb->getJointVel(link - 1));
      }
      if (spec.gravity_compensation) addGravityCompensation(mb, scene_->gravity, w.gravity_scratch);
    }
    w.world->stepSimulation(dt, 0, dt);
    w.time += dt;
  }
  w.world->forwardKinematics();
}

SimState World::state() const {
  const Impl& w = *impl_;
  SimState s;
  s.time = w.time;
  for (size_t bi = 0; bi < w.bodies.size(); ++bi) {
    const Impl::Body& b = w.bodies[bi];
    const LinkModel& base = scene_->bodies[bi].model->links[0];
    BodyState bs;
    const Eigen::Isometry3d com = eig(b.mb->getBaseWorldTransform());
    const Eigen::Isometry3d origin = com * Eigen::Translation3d(-base.com);
    bs.base_position = origin.translation();
    bs.base_orientation = Eigen::Quaterniond(origin.linear());
    const Eigen::Vector3d omega = eig(b.mb->getBaseOmega());
    bs.base_angular_velocity = omega;
    bs.base_linear_velocity = eig(b.mb->getBaseVel()) + omega.cross(origin.translation() - com.translation());
    for (int link : b.dof_links) {
      bs.q.push_back(b.mb->getJointPos(link - 1));
      bs.qdot.push_back(b.mb->getJointVel(link - 1));
    }
    bs.targets = b.targets;
    s.bodies.push_back(std::move(bs));
  }
  return s;
}

void World::setState(const SimState& s) {
  if (s.bodies.size() != scene_->bodies.size())
    throw std::runtime_error("state has " + std::to_string(s.bodies.size()) + " bodies, scene has " +
                             std::to_string(scene_->bodies.size()));
  build();
  Impl& w = *impl_;
  w.time = s.time;
  for (size_t bi = 0; bi < w.bodies.size(); ++bi) {
    Impl::Body& b = w.bodies[bi];
    const BodyState& bs = s.bodies[bi];
    if (bs.q.size() != b.dof_links.size() || bs.qdot.size() != b.dof_links.size() ||
        bs.targets.size() != b.actuators.size())
      throw std::runtime_error("state of body '" + scene_->bodies[bi].name + "' does not match its model");
    const LinkModel& base = scene_->bodies[bi].model->links[0];
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    origin.linear() = bs.base_orientation.normalized().toRotationMatrix();
    origin.translation() = bs.base_position;
    const Eigen::Isometry3d com = origin * Eigen::Translation3d(base.com);
    b.mb->setBaseWorldTransform(bt(com));
    b.mb->setBaseOmega(bt(bs.base_angular_velocity));
    b.mb->setBaseVel(bt(Eigen::Vector3d(bs.base_linear_velocity +
                                        bs.base_angular_velocity.cross(com.translation() - origin.translation()))));
    for (size_t k = 0; k < b.dof_links.size(); ++k) {
      b.mb->setJointPos(b.dof_links[k] - 1, bs.q[k]);
      b.mb->setJointVel(b.dof_links[k] - 1, bs.qdot[k]);
    }
    for (size_t k = 0; k < b.actuators.size(); ++k) setActuatorTarget(int(bi), int(k), bs.targets[k]);
  }
  w.world->forwardKinematics();
  for (auto& b : w.bodies) {
    btAlignedObjectArray<btQuaternion> q;
    btAlignedObjectArray<btVector3> m;
    b.mb->updateCollisionObjectWorldTransforms(q, m);
  }
}

Eigen::Isometry3d World::linkPose(int body, int link) const {
  const Impl::Body& b = impl_->bodies.at(body);
  const LinkModel& l = scene_->bodies[body].model->links.at(link);
  const btTransform com = link == 0 ? b.mb->getBaseWorldTransform() : b.mb->getLink(link - 1).m_cachedWorldTransform;
  return eig(com) * Eigen::Translation3d(-l.com);
}

double World::jointPosition(int body, int link) const { return impl_->bodies.at(body).mb->getJointPos(link - 1); }
double World::jointVelocity(int body, int link) const { return impl_->bodies.at(body).mb->getJointVel(link - 1); }

void World::setJointPosition(int body, int link, double q, double qdot) {
  btMultiBody* mb = impl_->bodies.at(body).mb;
  mb->setJointPos(link - 1, q);
  mb->setJointVel(link - 1, qdot);
  impl_->world->forwardKinematics();
  btAlignedObjectArray<btQuaternion> sq;
  btAlignedObjectArray<btVector3> sm;
  mb->updateCollisionObjectWorldTransforms(sq, sm);
}

void World::setBasePose(int body, const Eigen::Isometry3d& pose) {
  btMultiBody* mb = impl_->bodies.at(body).mb;
  const LinkModel& base = scene_->bodies[body].model->links[0];
  mb->setBaseWorldTransform(bt(Eigen::Isometry3d(pose * Eigen::Translation3d(base.com))));
  mb->setBaseVel(btVector3(0, 0, 0));
  mb->setBaseOmega(btVector3(0, 0, 0));
  impl_->world->forwardKinematics();
  btAlignedObjectArray<btQuaternion> sq;
  btAlignedObjectArray<btVector3> sm;
  mb->updateCollisionObjectWorldTransforms(sq, sm);
}

void World::setActuatorTarget(int body, int actuator, double target) {
  Impl::Body& b = impl_->bodies.at(body);
  b.targets.at(actuator) = target;
  const ActuatorSpec& a = scene_->bodies[body].actuators[actuator];
  b.actuators[actuator]->setPositionTarget(target, a.kp);
}

double World::actuatorTarget(int body, int actuator) const { return impl_->bodies.at(body).targets.at(actuator); }

std::vector<Contact> World::contacts() const {
  std::vector<Contact> out;
  btDispatcher* d = impl_->world->getDispatcher();
  for (int m = 0; m < d->getNumManifolds(); ++m) {
    const btPersistentManifold* pm = d->getManifoldByIndexInternal(m);
    const auto* a = pm->getBody0();
    const auto* b = pm->getBody1();
    for (int p = 0; p < pm->getNumContacts(); ++p) {
      const btManifoldPoint& pt = pm->getContactPoint(p);
      if (pt.getDistance() > 1e-3) continue;
      Contact c{a->getUserIndex(), a->getUserIndex2(), b->getUserIndex(), b->getUserIndex2(),
                eig(pt.getPositionWorldOnB()), eig(pt.m_normalWorldOnB), pt.getAppliedImpulse() / scene_->timestep};
      out.push_back(c);
    }
  }
  return out;
}

bool World::inContact(int body_a, int link_a, int body_b, int link_b) const {
  auto match = [](int body, int link, int want_body, int want_link) {
    return body == want_body && (want_link < 0 || link == want_link);
  };
  for (const Contact& c : contacts()) {
    if ((match(c.body_a, c.link_a, body_a, link_a) && match(c.body_b, c.link_b, body_b, link_b)) ||
        (match(c.body_b, c.link_b, body_a, link_a) && match(c.body_a, c.link_a, body_b, link_b)))
      return true;
  }
  return false;
}

}  // namespace mb
