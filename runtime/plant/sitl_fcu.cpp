#include "plant/sitl_fcu.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "fcu/mavlink_link.hpp"
#include "fcu/msp_link.hpp"
#include "fcu/tcp_transport.hpp"
#include "fcu/udp_transport.hpp"

namespace loong::plant {
namespace {

constexpr int kQuat = 3;
constexpr int kRate = 10;
constexpr long kMaxArmingTicks = 1000;  // 10 s of link time

double thrust_max(const models::QuadrotorParams& p) {
  double s = 0.0;
  for (const auto& r : p.rotors) s += r.thrust_max;
  return s;
}

SitlConfig completed(SitlConfig c, const PlantConfig& plant) {
  if (!c.sticks.thrust.valid())
    c.sticks.thrust = *fcu::ThrustCurve::quadratic(thrust_max(plant.params), 1.0);
  if (!(c.limits.max_collective > 0.0)) c.limits.max_collective = c.sticks.thrust.max_thrust();
  return c;
}

// The vehicle as the FCU's estimator reports it: Z-Y-X Euler angles and the gyro.
fcu::SitlVehicleState vehicle_of(const Eigen::VectorXd& x) {
  fcu::SitlVehicleState v;
  const double w = x[kQuat], qx = x[kQuat + 1], qy = x[kQuat + 2], qz = x[kQuat + 3];
  v.attitude = {std::atan2(2 * (w * qx + qy * qz), 1 - 2 * (qx * qx + qy * qy)),
                std::asin(std::clamp(2 * (w * qy - qz * qx), -1.0, 1.0)),
                std::atan2(2 * (w * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz))};
  v.body_rate = {x[kRate], x[kRate + 1], x[kRate + 2]};
  return v;
}

}  // namespace

fcu::StickMapping SitlConfig::default_sticks() {
  fcu::StickMapping m;
  m.roll = {.rc_rate = 1.0, .super_rate = 0.83, .expo = 0.0};
  m.pitch = m.roll;
  m.yaw = {.rc_rate = 1.0, .super_rate = 0.4, .expo = 0.0};
  return m;
}

SitlFcu::SitlFcu(SitlConfig config, PlantConfig plant, GeneratedModelFunctions model)
    : config_(completed(std::move(config), plant)),
      inner_(fcu::SetpointKind::kBodyRate, std::move(plant), model) {
  std::string error;
  if (config_.protocol == SitlProtocol::kMsp) {
    fcu::MspSitlConfig s;
    s.host = config_.host;
    s.port = config_.port;
    s.rc = config_.rc;
    s.sticks = config_.sticks;
    server_ = fcu::MspSitlServer::create(s, &error);
  } else {
    fcu::MavlinkSitlConfig s;
    s.host = config_.host;
    s.port = config_.port;
    s.thrust = config_.sticks.thrust;
    server_ = fcu::MavlinkSitlServer::create(s, &error);
  }
  if (!server_) throw std::runtime_error("sitl: " + error);
  if (config_.hang_guard_ms < 1) throw std::runtime_error("sitl: hang_guard_ms must be >= 1");
}

SitlFcu::~SitlFcu() {
  if (link_) link_->shutdown();
}

fcu::TimePoint SitlFcu::link_now() const {
  return fcu::TimePoint{} + link_ticks_ * std::chrono::milliseconds(10);
}

void SitlFcu::connect() {
  if (link_) link_->shutdown();
  link_.reset();
  transport_.reset();
  std::string error;
  const double hover = inner_.plant().config().params.mass * inner_.plant().config().params.gravity;
  if (config_.protocol == SitlProtocol::kMsp) {
    auto tcp =
        fcu::TcpTransport::connect(config_.host, server_->port(), config_.hang_guard_ms, &error);
    if (!tcp) throw std::runtime_error("sitl: " + error);
    transport_ = std::move(tcp);
    fcu::MspLinkConfig c;
    c.version = config_.msp_version;
    c.rc = config_.rc;
    c.sticks = config_.sticks;
    c.limits = config_.limits;
    c.failsafe_collective = 0.9 * hover;
    link_ = fcu::MspFcuLink::create(c, *transport_, &error);
  } else {
    fcu::UdpConfig u;
    u.local_host = config_.host;
    u.remote_host = config_.host;
    u.remote_port = server_->port();
    auto udp = fcu::UdpTransport::open(u, &error);
    if (!udp) throw std::runtime_error("sitl: " + error);
    transport_ = std::move(udp);
    fcu::MavlinkLinkConfig c;
    c.thrust = config_.sticks.thrust;
    c.limits = config_.limits;
    c.failsafe_collective = 0.9 * hover;
    link_ = fcu::MavlinkFcuLink::create(c, *transport_, &error);
  }
  if (!link_) throw std::runtime_error("sitl: " + error);
}

void SitlFcu::reset(const Eigen::VectorXd& state) {
  inner_.reset(state);
  last_ = inner_.last_step();
  ticks_ = 0;
  connect();
  // Arming over the wire, the plant held (the vehicle "hovers" until the trial starts).
  link_->request_arm(link_now());
  for (arming_ticks_ = 0; arming_ticks_ < kMaxArmingTicks; ++arming_ticks_) {
    link_->update(link_now());
    if (!server_->pump(config_.hang_guard_ms))
      throw std::runtime_error("sitl: no frame from the link while arming");
    server_->set_vehicle(vehicle_of(inner_.plant().state()));
    ++link_ticks_;
    if (link_->state().phase == fcu::LinkPhase::kArmed) break;
  }
  if (link_->state().phase != fcu::LinkPhase::kArmed)
    throw std::runtime_error(std::string("sitl: the link did not arm over the wire (phase ") +
                             fcu::to_string(link_->state().phase) + ")");
}

fcu::SetpointStatus SitlFcu::send(const fcu::Setpoint& setpoint, fcu::TimePoint /*now*/) {
  if (!link_) return fcu::SetpointStatus::kRejectedNotArmed;  // reset() connects
  return link_->send(setpoint, link_now());
}

void SitlFcu::update(fcu::TimePoint now) {
  const double tick = inner_.plant().tick();
  const long target = std::lround(sim_seconds(now) / tick);
  while (link_ && ticks_ < target && last_.status == PlantStatus::kOk) wire_tick();
}

void SitlFcu::wire_tick() {
  link_->update(link_now());
  if (!server_->pump(config_.hang_guard_ms)) {
    last_.status = PlantStatus::kIntegrationFailed;
    last_.message = "sitl: no setpoint frame from the link within " +
                    std::to_string(config_.hang_guard_ms) + " ms";
    return;
  }
  const fcu::SitlCommand& c = server_->command();
  fcu::BodyRateSetpoint sp = c.setpoint;
  if (c.armed && c.level) {
    const fcu::SitlVehicleState v = vehicle_of(inner_.plant().state());
    sp.rate = {-config_.level_gain * v.attitude[0], -config_.level_gain * v.attitude[1], 0.0};
  }
  inner_.send(sp, {});
  ++ticks_;
  ++link_ticks_;
  inner_.update(sim_time_point(ticks_ * inner_.plant().tick()));
  last_ = inner_.last_step();
  server_->set_vehicle(vehicle_of(inner_.plant().state()));
}

void SitlFcu::request_arm(fcu::TimePoint /*now*/) {
  if (link_) link_->request_arm(link_now());
}
void SitlFcu::request_disarm(fcu::TimePoint /*now*/) {
  if (link_) link_->request_disarm(link_now());
}
void SitlFcu::shutdown() {
  if (link_) link_->shutdown();
}
const fcu::FcuState& SitlFcu::state() const {
  return link_ ? link_->state() : inner_.state();
}
const fcu::FcuLinkCounters& SitlFcu::counters() const {
  return link_ ? link_->counters() : inner_.counters();
}

}  // namespace loong::plant
