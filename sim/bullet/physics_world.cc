#include "sim/bullet/physics_world.h"

#include <cmath>

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Vehicle/btRaycastVehicle.h>

#include "sim/bullet/track_mesh.h"

namespace mixsim {

struct PhysicsWorld::Bodies {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  // An infinite plane: a long single-precision box makes wheel rays miss (platform notes).
  btStaticPlaneShape ground_shape{btVector3(0, 0, 1), 0};
  btRigidBody ground{btRigidBody::btRigidBodyConstructionInfo(0, nullptr, &ground_shape)};
  btDefaultVehicleRaycaster raycaster{&world};
};

struct PhysicsWorld::Car {
  VehicleParams p;
  Drivetrain drivetrain;
  btBoxShape box;
  btCompoundShape shape;
  std::unique_ptr<btRigidBody> body;
  std::unique_ptr<btRaycastVehicle> vehicle;
  double throttle = 0.0, brake = 0.0;
  // Where the car is, updated after every step (Locate).
  double front_s = 0.0, lateral = 0.0, rear_s = 0.0, cg_s = 0.0;
  double grade = 0.0;  // road grade under the centre of gravity
  double rear_x = 0.0, rear_y = 0.0, heading = 0.0;  // rear axle and yaw (track only)
  double steer = 0.0;
  Car(const VehicleParams& params, double mu)
      : p(params),
        drivetrain(params, mu),
        box(btVector3(btScalar(0.5 * params.length_m), btScalar(0.5 * params.width_m), 0.55f)) {}
};

namespace {
// The chassis boxes only collide with each other (that is a crash); the road carries
// the cars through the wheel rays alone, which Bullet casts with the default group.
constexpr int kGroundGroup = btBroadphaseProxy::DefaultFilter;
constexpr int kChassisGroup = btBroadphaseProxy::CharacterFilter;
constexpr double kBoxBottomClearanceM = 0.18;  // box bottom above the road at rest
constexpr double kBoxHalfHeightM = 0.55;
}  // namespace

PhysicsWorld::PhysicsWorld(const RoadSpec& road, double physics_dt_s)
    : dt_s_(physics_dt_s),
      grade_rad_(std::atan(road.grade_percent / 100.0)),
      mu_scale_(road.friction),
      b_(std::make_unique<Bodies>()) {
  if (road.HasTrack()) {
    // The track's own frame: gravity straight down, grades and bumps in the mesh.
    grade_rad_ = 0.0;
    track_ = std::make_unique<Track>(road.track);
    b_->world.setGravity(btVector3(0, 0, btScalar(-kGravity)));
    mesh_ = std::make_unique<TrackMesh>(*track_, &b_->world, kGroundGroup);
    return;
  }
  // The road frame: x along the road, z normal to it. A grade tilts gravity instead of
  // the plane, so positions stay along the road.
  b_->world.setGravity(btVector3(btScalar(-kGravity * std::sin(grade_rad_)), 0,
                                 btScalar(-kGravity * std::cos(grade_rad_))));
  b_->world.addRigidBody(&b_->ground, kGroundGroup, kGroundGroup);
}

PhysicsWorld::~PhysicsWorld() {
  for (auto& c : cars_) {
    b_->world.removeAction(c->vehicle.get());
    b_->world.removeRigidBody(c->body.get());
  }
  if (!track_) b_->world.removeRigidBody(&b_->ground);
  mesh_.reset();
}

int PhysicsWorld::AddVehicle(const VehicleParams& p, double front_s_m, double v0_mps) {
  auto c = std::make_unique<Car>(p, mu_scale_);
  const double cg_s = front_s_m - p.CgToFrontBumper();
  // The body's origin is its centre of gravity; the box is placed around it.
  btTransform child;
  child.setIdentity();
  child.setOrigin(btVector3(btScalar(p.CgToFrontBumper() - 0.5 * p.length_m), 0,
                            btScalar(kBoxBottomClearanceM + kBoxHalfHeightM - p.cg_height_m)));
  c->shape.addChildShape(child, &c->box);
  const btVector3 inertia(btScalar(p.inertia_x_kgm2), btScalar(p.inertia_y_kgm2),
                          btScalar(p.inertia_z_kgm2));
  btRigidBody::btRigidBodyConstructionInfo ci(btScalar(p.mass_kg), nullptr, &c->shape, inertia);
  c->body = std::make_unique<btRigidBody>(ci);
  btTransform t;
  t.setIdentity();
  if (track_) {
    // On the centreline, along the road and pitched with it.
    const TrackPose pose = track_->At(cg_s);
    t.setOrigin(btVector3(btScalar(pose.x_m), btScalar(pose.y_m), btScalar(pose.z_m + p.cg_height_m)));
    t.setRotation(btQuaternion(btVector3(0, 0, 1), btScalar(pose.heading_rad)) *
                  btQuaternion(btVector3(0, 1, 0), btScalar(-pose.grade_rad)));
    c->cg_s = cg_s;
    c->rear_s = cg_s - (p.wheelbase_m - p.cg_to_front_axle_m);
    c->front_s = front_s_m;
  } else {
    t.setOrigin(btVector3(btScalar(cg_s - offset_m_), 0, btScalar(p.cg_height_m)));
  }
  c->body->setWorldTransform(t);
  c->body->setInterpolationWorldTransform(t);
  c->body->setLinearVelocity(t.getBasis().getColumn(0) * btScalar(v0_mps));
  c->body->setActivationState(DISABLE_DEACTIVATION);
  b_->world.addRigidBody(c->body.get(), kChassisGroup, kChassisGroup);

  btRaycastVehicle::btVehicleTuning tuning;
  tuning.m_suspensionStiffness = btScalar(p.suspension_stiffness);
  tuning.m_suspensionCompression = btScalar(p.damping_compression);
  tuning.m_suspensionDamping = btScalar(p.damping_relaxation);
  // Bullet's side friction holds the car in bends; its friction clip, sqrt((Fx/2)^2 +
  // Fy^2) <= frictionSlip Fz, is the tyre's peak mu, so a car too fast for a bend
  // slides (and shows as off the road). The longitudinal force is ours (Drivetrain,
  // <= mu Fz), which the clip's halved Fx never cuts alone.
  tuning.m_frictionSlip = btScalar(p.tyre.mu * mu_scale_);
  tuning.m_maxSuspensionTravelCm = 50.0f;
  tuning.m_maxSuspensionForce = btScalar(4.0 * p.mass_kg * kGravity);
  c->vehicle = std::make_unique<btRaycastVehicle>(tuning, c->body.get(), &b_->raycaster);
  c->vehicle->setCoordinateSystem(1, 2, 0);  // right = y, up = z, forward = x
  const double a = p.cg_to_front_axle_m, l = p.wheelbase_m, r = p.wheel_radius_m;
  for (int i = 0; i < kWheels; ++i) {
    const bool front = i < 2;
    // Static compression of this axle's springs (force = stiffness * mass * x per wheel),
    // so the car starts at rest on its suspension instead of dropping onto it.
    const double axle_share = front ? (l - a) / l : a / l;
    const double sag = 0.5 * axle_share * kGravity / p.suspension_stiffness;
    const btVector3 conn(btScalar(front ? a : a - l), btScalar((i % 2 == 0 ? 0.5 : -0.5) * p.track_m),
                         btScalar(r + p.suspension_rest_m - sag - p.cg_height_m));
    btWheelInfo& w = c->vehicle->addWheel(conn, btVector3(0, 0, -1), btVector3(0, -1, 0),
                                          btScalar(p.suspension_rest_m), btScalar(r), tuning, front);
    w.m_rollInfluence = 0.1f;
  }
  c->drivetrain.Reset(v0_mps);
  b_->world.addAction(c->vehicle.get());
  // Cast the wheel rays once, so wheel contact is known before the first step (the
  // suspension forces, which the first step reads, are still zero either way).
  for (int i = 0; i < kWheels; ++i) {
    btWheelInfo& w = c->vehicle->getWheelInfo(i);
    c->vehicle->updateWheelTransformsWS(w, false);
    c->vehicle->rayCast(w);
  }
  Locate(c.get());
  cars_.push_back(std::move(c));
  touching_.assign(cars_.size(), std::vector<bool>(cars_.size(), false));
  return static_cast<int>(cars_.size()) - 1;
}

void PhysicsWorld::SetPedals(int i, double throttle, double brake) {
  cars_[i]->throttle = throttle;
  cars_[i]->brake = brake;
}

void PhysicsWorld::Step() {
  for (auto& c : cars_) {
    const VehicleParams& p = c->p;
    WheelArray fz, fx;
    for (int w = 0; w < kWheels; ++w) {
      fz[w] = c->vehicle->getWheelInfo(w).m_raycastInfo.m_isInContact
                  ? c->vehicle->getWheelInfo(w).m_wheelsSuspensionForce
                  : 0.0;
    }
    const double v = Speed(static_cast<int>(&c - cars_.data()));
    if (track_) {
      c->steer = PurePursuitSteerRad(*track_, steering_, c->rear_x, c->rear_y, c->heading, c->rear_s, v,
                                     p.wheelbase_m);
      c->vehicle->setSteeringValue(btScalar(c->steer), 0);
      c->vehicle->setSteeringValue(btScalar(c->steer), 1);
    }
    c->drivetrain.Step(c->throttle, c->brake, v, fz, dt_s_, &fx);
    // The tyre force is a force: engine force is how Bullet takes it, so braking does
    // not depend on the step size. Bullet's own brake (an impulse per step, ignored
    // while engine force is non-zero) is not used: at rest the locked wheels' slip force
    // (Drivetrain) holds the car, a viscous hold that creeps on a grade at
    // m g sin(grade) / (4 slip_stiffness Fz / min_slip_speed), ~4 mm/s on 5 %.
    for (int w = 0; w < kWheels; ++w) {
      c->vehicle->applyEngineForce(btScalar(fx[w]), w);
      c->vehicle->setBrake(0, w);
    }
    // Drag and rolling resistance act on the chassis; the grade is in gravity.
    const double resist = AeroDragN(p, v, kAirDensity) + RollingResistanceN(p, v, c->grade, kGravity);
    const btVector3 fwd = c->body->getWorldTransform().getBasis().getColumn(0);
    c->body->applyCentralForce(fwd * btScalar(-resist));
  }
  b_->world.stepSimulation(btScalar(dt_s_), 0);
  for (auto& row : touching_) row.assign(row.size(), false);
  btDispatcher* d = b_->world.getDispatcher();
  for (int m = 0; m < d->getNumManifolds(); ++m) {
    const btPersistentManifold* mf = d->getManifoldByIndexInternal(m);
    int ia = -1, ib = -1;
    for (size_t i = 0; i < cars_.size(); ++i) {
      if (mf->getBody0() == cars_[i]->body.get()) ia = static_cast<int>(i);
      if (mf->getBody1() == cars_[i]->body.get()) ib = static_cast<int>(i);
    }
    if (ia < 0 || ib < 0) continue;
    for (int k = 0; k < mf->getNumContacts(); ++k) {
      if (mf->getContactPoint(k).getDistance() <= 0) touching_[ia][ib] = touching_[ib][ia] = true;
    }
  }
  if (!track_) Rebase();
  for (auto& c : cars_) Locate(c.get());
}

void PhysicsWorld::Locate(Car* c) const {
  const btTransform& t = c->body->getWorldTransform();
  const btVector3 fwd = t.getBasis().getColumn(0);
  const VehicleParams& p = c->p;
  if (!track_) {
    c->grade = grade_rad_;
    c->cg_s = offset_m_ + t.getOrigin().x();
    c->front_s = c->cg_s + p.CgToFrontBumper();
    c->lateral = t.getOrigin().y() + fwd.y() * btScalar(p.CgToFrontBumper());
    return;
  }
  const btVector3 front = t.getOrigin() + fwd * btScalar(p.CgToFrontBumper());
  const btVector3 rear = t.getOrigin() - fwd * btScalar(p.wheelbase_m - p.cg_to_front_axle_m);
  double lateral_cg, lateral_rear;
  track_->Project(front.x(), front.y(), c->front_s, &c->front_s, &c->lateral);
  track_->Project(t.getOrigin().x(), t.getOrigin().y(), c->cg_s, &c->cg_s, &lateral_cg);
  track_->Project(rear.x(), rear.y(), c->rear_s, &c->rear_s, &lateral_rear);
  c->grade = track_->GradeRad(c->cg_s);
  c->rear_x = rear.x();
  c->rear_y = rear.y();
  c->heading = std::atan2(fwd.y(), fwd.x());
}

void PhysicsWorld::Rebase() {
  // Shifting by a power of two keeps coordinates in [256, 1024) exact (Sterbenz).
  constexpr double kShift = 512.0;
  if (cars_.empty() || cars_.front()->body->getWorldTransform().getOrigin().x() < kShift) return;
  for (auto& c : cars_) {
    btTransform t = c->body->getWorldTransform();
    t.getOrigin().setX(t.getOrigin().x() - btScalar(kShift));
    c->body->setWorldTransform(t);
    c->body->setInterpolationWorldTransform(t);
  }
  offset_m_ += kShift;
}

double PhysicsWorld::FrontS(int i) const { return cars_[i]->front_s; }
double PhysicsWorld::LateralM(int i) const { return cars_[i]->lateral; }
double PhysicsWorld::GradeRad(int i) const { return cars_[i]->grade; }
double PhysicsWorld::SteerRad(int i) const { return cars_[i]->steer; }

int PhysicsWorld::WheelsInContact(int i) const {
  int n = 0;
  for (int w = 0; w < kWheels; ++w) n += cars_[i]->vehicle->getWheelInfo(w).m_raycastInfo.m_isInContact ? 1 : 0;
  return n;
}

double PhysicsWorld::Speed(int i) const {
  const btRigidBody& b = *cars_[i]->body;
  return b.getLinearVelocity().dot(b.getWorldTransform().getBasis().getColumn(0));
}

double PhysicsWorld::Height(int i) const {
  const double z = cars_[i]->body->getWorldTransform().getOrigin().z();
  return track_ ? z - track_->HeightM(cars_[i]->cg_s) : z;
}
const Drivetrain& PhysicsWorld::drivetrain(int i) const { return cars_[i]->drivetrain; }
const VehicleParams& PhysicsWorld::params(int i) const { return cars_[i]->p; }
double PhysicsWorld::throttle(int i) const { return cars_[i]->throttle; }
double PhysicsWorld::brake(int i) const { return cars_[i]->brake; }
bool PhysicsWorld::Touching(int a, int b) const { return touching_[a][b]; }

}  // namespace mixsim
