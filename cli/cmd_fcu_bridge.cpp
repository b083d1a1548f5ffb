// `loong fcu-bridge`: the runtime's FCU link against an endpoint.
//   --sitl   the simulator plays the FCU behind a real local socket at the endpoint (MSP over
//            TCP like Betaflight SITL on 5761, MAVLink over UDP like PX4 SITL) and the whole
//            stack (front end, MPCC, body-rate shaper, wire link) flies the mission over it, in
//            lock step with the 100 Hz control loop; the summary and JSON of `loong sim`.
//   without  a link check against a real FCU (or its SITL build): connect, stream the link's
//            frames at --rate for --duration seconds in real time, report what the FCU sends
//            (alive, armed, attitude, gyro) and the counters; --arm runs the arming sequence and
//            holds zero body rates at --collective newtons (props off on a bench!), then the
//            disarm burst. Exit 1 when the FCU never answered or did not arm when asked.
#include <fmt/core.h>
#include <poll.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>
#include <string>
#include <thread>

#include "airframe/airframe.hpp"
#include "commands.hpp"
#include "fcu/mavlink_link.hpp"
#include "fcu/msp_link.hpp"
#include "fcu/serial_transport.hpp"
#include "fcu/tcp_transport.hpp"
#include "fcu/udp_transport.hpp"
#include "fcu_endpoint.hpp"
#include "plant/sitl_fcu.hpp"
#include "plot/atomic_file.hpp"
#include "shipped_files.hpp"

namespace loong::cli {
namespace {

struct BridgeArgs {
  std::string protocol, endpoint;
  double rate = 100.0, poll_rate = 20.0;  // Hz
  bool sitl = false;
  // SITL mission
  SitlMission mission;
  // link check
  double duration = 3.0;  // s
  bool arm = false;
  double collective = 0.0;  // N while armed
};

std::unique_ptr<fcu::Transport> open_transport(const FcuEndpoint& e) {
  std::string error;
  std::unique_ptr<fcu::Transport> t;
  switch (e.kind) {
    case EndpointKind::kTcp:
      t = fcu::TcpTransport::connect(e.host, e.port, 2000, &error);
      break;
    case EndpointKind::kUdp: {
      fcu::UdpConfig u;
      u.local_host = "0.0.0.0";
      u.remote_host = e.host;
      u.remote_port = e.port;
      t = fcu::UdpTransport::open(u, &error);
      break;
    }
    case EndpointKind::kSerial:
      t = fcu::SerialTransport::open(e.device, e.baud, &error);
      break;
  }
  if (!t) throw std::runtime_error(fmt::format("cannot open the endpoint: {}", error));
  return t;
}

std::chrono::nanoseconds period_of(double hz) {
  return std::chrono::nanoseconds(static_cast<long long>(std::llround(1e9 / hz)));
}

int link_check(const BridgeArgs& a, FcuProtocol protocol, const FcuEndpoint& e) {
  const airframe::Airframe af = airframe::load_airframe(
      a.mission.airframe.empty() ? default_airframe_path() : a.mission.airframe);
  double t_max = 0.0;
  for (const auto& r : af.params.rotors) t_max += r.thrust_max;
  if (!(a.collective >= 0.0 && a.collective <= t_max))
    throw std::runtime_error(
        fmt::format("--collective must be in [0, {:.2f}] N (the airframe's "
                    "summed thrust_max), got {}",
                    t_max, a.collective));
  const std::unique_ptr<fcu::Transport> transport = open_transport(e);
  fcu::SetpointLimits limits;
  limits.max_collective = t_max;
  limits.max_body_rate = {af.limits.body_rate_max.x(), af.limits.body_rate_max.y(),
                          af.limits.body_rate_max.z()};
  std::string error;
  std::unique_ptr<fcu::FcuLink> link;
  if (protocol == FcuProtocol::kMsp) {
    fcu::MspLinkConfig c;
    c.sticks = plant::SitlConfig::default_sticks();
    c.sticks.thrust = *fcu::ThrustCurve::quadratic(t_max, 1.0);
    c.limits = limits;
    c.send_period = period_of(a.rate);
    c.poll_period = period_of(a.poll_rate);
    link = fcu::MspFcuLink::create(c, *transport, &error);
  } else {
    fcu::MavlinkLinkConfig c;
    c.thrust = *fcu::ThrustCurve::quadratic(t_max, 1.0);
    c.limits = limits;
    c.send_period = period_of(a.rate);
    link = fcu::MavlinkFcuLink::create(c, *transport, &error);
  }
  if (!link) throw std::runtime_error(error);
  using Clock = fcu::Clock;
  const auto t0 = Clock::now();
  const auto end =
      t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(a.duration));
  if (a.arm) link->request_arm(t0);
  bool was_armed = false;
  const auto period = period_of(a.rate);
  for (auto now = t0; now < end; now = Clock::now()) {
    link->update(now);
    if (link->state().phase == fcu::LinkPhase::kArmed) {
      was_armed = true;
      fcu::BodyRateSetpoint sp;
      sp.collective = a.collective;
      link->send(sp, now);
    }
    pollfd p{transport->fd(), POLLIN, 0};
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(period).count();
    ::poll(&p, 1, static_cast<int>(std::max<long long>(1, left)));
  }
  const fcu::FcuState s = link->state();
  const fcu::FcuLinkCounters c = link->counters();
  link->shutdown();
  constexpr double deg = 180.0 / std::numbers::pi;
  fmt::print(
      "fcu-bridge {} at {}: FCU {} ; armed {} ; attitude {:.1f} {:.1f} {:.1f} deg ; gyro "
      "{:.1f} {:.1f} {:.1f} deg/s ; frames sent {} dropped {} ; transport errors {} ; "
      "error replies {}\n",
      a.protocol, a.endpoint, s.fcu_alive ? "alive" : "silent", was_armed ? "yes" : "no",
      s.attitude[0] * deg, s.attitude[1] * deg, s.attitude[2] * deg, s.body_rate[0] * deg,
      s.body_rate[1] * deg, s.body_rate[2] * deg, c.frames_sent, c.frames_dropped,
      c.transport_errors, c.error_replies);
  if (!a.mission.json.empty()) {
    nlohmann::json j = {{"protocol", a.protocol},
                        {"endpoint", a.endpoint},
                        {"fcu_alive", s.fcu_alive},
                        {"armed", was_armed},
                        {"attitude_rad", s.attitude},
                        {"body_rate_rad_s", s.body_rate},
                        {"frames_sent", c.frames_sent},
                        {"frames_dropped", c.frames_dropped},
                        {"transport_errors", c.transport_errors},
                        {"error_replies", c.error_replies},
                        {"arm_failures", c.arm_failures}};
    plot::write_file_atomically(a.mission.json, j.dump(2) + "\n");
  }
  if (!s.fcu_alive) {
    fmt::print(stderr, "loong fcu-bridge: no valid frame from the FCU at {}\n", a.endpoint);
    return 1;
  }
  if (a.arm && !was_armed) {
    fmt::print(stderr, "loong fcu-bridge: the FCU did not confirm ARM\n");
    return 1;
  }
  return 0;
}

int run_bridge(const BridgeArgs& a) {
  const FcuProtocol protocol = parse_fcu_protocol(a.protocol);
  const FcuEndpoint e = parse_fcu_endpoint(a.endpoint, a.sitl);
  if (!(a.rate >= 1.0 && a.rate <= 1000.0))
    throw std::runtime_error(fmt::format("--rate must be in [1, 1000] Hz, got {}", a.rate));
  if (!(a.poll_rate >= 0.1 && a.poll_rate <= a.rate))
    throw std::runtime_error(
        fmt::format("--poll-rate must be in [0.1, --rate] Hz, got {}", a.poll_rate));
  if (a.sitl) {
    const EndpointKind want =
        protocol == FcuProtocol::kMsp ? EndpointKind::kTcp : EndpointKind::kUdp;
    if (e.kind != want)
      throw std::runtime_error(
          fmt::format("--sitl serves {} over {} (like {}), got a {} endpoint",
                      protocol == FcuProtocol::kMsp ? "MSP" : "MAVLink", to_string(want),
                      protocol == FcuProtocol::kMsp ? "Betaflight SITL on tcp 5761" : "PX4 SITL",
                      to_string(e.kind)));
    if (a.rate != 100.0)
      throw std::runtime_error(
          "--sitl runs in lock step with the 100 Hz control loop: --rate must be 100");
    SitlMission m = a.mission;
    m.mavlink = protocol == FcuProtocol::kMavlink;
    m.host = e.host;
    m.port = e.port;
    return run_sitl_mission(m);
  }
  if (!(a.duration > 0.0 && a.duration <= 3600.0))
    throw std::runtime_error(fmt::format("--duration must be in (0, 3600] s, got {}", a.duration));
  return link_check(a, protocol, e);
}

}  // namespace

void register_fcu_bridge(CLI::App& app, CommandList& commands) {
  auto a = std::make_shared<BridgeArgs>();
  CLI::App* sub = app.add_subcommand(
      "fcu-bridge",
      "the runtime's FCU link against an endpoint, or the simulator as the FCU (--sitl)");
  sub->add_option("--protocol", a->protocol, "msp (Betaflight) | mavlink (PX4 offboard)")
      ->required();
  sub->add_option("--endpoint", a->endpoint,
                  "tcp:HOST:PORT | udp:HOST:PORT | serial:DEVICE:BAUD (IPv4; --sitl: where the "
                  "simulator listens, port 0 = a free one)")
      ->required();
  sub->add_option("--rate", a->rate, "Hz, setpoint frames (--sitl: 100, the control loop)")
      ->capture_default_str();
  sub->add_option("--poll-rate", a->poll_rate, "Hz, MSP state requests")->capture_default_str();
  sub->add_flag("--sitl", a->sitl,
                "the simulator plays the FCU at the endpoint and the stack flies the mission");
  sub->add_option("--world", a->mission.world, "--sitl: world spec of loong sim")
      ->capture_default_str();
  sub->add_option("--start", a->mission.start, "--sitl: X,Y,Z")->capture_default_str();
  sub->add_option("--goal", a->mission.goal, "--sitl: X,Y,Z")->capture_default_str();
  sub->add_option("--reference", a->mission.reference, "--sitl: straight | frontend")
      ->capture_default_str();
  sub->add_option("--airframe", a->mission.airframe,
                  "airframe file (default: airframes/default.yaml)");
  sub->add_option("--lidar", a->mission.lidar, "--sitl: generic360 | mid360 | uniform | off")
      ->capture_default_str();
  sub->add_option("--trials", a->mission.trials, "--sitl: trials")->capture_default_str();
  sub->add_option("--seed", a->mission.seed, "--sitl: seed of the start perturbation")
      ->capture_default_str();
  sub->add_option("--time-limit", a->mission.time_limit, "--sitl: s per trial")
      ->capture_default_str();
  sub->add_option("--json", a->mission.json, "write the results as JSON");
  sub->add_flag("--quiet", a->mission.quiet, "--sitl: no summary");
  sub->add_option("--duration", a->duration, "link check: s of streaming")->capture_default_str();
  sub->add_flag("--arm", a->arm,
                "link check: arm and hold zero rates at --collective (props off!)");
  sub->add_option("--collective", a->collective, "link check: N while armed")
      ->capture_default_str();
  commands.emplace_back(sub, [a] { return run_bridge(*a); });
}

}  // namespace loong::cli
