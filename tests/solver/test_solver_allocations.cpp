// The generated solver never allocates: its objects reference no allocator (nm), and a process
// that interposes malloc/calloc/realloc counts zero calls after init across RTI cycles, NaN input
// and a full SQP solve (tests/solver/fixtures/count_allocations.c, built here with plain cc).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../support/c_build.hpp"
#include "jit/c_compiler.hpp"

namespace {

const std::filesystem::path kGenerated =
    std::filesystem::path(LOONG_SOURCE_DIR) / "generated" / "loong_default";

std::string units() {
  std::string s;
  for (const char* u : {"loong_default_model.c", "loong_default_ocp.c", "loong_default_solver.c"}) {
    s += ' ';  // appended in two steps: GCC 12's -Wrestrict misfires on " " + string at -O2
    s += (kGenerated / u).string();
  }
  return s;
}

TEST(SolverAllocations, ObjectsReferenceNoAllocator) {
  const auto dir = loong::test::scratch_dir("solver_nm");
  for (const char* u : {"loong_default_model", "loong_default_ocp", "loong_default_solver"}) {
    const auto obj = dir / (std::string(u) + ".o");
    loong::jit::run_command("cc -std=c99 -Wall -Wextra -pedantic -Werror -O2 -c " +
                            (kGenerated / (std::string(u) + ".c")).string() + " -o " +
                            obj.string());
    const std::string undefined = loong::jit::run_command("nm -u " + obj.string());
    for (const char* fn : {"malloc", "calloc", "realloc", "free"}) {
      EXPECT_EQ(undefined.find(std::string(" ") + fn + "\n"), std::string::npos)
          << u << " references " << fn << ":\n"
          << undefined;
    }
  }
}

TEST(SolverAllocations, ZeroAllocationsAfterInitUnderACountingHook) {
  const auto dir = loong::test::scratch_dir("solver_alloc_hook");
  const auto exe = dir / "count_allocations";
  loong::jit::run_command("cc -std=c99 -O2 -I" + kGenerated.string() + " " + LOONG_SOURCE_DIR +
                          "/tests/solver/fixtures/count_allocations.c" + units() + " -o " +
                          exe.string() + " -lm");
  std::string out;
  ASSERT_NO_THROW(out = loong::jit::run_command(exe.string())) << out;
  EXPECT_NE(out.find("allocations after init: 0\n"), std::string::npos) << out;
  EXPECT_NE(out.find("probe allocations seen: 1\n"), std::string::npos) << out;
}

}  // namespace
