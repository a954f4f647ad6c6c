#include "officebot/world/world.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace officebot::world {
namespace {

constexpr double S = kBulletPerMetre;

btVector3 to_bt(const Eigen::Vector3d& v) { return {btScalar(v.x() * S), btScalar(v.y() * S), btScalar(v.z() * S)}; }
Eigen::Vector3d from_bt(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()) / S; }

btTransform to_bt(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.rotation());
  return btTransform(btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w())), to_bt(t.translation()));
}

Eigen::Isometry3d from_bt(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  out.translation() = from_bt(t.getOrigin());
  return out;
}

}  // namespace

struct World::Bullet {
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld dynamics{&dispatcher, &broadphase, &solver, &collision_config};

  std::unique_ptr<btStaticPlaneShape> floor_shape;
  std::unique_ptr<btRigidBody> floor_body;
  btTriangleMesh static_mesh;
  std::unique_ptr<btBvhTriangleMeshShape> static_shape;
  std::unique_ptr<btRigidBody> static_body;

  struct DoorBody {
    std::unique_ptr<btBoxShape> shape;
    std::unique_ptr<btRigidBody> body;
    bool open = true;
  };
  std::vector<DoorBody> doors;

  struct ObjectBody {
    std::unique_ptr<btCylinderShapeZ> shape;
    std::unique_ptr<btDefaultMotionState> motion;
    std::unique_ptr<btRigidBody> body;
    double half_height = 0;
    bool carried = false;
  };
  std::vector<ObjectBody> objects;

  struct ObstacleBody {
    ObstacleSpec spec;
    std::unique_ptr<btCollisionShape> shape;
    std::unique_ptr<btDefaultMotionState> motion;
    std::unique_ptr<btRigidBody> body;
  };
  std::vector<ObstacleBody> obstacles;

  std::function<void(double)> pre_substep;

  static void tick(btDynamicsWorld* w, btScalar dt) {
    auto* self = static_cast<Bullet*>(w->getWorldUserInfo());
    if (self->pre_substep) self->pre_substep(static_cast<double>(dt));
  }

  ~Bullet() {
    // Bodies leave the world before their shapes are destroyed.
    for (int i = dynamics.getNumCollisionObjects() - 1; i >= 0; --i) dynamics.removeCollisionObject(dynamics.getCollisionObjectArray()[i]);
  }
};

World::World(const OfficeModel& office, PhysicsConfig config)
    : office_(&office), config_(config), bullet_(std::make_unique<Bullet>()) {
  if (!(config_.step > 0) || config_.substeps < 1) throw std::invalid_argument("PhysicsConfig: step must be > 0 and substeps >= 1");
  auto& b = *bullet_;
  b.dynamics.setGravity(btVector3(0, 0, btScalar(-config_.gravity * S)));
  // Many static shapes and one small robot: only moving bodies need their bounds refreshed.
  b.dynamics.setForceUpdateAllAabbs(false);
  b.dynamics.setInternalTickCallback(&Bullet::tick, bullet_.get(), /*isPreTick=*/true);

  // The floor nodes become one plane at their height: small objects rest on a plane far more
  // stably than on triangles (a 16 mm cylinder wobbles by millimetres on a triangle mesh).
  float floor_z = -std::numeric_limits<float>::infinity();
  for (const auto& part : office.parts) {
    if (office.is_floor(part.node)) floor_z = std::max(floor_z, part.bounds.max().z());
  }
  if (std::isfinite(floor_z)) {
    b.floor_shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), btScalar(floor_z * S));
    b.floor_body = std::make_unique<btRigidBody>(btRigidBody::btRigidBodyConstructionInfo(0, nullptr, b.floor_shape.get()));
    b.floor_body->setFriction(0.6);
    b.dynamics.addRigidBody(b.floor_body.get(), kGroupStatic, -1);
  }
  // Walls and door frames: one static triangle mesh.
  for (const auto& part : office.parts) {
    if (part.role != PartRole::Static && part.role != PartRole::DoorFrame) continue;
    if (office.is_floor(part.node)) continue;
    for (std::size_t i = 0; i + 2 < part.indices.size(); i += 3) {
      const auto& a = part.positions[part.indices[i]];
      const auto& c = part.positions[part.indices[i + 1]];
      const auto& d = part.positions[part.indices[i + 2]];
      b.static_mesh.addTriangle(to_bt(a.cast<double>()), to_bt(c.cast<double>()), to_bt(d.cast<double>()), true);
    }
  }
  b.static_shape = std::make_unique<btBvhTriangleMeshShape>(&b.static_mesh, true);
  b.static_shape->setMargin(btScalar(config_.wall_margin * S));
  b.static_body = std::make_unique<btRigidBody>(btRigidBody::btRigidBodyConstructionInfo(0, nullptr, b.static_shape.get()));
  b.static_body->setFriction(0.5);
  b.dynamics.addRigidBody(b.static_body.get(), kGroupStatic, -1);

  // Door panels: boxes fitted to the panel nodes, in the world only while closed.
  b.doors.resize(office.doors.size());
  for (std::size_t d = 0; d < office.doors.size(); ++d) {
    Eigen::AlignedBox3f box;
    box.setEmpty();
    for (const auto& part : office.parts) {
      if (part.role == PartRole::DoorPanel && part.owner == static_cast<int>(d)) box.extend(part.bounds);
    }
    auto& door = b.doors[d];
    door.shape = std::make_unique<btBoxShape>(to_bt(0.5 * box.sizes().cast<double>()));
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, door.shape.get());
    info.m_startWorldTransform = btTransform(btQuaternion::getIdentity(), to_bt(box.center().cast<double>()));
    door.body = std::make_unique<btRigidBody>(info);
    door.open = true;
    set_door_open(static_cast<int>(d), office.doors[d].open);
  }

  // Objects: small dynamic cylinders standing where the mesh put them.
  b.objects.resize(office.objects.size());
  for (std::size_t o = 0; o < office.objects.size(); ++o) {
    const auto& spec = office.objects[o];
    auto& obj = b.objects[o];
    obj.half_height = 0.5 * spec.height;
    obj.shape = std::make_unique<btCylinderShapeZ>(to_bt(Eigen::Vector3d(spec.radius, spec.radius, obj.half_height)));
    obj.shape->setMargin(btScalar(std::min(0.002, 0.25 * spec.radius) * S));
    btVector3 inertia(0, 0, 0);
    const btScalar mass = btScalar(spec.mass);
    obj.shape->calculateLocalInertia(mass, inertia);
    obj.motion = std::make_unique<btDefaultMotionState>(
        btTransform(btQuaternion::getIdentity(), to_bt(spec.position + Eigen::Vector3d(0, 0, obj.half_height))));
    btRigidBody::btRigidBodyConstructionInfo info(mass, obj.motion.get(), obj.shape.get(), inertia);
    info.m_friction = 0.6;
    info.m_linearDamping = 0.2;
    info.m_angularDamping = 0.5;
    obj.body = std::make_unique<btRigidBody>(info);
    b.dynamics.addRigidBody(obj.body.get(), kGroupObject, -1);
  }
  light_on_.assign(office.lights.size(), true);
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::step() {
  const double h = config_.step / config_.substeps;
  bullet_->dynamics.stepSimulation(btScalar(config_.step), config_.substeps, btScalar(h));
  ++steps_;
  time_ = static_cast<double>(steps_) * config_.step;
}

void World::set_pre_substep(std::function<void(double)> fn) { bullet_->pre_substep = std::move(fn); }

bool World::door_open(int door) const { return bullet_->doors.at(door).open; }

void World::set_door_open(int door, bool open) {
  auto& d = bullet_->doors.at(door);
  if (d.open == open) return;
  d.open = open;
  if (open) {
    bullet_->dynamics.removeRigidBody(d.body.get());
  } else {
    bullet_->dynamics.addRigidBody(d.body.get(), kGroupDoor, -1);
  }
}

bool World::light_on(int light) const { return light_on_.at(light); }
void World::set_light_on(int light, bool on) { light_on_.at(light) = on; }

Eigen::Isometry3d World::object_pose(int object) const {
  const auto& o = bullet_->objects.at(object);
  Eigen::Isometry3d t = from_bt(o.body->getWorldTransform());
  t.translation() -= t.linear() * Eigen::Vector3d(0, 0, o.half_height);
  return t;
}

void World::set_object_pose(int object, const Eigen::Isometry3d& pose) {
  auto& o = bullet_->objects.at(object);
  Eigen::Isometry3d centre = pose;
  centre.translation() += pose.linear() * Eigen::Vector3d(0, 0, o.half_height);
  const btTransform t = to_bt(centre);
  o.body->setWorldTransform(t);
  o.motion->setWorldTransform(t);
  o.body->setInterpolationWorldTransform(t);
  o.body->setLinearVelocity(btVector3(0, 0, 0));
  o.body->setAngularVelocity(btVector3(0, 0, 0));
  o.body->activate(true);
  bullet_->dynamics.updateSingleAabb(o.body.get());
}

void World::set_object_carried(int object, bool carried) {
  auto& o = bullet_->objects.at(object);
  if (o.carried == carried) return;
  o.carried = carried;
  bullet_->dynamics.removeRigidBody(o.body.get());
  if (carried) {
    // Kinematic while carried: it follows set_object_pose and touches nothing.
    o.body->setCollisionFlags(o.body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    o.body->setActivationState(DISABLE_DEACTIVATION);
    bullet_->dynamics.addRigidBody(o.body.get(), kGroupCarried, 0);
  } else {
    o.body->setCollisionFlags(o.body->getCollisionFlags() & ~btCollisionObject::CF_KINEMATIC_OBJECT);
    o.body->forceActivationState(ACTIVE_TAG);
    btVector3 inertia(0, 0, 0);
    const btScalar mass = btScalar(office_->objects.at(object).mass);
    o.shape->calculateLocalInertia(mass, inertia);
    o.body->setMassProps(mass, inertia);
    o.body->setLinearVelocity(btVector3(0, 0, 0));
    o.body->setAngularVelocity(btVector3(0, 0, 0));
    bullet_->dynamics.addRigidBody(o.body.get(), kGroupObject, -1);
  }
}

bool World::object_carried(int object) const { return bullet_->objects.at(object).carried; }

int World::add_obstacle(const ObstacleSpec& spec) {
  if (!(spec.half_extents.minCoeff() > 0) || !spec.half_extents.allFinite()) {
    throw std::invalid_argument("World::add_obstacle: half extents must be positive and finite");
  }
  auto& b = *bullet_;
  Bullet::ObstacleBody o;
  o.spec = spec;
  if (spec.shape == SceneObstacle::Shape::Box) {
    o.shape = std::make_unique<btBoxShape>(to_bt(spec.half_extents));
  } else {
    o.shape = std::make_unique<btCylinderShapeZ>(to_bt(spec.half_extents));
  }
  o.shape->setMargin(btScalar(0.001 * S));
  o.motion = std::make_unique<btDefaultMotionState>(to_bt(spec.pose));
  btRigidBody::btRigidBodyConstructionInfo info(0, o.motion.get(), o.shape.get());
  info.m_friction = 0.5;
  o.body = std::make_unique<btRigidBody>(info);
  if (spec.kinematic) {
    // Bullet reads a kinematic body's pose from its motion state at every step and derives the
    // velocity of the move, so what it walks into is pushed.
    o.body->setCollisionFlags(o.body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    o.body->setActivationState(DISABLE_DEACTIVATION);
  }
  b.dynamics.addRigidBody(o.body.get(), kGroupObstacle, -1);
  b.obstacles.push_back(std::move(o));
  return static_cast<int>(b.obstacles.size()) - 1;
}

int World::obstacle_count() const { return static_cast<int>(bullet_->obstacles.size()); }

Eigen::Isometry3d World::obstacle_pose(int obstacle) const {
  return from_bt(bullet_->obstacles.at(obstacle).body->getWorldTransform());
}

void World::set_obstacle_pose(int obstacle, const Eigen::Isometry3d& pose) {
  auto& o = bullet_->obstacles.at(obstacle);
  const btTransform t = to_bt(pose);
  o.motion->setWorldTransform(t);
  o.body->setWorldTransform(t);
  bullet_->dynamics.updateSingleAabb(o.body.get());
}

std::optional<RayHit> World::ray(const Eigen::Vector3d& from, const Eigen::Vector3d& to, int groups) const {
  const btVector3 a = to_bt(from), b = to_bt(to);
  btCollisionWorld::ClosestRayResultCallback cb(a, b);
  cb.m_collisionFilterGroup = -1;
  cb.m_collisionFilterMask = groups;
  bullet_->dynamics.rayTest(a, b, cb);
  if (!cb.hasHit()) return std::nullopt;
  RayHit hit;
  hit.distance = static_cast<double>(cb.m_closestHitFraction) * (to - from).norm();
  hit.point = from_bt(cb.m_hitPointWorld);
  hit.normal = Eigen::Vector3d(cb.m_hitNormalWorld.x(), cb.m_hitNormalWorld.y(), cb.m_hitNormalWorld.z());
  hit.group = cb.m_collisionObject->getBroadphaseHandle()->m_collisionFilterGroup;
  return hit;
}

bool World::clear_line(const Eigen::Vector3d& from, const Eigen::Vector3d& to, int groups) const {
  return !ray(from, to, groups).has_value();
}

SceneState World::scene() const {
  SceneState s;
  s.door_open.resize(bullet_->doors.size());
  for (std::size_t d = 0; d < bullet_->doors.size(); ++d) s.door_open[d] = bullet_->doors[d].open;
  s.object_motion.reserve(bullet_->objects.size());
  for (std::size_t o = 0; o < bullet_->objects.size(); ++o) {
    const Eigen::Isometry3d original(Eigen::Translation3d(office_->objects[o].position));
    s.object_motion.push_back(object_pose(static_cast<int>(o)) * original.inverse());
  }
  s.light_on = light_on_;
  s.obstacles.reserve(bullet_->obstacles.size());
  for (const auto& o : bullet_->obstacles) {
    s.obstacles.push_back({o.spec.shape, from_bt(o.body->getWorldTransform()), o.spec.half_extents, o.spec.colour});
  }
  return s;
}

btDiscreteDynamicsWorld& World::dynamics() { return bullet_->dynamics; }

}  // namespace officebot::world
