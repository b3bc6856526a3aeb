#include "fourws/sim/mujoco_plant.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "fourws/angles.hpp"
#include "sim_validation.hpp"

namespace fourws::sim {

namespace {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
struct VfsDeleter {
  void operator()(mjVFS* v) const {
    mj_deleteVFS(v);
    delete v;
  }
};

// MJCF text -> mjModel through MuJoCo's virtual file system (no file on disk). MuJoCo's own
// MuJoCo 2.2 swaps its process-wide error handlers while it compiles a model: every load in
// the process goes through this one mutex (as Ipopt's solves do), so plants may be built from
// several threads.
std::mutex& mujocoLoadMutex() {
  static std::mutex m;
  return m;
}

// message (from mj_loadXML's error buffer) becomes std::invalid_argument.
std::unique_ptr<mjModel, ModelDeleter> loadModel(const std::string& xml) {
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);  // ~2 MB of file table: on the heap
  mj_defaultVFS(vfs.get());
  const char* name = "fourws_robot.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw std::invalid_argument("MuJoCo model: cannot create the in-memory MJCF file");
  const int idx = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[idx], xml.data(), xml.size());
  std::array<char, 1024> err{};
  mjModel* m = nullptr;
  {
    const std::lock_guard<std::mutex> lock(mujocoLoadMutex());
    m = mj_loadXML(name, vfs.get(), err.data(), static_cast<int>(err.size()));
  }
  if (!m) throw std::invalid_argument(std::string("MuJoCo rejected the robot model: ") + err.data());
  return std::unique_ptr<mjModel, ModelDeleter>(m);
}

int requireId(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::invalid_argument("MuJoCo robot model lacks " + name);
  return id;
}

// mj_warning prints (and logs to MUJOCO_LOG.TXT) only a warning's first occurrence; starting
// every counter at 1 keeps MuJoCo silent without touching its process-wide handlers. A
// divergence (bad qpos/qvel/qacc) resets mjData, which zeroes the counters: see diverged().
void silenceWarnings(mjData* d) {
  for (int i = 0; i < mjNWARNING; ++i) d->warning[i].number = 1;
}
bool diverged(const mjData* d) {
  return d->warning[mjWARN_BADQPOS].number != 1 || d->warning[mjWARN_BADQVEL].number != 1 ||
         d->warning[mjWARN_BADQACC].number != 1 || d->warning[mjWARN_INERTIA].number != 1;
}

}  // namespace

MujocoModelInfo loadMujocoModelFile(const std::string& path) {
  std::array<char, 1024> err{};
  std::unique_ptr<mjModel, ModelDeleter> m;
  {
    const std::lock_guard<std::mutex> lock(mujocoLoadMutex());
    m.reset(mj_loadXML(path.c_str(), nullptr, err.data(), static_cast<int>(err.size())));
  }
  if (!m) throw std::invalid_argument(path + ": MuJoCo rejected the model: " + err.data());
  return {m->nbody, m->njnt, m->ngeom, m->nu, m->opt.timestep};
}

struct MujocoPlant::Impl {
  Impl(const RobotGeometry& g, const ActuatorModel& act, const Dynamics& dy,
       const MujocoPlantOptions& o)
      : geom(g), dyn(dy), opt(o), initial_actuators(act, o.seed), actuators(initial_actuators) {
    detail::requireFinitePositive("timestep", opt.timestep);
    const ActuatorModel& am = actuators.model();
    xml = mujocoModelXml(geom, dyn, am.limits.steer_min, am.limits.steer_max, opt.timestep,
                         opt.servos);
    model = loadModel(xml);
    data.reset(mj_makeData(model.get()));
    if (!data) throw std::invalid_argument("MuJoCo: cannot allocate the simulation data");
    const mjModel* m = model.get();
    const int root = requireId(m, mjOBJ_JOINT, "root");
    root_qpos = m->jnt_qposadr[root];
    root_dof = m->jnt_dofadr[root];
    chassis_body = m->jnt_bodyid[root];
    for (int i = 0; i < kWheels; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const std::string n = std::to_string(i + 1);
      const int steer = requireId(m, mjOBJ_JOINT, "steer" + n);
      const int spin = requireId(m, mjOBJ_JOINT, "spin" + n);
      steer_qpos[k] = m->jnt_qposadr[steer];
      steer_dof[k] = m->jnt_dofadr[steer];
      spin_dof[k] = m->jnt_dofadr[spin];
      module_body[k] = requireId(m, mjOBJ_BODY, "module" + n);
      wheel_body[k] = requireId(m, mjOBJ_BODY, "wheel" + n);
      tyre_geom[k] = requireId(m, mjOBJ_GEOM, "tyre" + n);
      steer_act[k] = requireId(m, mjOBJ_ACTUATOR, "steer" + n);
      drive_act[k] = requireId(m, mjOBJ_ACTUATOR, "drive" + n);
    }
    base_gainprm.assign(m->actuator_gainprm, m->actuator_gainprm + mjNGAIN * m->nu);
    base_biasprm.assign(m->actuator_biasprm, m->actuator_biasprm + mjNBIAS * m->nu);
    base_damping.assign(m->dof_damping, m->dof_damping + m->nv);
    base_friction.assign(m->geom_friction, m->geom_friction + 3 * m->ngeom);
  }

  // Faults act on the model's parameters, rebuilt from the ones it was compiled with.
  void setFaults(const PlantFaults& f) {
    f.validate();
    mjModel* m = model.get();
    for (std::size_t k = 0; k < kWheels; ++k)
      if (f.steer_stuck[k] && !faults.steer_stuck[k]) stuck_delta[k] = data->qpos[steer_qpos[k]];
    std::copy(base_gainprm.begin(), base_gainprm.end(), m->actuator_gainprm);
    std::copy(base_biasprm.begin(), base_biasprm.end(), m->actuator_biasprm);
    std::copy(base_damping.begin(), base_damping.end(), m->dof_damping);
    for (int g = 0; g < m->ngeom; ++g)
      m->geom_friction[3 * g] = base_friction[static_cast<std::size_t>(3 * g)] * f.friction_scale;
    for (std::size_t k = 0; k < kWheels; ++k) {
      if (!f.drive_lost[k]) continue;
      const int a = drive_act[k];
      std::fill(m->actuator_gainprm + mjNGAIN * a, m->actuator_gainprm + mjNGAIN * (a + 1), 0.0);
      std::fill(m->actuator_biasprm + mjNBIAS * a, m->actuator_biasprm + mjNBIAS * (a + 1), 0.0);
      m->dof_damping[spin_dof[k]] = 0.0;
    }
    faults = f;
  }

  void reset(const Pose2& pose, const PerWheel<double>& start_delta) {
    detail::requireStart(pose, start_delta, actuators.model());
    mjModel* m = model.get();
    mjData* d = data.get();
    setFaults(PlantFaults{});
    mj_resetData(m, d);
    silenceWarnings(d);
    // Body frame on the floor (kinematics.md origin), tyres just touching it.
    d->qpos[root_qpos + 0] = pose.x;
    d->qpos[root_qpos + 1] = pose.y;
    d->qpos[root_qpos + 2] = 0.0;
    d->qpos[root_qpos + 3] = std::cos(0.5 * pose.yaw);
    d->qpos[root_qpos + 4] = 0.0;
    d->qpos[root_qpos + 5] = 0.0;
    d->qpos[root_qpos + 6] = std::sin(0.5 * pose.yaw);
    for (std::size_t k = 0; k < kWheels; ++k) {
      d->qpos[steer_qpos[k]] = start_delta[k];
      setpoint[k] = WheelState{start_delta[k], 0.0, 0.0};
    }
    actuators = initial_actuators;  // the seeded noise stream restarts
    state = PlantState{};
    setControls();
    mj_forward(m, d);
    readState();
  }

  // Servo law, per wheel: steering kp (delta_set - q) + kv (rate_set - qdot), drive
  // kv (V_set / r - spin rate), each clamped to its torque limit.
  void setControls() {
    mjData* d = data.get();
    const double kp = dyn.steer_kp, kv = dyn.steer_kv, kd = dyn.drive_kv;
    for (std::size_t k = 0; k < kWheels; ++k) {
      const WheelState& s = setpoint[k];
      const double spin_set = s.V / dyn.wheel_radius;
      if (opt.servos == MujocoServos::Implicit) {
        // MJCF affine servos: kp (ctrl - q) - kv qdot with ctrl = delta_set + (kv / kp) rate_set.
        d->ctrl[steer_act[k]] = s.delta + kv / kp * s.delta_rate;
        d->ctrl[drive_act[k]] = spin_set;
        continue;
      }
      // EulerDamped: joint damping supplies -kv qdot at the end of the step (implicitly); the
      // motor adds the rest of the servo law or, at the torque limit, the limit plus the damping
      // at the start of the step (so, like the implicit integrator's linearisation, a saturated
      // servo delivers kv qddot h less than its limit).
      const double q = d->qpos[steer_qpos[k]], qd = d->qvel[steer_dof[k]];
      const double steer = kp * (s.delta - q) + kv * (s.delta_rate - qd);
      d->ctrl[steer_act[k]] = std::abs(steer) <= dyn.steer_torque_max
                                  ? kp * (s.delta - q) + kv * s.delta_rate
                                  : std::copysign(dyn.steer_torque_max, steer) + kv * qd;
      const double w = d->qvel[spin_dof[k]];
      const double drive = kd * (spin_set - w);
      d->ctrl[drive_act[k]] = std::abs(drive) <= dyn.drive_torque_max
                                  ? kd * spin_set
                                  : std::copysign(dyn.drive_torque_max, drive) + kd * w;
      if (faults.drive_lost[k]) d->ctrl[drive_act[k]] = 0.0;
    }
  }

  void step(const PerWheel<double>& delta_cmd, const PerWheel<double>& V_cmd, double control_dt) {
    detail::requireFinitePositive("control_dt", control_dt);
    actuators.setCommand(delta_cmd, V_cmd);
    mjModel* m = model.get();
    mjData* d = data.get();
    const double n_real = std::ceil(control_dt / opt.timestep * (1.0 - 1e-12));
    const long n = std::max(1L, static_cast<long>(n_real));
    const double h = control_dt / static_cast<double>(n);
    m->opt.timestep = h;
    for (long s = 0; s < n; ++s) {
      actuators.advance(setpoint, h);
      for (std::size_t k = 0; k < kWheels; ++k)
        if (faults.steer_stuck[k]) setpoint[k] = WheelState{stuck_delta[k], 0.0, setpoint[k].V};
      setControls();
      mj_step(m, d);
      if (diverged(d))
        throw std::runtime_error("MujocoPlant: the simulation diverged (MuJoCo reset it); reset the plant");
    }
    mj_forward(m, d);  // positions, velocities and contact forces of one instant
    state.t += control_dt;
    readState();
  }

  void readState() {
    const mjModel* m = model.get();
    const mjData* d = data.get();
    const mjtNum* q = d->qpos + root_qpos;
    const mjtNum* v = d->qvel + root_dof;
    state.pose.x = q[0];
    state.pose.y = q[1];
    state.pose.yaw = wrapToPi(std::atan2(2.0 * (q[3] * q[6] + q[4] * q[5]),
                                         1.0 - 2.0 * (q[5] * q[5] + q[6] * q[6])));
    // Free joint: linear velocity in the world frame, angular in the body frame.
    mjtNum v_body[3];
    mju_rotVecMatT(v_body, v, d->xmat + 9 * chassis_body);
    state.twist = Twist{v_body[0], v_body[1], v[5]};

    const double r = dyn.wheel_radius;
    for (std::size_t k = 0; k < kWheels; ++k) {
      WheelState& w = state.wheels[k];
      w.delta = d->qpos[steer_qpos[k]];
      w.delta_rate = d->qvel[steer_dof[k]];
      w.V = d->qvel[spin_dof[k]] * r;
      // The drive's torque: the actuator's force, less the joint damping that stands for the
      // servo's velocity gain under EulerDamped (0 when the drive is lost).
      state.drive_torque[k] = d->actuator_force[drive_act[k]] -
                              m->dof_damping[spin_dof[k]] * d->qvel[spin_dof[k]];

      WheelContact& c = state.contact[k];
      c = WheelContact{};
      // Hub velocity (wheel centre, world frame) against the module's heading and lateral axes.
      mjtNum vel[6];
      mj_objectVelocity(m, d, mjOBJ_XBODY, wheel_body[k], vel, 0);
      const mjtNum* R = d->xmat + 9 * module_body[k];  // columns: heading x, lateral y
      const double v_long = vel[3] * R[0] + vel[4] * R[3] + vel[5] * R[6];
      const double v_lat = vel[3] * R[1] + vel[4] * R[4] + vel[5] * R[7];
      c.slip_speed = w.V - v_long;
      c.slip_angle = std::hypot(v_long, v_lat) < 1e-2 ? 0.0 : std::atan2(v_lat, std::abs(v_long));
    }
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& con = d->contact[i];
      for (std::size_t k = 0; k < kWheels; ++k) {
        if (con.geom1 != tyre_geom[k] && con.geom2 != tyre_geom[k]) continue;
        mjtNum f[6];
        mj_contactForce(m, d, i, f);  // contact frame: normal, then the two tangents
        WheelContact& c = state.contact[k];
        c.in_contact = true;
        c.normal_force += f[0];
        c.tangential_force += std::hypot(f[1], f[2]);  // one contact per ellipsoid tyre
      }
    }
    for (WheelContact& c : state.contact)
      if (c.in_contact && c.normal_force > 0.0)
        c.utilization =
            c.tangential_force / (dyn.mu_ground * faults.friction_scale * c.normal_force);
  }

  RobotGeometry geom;
  Dynamics dyn;
  MujocoPlantOptions opt;
  Actuators initial_actuators;  // as constructed: reset() restarts from it
  Actuators actuators;
  std::string xml;
  std::unique_ptr<mjModel, ModelDeleter> model;
  std::unique_ptr<mjData, DataDeleter> data;
  int root_qpos = 0, root_dof = 0, chassis_body = 0;
  PerWheel<int> steer_qpos{}, steer_dof{}, spin_dof{}, module_body{}, wheel_body{},
      tyre_geom{}, steer_act{}, drive_act{};
  PerWheel<WheelState> setpoint{};
  PlantState state;
  std::vector<mjtNum> base_gainprm, base_biasprm, base_damping, base_friction;
  PlantFaults faults;
  PerWheel<double> stuck_delta{};
};

MujocoPlant::MujocoPlant(const RobotGeometry& geom, const ActuatorModel& act, const Dynamics& dyn,
                         const MujocoPlantOptions& opt, const Pose2& start,
                         const PerWheel<double>& start_delta)
    : impl_(std::make_unique<Impl>(geom, act, dyn, opt)) {
  impl_->reset(start, start_delta);
}

MujocoPlant::~MujocoPlant() = default;
MujocoPlant::MujocoPlant(MujocoPlant&&) noexcept = default;
MujocoPlant& MujocoPlant::operator=(MujocoPlant&&) noexcept = default;

void MujocoPlant::reset(const Pose2& pose, const PerWheel<double>& start_delta) {
  impl_->reset(pose, start_delta);
}

void MujocoPlant::step(const PerWheel<double>& delta_cmd, const PerWheel<double>& V_cmd,
                       double control_dt) {
  impl_->step(delta_cmd, V_cmd, control_dt);
}

const PlantState& MujocoPlant::state() const { return impl_->state; }
void MujocoPlant::setFaults(const PlantFaults& faults) { impl_->setFaults(faults); }
const PlantFaults& MujocoPlant::faults() const { return impl_->faults; }
const Dynamics& MujocoPlant::dynamics() const { return impl_->dyn; }
const ActuatorModel& MujocoPlant::actuators() const { return impl_->actuators.model(); }
const PerWheel<double>& MujocoPlant::steeringBias() const { return impl_->actuators.steeringBias(); }
const std::string& MujocoPlant::modelXml() const { return impl_->xml; }

}  // namespace fourws::sim
