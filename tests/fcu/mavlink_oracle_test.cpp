// The independent oracle: node-mavlink (npm, pinned in tests/fcu/oracle/package-lock.json),
// run by node. It must accept every frame we encode and decode each field to exactly our
// value, must reject a frame with a corrupted byte, and its serialiser must produce our bytes
// for the same messages. Skipped (with the reason) only when node is not installed; a failing
// npm install is a failure, not a skip.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

#include "fcu/mavlink_messages.hpp"
#include "fcu_test_util.hpp"

namespace loong::fcu {
namespace {

using nlohmann::json;
using test::Bytes;

std::string run(const std::string& cmd, int* status) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) {
    *status = -1;
    return out;
  }
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  *status = pclose(p);
  return out;
}

std::string oracle_dir() {
  return std::string(LOONG_BINARY_DIR) + "/tests/fcu/oracle";
}

// Installs the oracle once per build tree; "" when ready, else the reason.
std::string prepare_oracle() {
  int status = 0;
  const std::string log = run("bash '" + std::string(LOONG_SOURCE_DIR) +
                                  "/tests/fcu/oracle/install.sh' '" + oracle_dir() + "' 2>&1",
                              &status);
  return status == 0 ? std::string() : "oracle install failed:\n" + log;
}

bool have_node() {
  int status = 0;
  run("command -v node > /dev/null 2>&1", &status);
  return status == 0;
}

std::vector<json> node_lines(const std::string& mode, const std::string& file) {
  int status = 0;
  const std::string out =
      run("cd '" + oracle_dir() + "' && node mavlink_oracle.js " + mode + " '" + file + "' 2>&1",
          &status);
  EXPECT_EQ(status, 0) << out;
  std::vector<json> lines;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (mode == "decode") {
      lines.push_back(json::parse(line));
    } else {
      lines.push_back(line);
    }
  }
  return lines;
}

json fields(const MavHeartbeat& m) {
  return {{"custom_mode", m.custom_mode},     {"type", m.type},
          {"autopilot", m.autopilot},         {"base_mode", m.base_mode},
          {"system_status", m.system_status}, {"mavlink_version", m.mavlink_version}};
}
json fields(const MavAttitude& m) {
  return {{"time_boot_ms", m.time_boot_ms},
          {"roll", m.roll},
          {"pitch", m.pitch},
          {"yaw", m.yaw},
          {"rollspeed", m.rollspeed},
          {"pitchspeed", m.pitchspeed},
          {"yawspeed", m.yawspeed}};
}
json fields(const MavCommandLong& m) {
  json j = {{"command", m.command},
            {"target_system", m.target_system},
            {"target_component", m.target_component},
            {"confirmation", m.confirmation}};
  for (int i = 0; i < 7; ++i)
    j["param" + std::to_string(i + 1)] = m.param[static_cast<std::size_t>(i)];
  return j;
}
json fields(const MavCommandAck& m) {
  return {{"command", m.command},
          {"result", m.result},
          {"progress", m.progress},
          {"result_param2", m.result_param2},
          {"target_system", m.target_system},
          {"target_component", m.target_component}};
}
json fields(const MavSetAttitudeTarget& m) {
  return {{"time_boot_ms", m.time_boot_ms},     {"q", m.q},
          {"body_roll_rate", m.body_roll_rate}, {"body_pitch_rate", m.body_pitch_rate},
          {"body_yaw_rate", m.body_yaw_rate},   {"thrust", m.thrust},
          {"target_system", m.target_system},   {"target_component", m.target_component},
          {"type_mask", m.type_mask},           {"thrust_body", m.thrust_body}};
}

// Floats go through JSON as doubles: both sides compare the exact float value.
bool same_fields(const json& ours, const json& theirs) {
  for (auto it = ours.begin(); it != ours.end(); ++it) {
    if (!theirs.contains(it.key())) return false;
    const json& a = it.value();
    const json& b = theirs[it.key()];
    if (a.is_array()) {
      if (!b.is_array() || a.size() != b.size()) return false;
      for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].get<double>() != b[i].get<double>()) return false;
      }
    } else if (a.get<double>() != b.get<double>()) {
      return false;
    }
  }
  return ours.size() == theirs.size();
}

struct Sample {
  std::uint32_t msgid;
  json fields;
  Bytes frame;
  std::uint8_t seq, sysid, compid;
};

std::vector<Sample> random_samples(int per_type) {
  std::mt19937 rng(1576);
  std::uniform_real_distribution<float> f(-100.f, 100.f);
  std::uniform_int_distribution<int> b(0, 255);
  const auto u8 = [&] { return static_cast<std::uint8_t>(b(rng)); };
  const auto u32 = [&] {
    return static_cast<std::uint32_t>(b(rng)) << 24 | static_cast<std::uint32_t>(b(rng)) << 16 |
           static_cast<std::uint32_t>(b(rng));
  };
  MavlinkSender sender(1, 191);
  std::vector<Sample> out;
  const auto add = [&](const auto& m) {
    Sample s;
    s.msgid = std::decay_t<decltype(m)>::kId;
    s.fields = fields(m);
    s.seq = sender.next_sequence();
    s.sysid = 1;
    s.compid = 191;
    s.frame.resize(kMavlinkMaxFrameSize);
    s.frame.resize(sender.pack(m, s.frame));
    out.push_back(s);
  };
  for (int i = 0; i < per_type; ++i) {
    add(MavHeartbeat{u32(), u8(), u8(), u8(), static_cast<std::uint8_t>(u8() | 1), u8()});
    add(MavAttitude{u32(), f(rng), f(rng), f(rng), f(rng), f(rng), f(rng)});
    MavCommandLong cl;
    for (float& x : cl.param) x = f(rng);
    cl.command = static_cast<std::uint16_t>(b(rng) << 8 | b(rng));
    cl.target_system = u8();
    cl.target_component = u8();
    cl.confirmation = i % 2 ? u8() : 0;  // half of them truncated
    add(cl);
    MavCommandAck ack{static_cast<std::uint16_t>(b(rng) << 8 | b(rng)), u8(), 0, 0, 0, 0};
    if (i % 2) {
      ack.progress = u8();
      ack.result_param2 = static_cast<std::int32_t>(u32()) - 1000;
      ack.target_system = u8();
      ack.target_component = u8();
    }
    add(ack);
    MavSetAttitudeTarget st;
    st.time_boot_ms = u32();
    for (float& x : st.q) x = f(rng);
    st.body_roll_rate = f(rng);
    st.body_pitch_rate = f(rng);
    st.body_yaw_rate = f(rng);
    st.thrust = f(rng);
    st.target_system = u8();
    st.target_component = u8();
    st.type_mask = static_cast<std::uint8_t>(u8() | 1);
    if (i % 2) st.thrust_body = {f(rng), f(rng), f(rng)};
    add(st);
  }
  return out;
}

class MavlinkOracle : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!have_node()) GTEST_SKIP() << "node is not installed: the npm MAVLink oracle cannot run";
    const std::string why = prepare_oracle();
    ASSERT_TRUE(why.empty()) << why;
  }
};

TEST_F(MavlinkOracle, NodeMavlinkDecodesEveryFrameWeEncodeToTheSameFields) {
  const auto samples = random_samples(40);
  const std::string file = oracle_dir() + "/ours.hex";
  {
    std::ofstream out(file);
    for (const auto& s : samples) out << test::hex(s.frame) << "\n";
  }
  // hex() separates bytes by spaces; node's Buffer.from(hex) stops at the first non-hex char,
  // so strip them.
  {
    std::ifstream in(file);
    std::stringstream all;
    all << in.rdbuf();
    std::string t = all.str();
    std::erase(t, ' ');
    std::ofstream(file) << t;
  }
  const auto lines = node_lines("decode", file);
  ASSERT_EQ(lines.size(), samples.size() + 1);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const json& r = lines[i];
    SCOPED_TRACE(r.dump());
    EXPECT_EQ(r["msgid"].get<std::uint32_t>(), samples[i].msgid);
    EXPECT_EQ(r["seq"].get<int>(), samples[i].seq);
    EXPECT_EQ(r["sysid"].get<int>(), samples[i].sysid);
    EXPECT_EQ(r["compid"].get<int>(), samples[i].compid);
    EXPECT_EQ(r["len"].get<int>(), samples[i].frame[1]);
    EXPECT_TRUE(same_fields(samples[i].fields, r["fields"])) << samples[i].fields.dump();
  }
  EXPECT_EQ(lines.back()["valid"].get<int>(), static_cast<int>(samples.size()));
  EXPECT_EQ(lines.back()["invalid"].get<int>(), 0);
}

TEST_F(MavlinkOracle, NodeMavlinkRejectsACorruptedFrame) {
  auto samples = random_samples(1);
  samples[4].frame[12] ^= 0x01;  // SET_ATTITUDE_TARGET payload byte
  const std::string file = oracle_dir() + "/corrupt.hex";
  {
    std::ofstream out(file);
    for (const auto& s : samples) {
      std::string h = test::hex(s.frame);
      std::erase(h, ' ');
      out << h << "\n";
    }
  }
  const auto lines = node_lines("decode", file);
  ASSERT_EQ(lines.size(), samples.size());  // 4 frames + summary
  EXPECT_EQ(lines.back()["valid"].get<int>(), 4);
  EXPECT_EQ(lines.back()["invalid"].get<int>(), 1);
}

TEST_F(MavlinkOracle, NodeMavlinkSerialisesTheSameBytes) {
  const auto samples = random_samples(20);
  const std::string file = oracle_dir() + "/messages.jsonl";
  {
    std::ofstream out(file);
    for (const auto& s : samples) {
      out << json{{"msgid", s.msgid},
                  {"seq", s.seq},
                  {"sysid", s.sysid},
                  {"compid", s.compid},
                  {"fields", s.fields}}
                 .dump()
          << "\n";
    }
  }
  const auto lines = node_lines("encode", file);
  ASSERT_EQ(lines.size(), samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    std::string ours = test::hex(samples[i].frame);
    std::erase(ours, ' ');
    EXPECT_EQ(lines[i].get<std::string>(), ours) << "message " << i << " id " << samples[i].msgid;
  }
}

}  // namespace
}  // namespace loong::fcu
