// The solver source must be plain C99 that also compiles as C++, with no heap allocation.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

const std::string kSrc = std::string(LOONG_SOURCE_DIR) + "/templates/qp/ocp_qp.c";
const std::string kOut = std::string(LOONG_BINARY_DIR) + "/tests/qp/compile_check";

int run(const std::string& cmd) {
  return std::system(cmd.c_str());
}

std::string read_file(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

void compile_and_check(const std::string& config, const std::string& opt) {
  SCOPED_TRACE(config);
  const std::string cfg = "-DLQP_CONFIG_HEADER='\"" + std::string(LOONG_SOURCE_DIR) +
                          "/tests/qp/fixtures/" + config + "\"'";
  const std::string c_obj = kOut + "_" + config + "_c.o";
  const std::string cxx_obj = kOut + "_" + config + "_cxx.o";
  ASSERT_EQ(run("cc -std=c99 -Wall -Wextra -pedantic -Werror " + opt + " " + cfg + " -c " + kSrc +
                " -o " + c_obj),
            0);
  ASSERT_EQ(run("c++ -x c++ -Wall -Wextra -pedantic -Werror " + opt + " " + cfg + " -c " + kSrc +
                " -o " + cxx_obj),
            0);
  for (const std::string& obj : {c_obj, cxx_obj}) {
    const std::string syms = obj + ".nm";
    ASSERT_EQ(run("nm " + obj + " > " + syms), 0);
    std::istringstream in(read_file(syms));
    std::string line;
    int defined = 0;
    while (std::getline(in, line)) {
      std::istringstream ls(line);
      std::string a, b, c;
      ls >> a >> b;
      if (!(ls >> c)) {  // undefined symbols have no address: "U name"
        c = b;
        b = a;
      }
      EXPECT_NE(c, "malloc") << obj;
      EXPECT_NE(c, "calloc") << obj;
      EXPECT_NE(c, "realloc") << obj;
      EXPECT_NE(c, "free") << obj;
      if (b == "T" && c.find("_solve") != std::string::npos) ++defined;
    }
    EXPECT_EQ(defined, 1) << "the prefixed solve function must be defined in " << obj;
  }
}

TEST(OcpQpCompile, C99AndCxxCleanWithoutHeapAllocation) {
  compile_and_check("cfg_real.h", "-O2");             // -O2 enables the flow-based warnings
  compile_and_check("cfg_tiny.h", "-O0");             // LQP_NBX = 0
  compile_and_check("cfg_nog.h", "-O0");              // LQP_NG = 0
  compile_and_check("cfg_sparse.h", "-O2");           // LQP_A_PATTERN / LQP_B_PATTERN
  compile_and_check("cfg_sparse_portable.h", "-O2");  // LQP_NO_SIMD: plain C row kernels
}

// IEEE arithmetic is part of the generated code's contract: every header that a compile unit
// of a solver folder includes refuses -ffast-math with a reason. The control compile (same
// command without the flag) must succeed, so the test fails if the guard is gone or if the
// file does not compile at all.
TEST(OcpQpCompile, RefusesFastMath) {
  const std::string gen = std::string(LOONG_SOURCE_DIR) + "/generated/loong_default/";
  const std::string cfg = "-DLQP_CONFIG_HEADER='\"" + std::string(LOONG_SOURCE_DIR) +
                          "/tests/qp/fixtures/cfg_real.h\"'";
  const std::vector<std::pair<std::string, std::string>> units = {
      {kSrc, cfg},
      {gen + "loong_default_solver.c", "-I" + gen},
      {gen + "loong_default_model.c", "-I" + gen},
      {gen + "loong_default_ocp.c", "-I" + gen}};
  int n = 0;
  for (const auto& [src, flags] : units) {
    SCOPED_TRACE(src);
    const std::string base = kOut + "_fastmath_" + std::to_string(n++);
    const std::string cmd = "cc -std=c99 -O1 " + flags + " -c " + src + " -o " + base + ".o";
    ASSERT_EQ(run(cmd + " 2> " + base + "_ok.log"), 0) << read_file(base + "_ok.log");
    EXPECT_NE(run(cmd + " -ffast-math 2> " + base + ".log"), 0);
    EXPECT_NE(read_file(base + ".log").find("do not compile with -ffast-math"), std::string::npos)
        << read_file(base + ".log");
  }
}

}  // namespace
