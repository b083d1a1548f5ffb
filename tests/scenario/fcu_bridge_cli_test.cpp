// `loong fcu-bridge` end to end: strict input (protocol, endpoint, port, rate, SITL transport)
// gives a message naming the problem and exit 1; a link check against nothing fails; the SITL
// mission over MAVLink/UDP and MSP/TCP arrives like `loong sim --fcu rate-loop` in process.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "../support/cli_run.hpp"
#include "fcu/sitl_server.hpp"
#include "fcu/tcp_transport.hpp"

namespace {

namespace fs = std::filesystem;
using loong::test::CliRun;

CliRun loong_run(const std::string& args) {
  return loong::test::run_command(std::string(LOONG_EXE) + " " + args);
}

void expect_error(const std::string& args, const std::string& named) {
  const CliRun r = loong_run("fcu-bridge " + args);
  EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(named), std::string::npos) << args << "\n" << r.output;
}

TEST(FcuBridgeCli, BadInputIsNamedWithExitOne) {
  expect_error("--protocol sbus --endpoint tcp:127.0.0.1:5761", "--protocol must be");
  expect_error("--protocol msp --endpoint tcp:localhost:5761", "'localhost' is not a dotted IPv4");
  expect_error("--protocol msp --endpoint tcp:127.0.0.1:70000", "port '70000'");
  expect_error("--protocol msp --endpoint tcp:127.0.0.1:0", "port '0'");
  expect_error("--protocol msp --endpoint tcp:127.0.0.1:57x1", "port '57x1'");
  expect_error("--protocol msp --endpoint tcp:127.0.0.1:", "port ''");
  expect_error("--protocol msp --endpoint tcp:127.0.0.1", "needs KIND:ADDRESS:NUMBER");
  expect_error("--protocol msp --endpoint ws:127.0.0.1:5761", "unknown kind 'ws'");
  expect_error("--protocol msp --endpoint serial:/dev/ttyUSB0:12345", "baud rate '12345'");
  expect_error("--protocol msp --endpoint tcp:127.0.0.1:5761 --rate 0", "--rate");
  expect_error("--protocol msp --endpoint tcp:127.0.0.1:5761 --rate nan", "--rate");
  expect_error("--protocol msp --endpoint udp:127.0.0.1:0 --sitl", "--sitl serves MSP over tcp");
  expect_error("--protocol mavlink --endpoint tcp:127.0.0.1:0 --sitl", "over udp");
  expect_error("--protocol msp --endpoint tcp:127.0.0.1:0 --sitl --rate 50", "lock step");
  expect_error("--protocol msp --endpoint tcp:127.0.0.1:5761 --collective -1", "--collective");
}

TEST(FcuBridgeCli, LinkCheckAgainstNoFcuFails) {
  // A port that was free a moment ago: nothing listens there, the connect is refused.
  std::string error;
  auto l = loong::fcu::TcpListener::listen("127.0.0.1", 0, &error);
  ASSERT_TRUE(l) << error;
  const std::uint16_t port = l->port();
  l.reset();
  expect_error(
      "--protocol msp --endpoint tcp:127.0.0.1:" + std::to_string(port) + " --duration 0.2",
      "cannot open the endpoint");
}

// A link check with --arm against the simulator's FCU (sitl_server.hpp) served from a thread of
// this test: the bridge arms over the wire and reads the FCU's state. Real time (--duration 4 s
// for arming sequences of 0.5-1 s), judged by what the FCU reported, not by how long it took.
template <class Server>
nlohmann::json link_check(Server& server, const std::string& protocol, const std::string& kind) {
  std::atomic<bool> stop = false;
  loong::fcu::SitlVehicleState v;
  v.attitude = {0.1, 0.0, 0.0};  // 0.1 rad of roll: 5.7 deg as the FCU reports it
  server.set_vehicle(v);
  std::thread fcu([&] {
    while (!stop) server.pump(50);
  });
  const fs::path json =
      fs::temp_directory_path() / ("loong_link_check_" + std::to_string(::getpid()) + ".json");
  const CliRun r = loong_run("fcu-bridge --protocol " + protocol + " --endpoint " + kind +
                             ":127.0.0.1:" + std::to_string(server.port()) +
                             " --duration 4 --arm --collective 2 --json " + json.string());
  stop = true;
  fcu.join();
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(json);
  nlohmann::json j = nlohmann::json::parse(in);
  fs::remove(json);
  return j;
}

TEST(FcuBridgeCli, LinkCheckArmsTheSimulatedBetaflightOverTcp) {
  loong::fcu::MspSitlConfig c;
  c.port = 0;
  c.sticks.thrust = *loong::fcu::ThrustCurve::quadratic(51.16, 1.0);
  std::string error;
  auto server = loong::fcu::MspSitlServer::create(c, &error);
  ASSERT_TRUE(server) << error;
  const nlohmann::json j = link_check(*server, "msp", "tcp");
  EXPECT_TRUE(j["fcu_alive"].get<bool>());
  EXPECT_TRUE(j["armed"].get<bool>());
  EXPECT_NEAR(j["attitude_rad"][0].get<double>(), 0.1, 0.002);  // decidegrees on the wire
  EXPECT_GT(server->counters().setpoint_frames, 10u);
  EXPECT_FALSE(server->command().armed);  // the disarm burst at the end
}

TEST(FcuBridgeCli, LinkCheckArmsTheSimulatedPx4OverUdp) {
  loong::fcu::MavlinkSitlConfig c;
  c.port = 0;
  c.thrust = *loong::fcu::ThrustCurve::quadratic(51.16, 1.0);
  std::string error;
  auto server = loong::fcu::MavlinkSitlServer::create(c, &error);
  ASSERT_TRUE(server) << error;
  const nlohmann::json j = link_check(*server, "mavlink", "udp");
  EXPECT_TRUE(j["fcu_alive"].get<bool>());
  EXPECT_TRUE(j["armed"].get<bool>());
  EXPECT_NEAR(j["attitude_rad"][0].get<double>(), 0.1, 1e-6);  // float32
  EXPECT_TRUE(server->offboard());
  EXPECT_FALSE(server->command().armed);  // forced DISARM at shutdown
}

double flight_time(const fs::path& json) {
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["successes"], 1) << json;
  return j["avg_flight_time"].get<double>();
}

TEST(FcuBridgeCli, SitlMissionArrivesLikeTheInProcessRateLoop) {
  const fs::path dir =
      fs::temp_directory_path() / ("loong_fcu_bridge_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string mission =
      " --world empty --start 0,-50,1.5 --goal 0,50,1.5 --lidar off --quiet";
  const CliRun in_process =
      loong_run("sim --fcu rate-loop" + mission + " --json " + (dir / "sim.json").string());
  ASSERT_EQ(in_process.exit_code, 0) << in_process.output;
  const CliRun mav = loong_run("fcu-bridge --protocol mavlink --endpoint udp:127.0.0.1:0 --sitl" +
                               mission + " --json " + (dir / "mav.json").string());
  ASSERT_EQ(mav.exit_code, 0) << mav.output;
  const CliRun msp = loong_run("fcu-bridge --protocol msp --endpoint tcp:127.0.0.1:0 --sitl" +
                               mission + " --json " + (dir / "msp.json").string());
  ASSERT_EQ(msp.exit_code, 0) << msp.output;
  const double t = flight_time(dir / "sim.json");
  EXPECT_GT(t, 3.5);
  EXPECT_NEAR(flight_time(dir / "mav.json"), t, 0.015);  // float32 on the wire: the same tick
  EXPECT_NEAR(flight_time(dir / "msp.json"), t, 0.05);   // whole microseconds: a few ticks
  std::ifstream in(dir / "msp.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["fcu"]["sitl"]["protocol"], "msp");
  EXPECT_EQ(j["fcu"]["sitl"]["transport"], "tcp");
  fs::remove_all(dir);
}

}  // namespace
