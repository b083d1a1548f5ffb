// Validation must catch errors in generated code: a copy of a generated folder with the drag
// term's sign flipped, and one generated with two rotors swapped (their thrust columns of the
// torque map exchanged), both fail against the reference generated fresh from the true airframe,
// while the unmodified copy passes the same checks. CVODE and Ipopt failures are failed checks
// carrying the solver's own status text, never a crash.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "airframe/airframe.hpp"
#include "validation/generated_folder.hpp"
#include "validation/validate.hpp"

namespace loong::validation {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

fs::path scratch(const std::string& tag) {
  const fs::path d = fs::path(LOONG_BINARY_DIR) / "validation_mutation" / tag;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Replaces every `from` by `to`; returns the number of replacements.
int replace_all(std::string& s, const std::string& from, const std::string& to) {
  int n = 0;
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
    ++n;
  }
  return n;
}

// The default airframe with drag coefficients whose C literals appear nowhere else.
fs::path distinct_drag_airframe(const fs::path& dir) {
  std::string yaml = read(fs::path(LOONG_SOURCE_DIR) / "airframes" / "default.yaml");
  const std::size_t at = yaml.find("\ndrag:");
  EXPECT_NE(at, std::string::npos);
  yaml.replace(at, yaml.find('\n', at + 1) - at, "\ndrag: [0.3141, 0.2718, 0.5772]");
  const fs::path f = dir / "drag_airframe.yaml";
  write(f, yaml);
  return f;
}

ValidateOptions quick(const fs::path& airframe, const fs::path& generated) {
  ValidateOptions o;
  o.airframe = airframe;
  o.generated_dir = generated;
  o.max_cases = 1;  // hover start: the same code path as the full set, one problem
  return o;
}

const Check& check(const ValidationResult& r, const std::string& key) {
  const Check* c = r.report.find(key);
  if (c == nullptr) throw std::runtime_error("no check " + key);
  return *c;
}

void print(const ValidationResult& r) {
  for (const Check& c : r.report.checks()) {
    std::cout << c.key << " = " << c.value << (c.pass ? " pass " : " FAIL ") << c.detail << "\n";
  }
}

TEST(ValidateMutation, FlippedDragSignFailsWhileTheUntouchedCopyPasses) {
  const fs::path dir = scratch("drag");
  const fs::path af = distinct_drag_airframe(dir);
  const fs::path gen = dir / "generated";
  generate_folder(airframe::load_airframe(af.string()), gen);

  const ValidationResult clean = validate(quick(af, gen));
  EXPECT_TRUE(check(clean, "integrator.generated_scheme_max_err").pass);
  EXPECT_TRUE(check(clean, "model.f_max_err").pass);
  EXPECT_LE(check(clean, "integrator.generated_scheme_max_err").value, 1e-12);

  // -D in the generated dynamics: every drag literal negated (model and stage functions).
  for (const char* file : {"loong_default_ocp.c", "loong_default_model.c"}) {
    std::string c = read(gen / file);
    int n = 0;
    for (const char* lit : {"0.3141", "0.2718", "0.5772"}) {
      n += replace_all(c, std::string("(") + lit + " *", std::string("(-") + lit + " *");
    }
    ASSERT_GE(n, 3) << "drag literals not found in " << file << ": the mutation did nothing";
    write(gen / file, c);
  }
  const ValidationResult bad = validate(quick(af, gen));
  print(bad);
  EXPECT_FALSE(bad.report.pass());
  EXPECT_FALSE(check(bad, "integrator.generated_scheme_max_err").pass);
  EXPECT_FALSE(check(bad, "model.f_max_err").pass);
  // Drag acts at speed: the 20 m/s state alone moves v by 2 * 0.3141 * 20 * dt ~ 0.4 m/s.
  EXPECT_GT(check(bad, "integrator.generated_scheme_max_err").value, 1e-3);
}

TEST(ValidateMutation, SwappedRotorsFail) {
  const fs::path dir = scratch("rotors");
  const fs::path truth = fs::path(LOONG_SOURCE_DIR) / "airframes" / "default.yaml";
  // The same file with rotor entries 0 and 1 exchanged: their thrust states now drive each
  // other's arm, i.e. two columns of the torque map swapped in the generated code.
  std::string yaml = read(truth);
  std::vector<std::string> lines;  // each "\n  - {position: ...}" rotor entry
  for (std::size_t at = yaml.find("\n  - {position:"); at != std::string::npos;
       at = yaml.find("\n  - {position:", at + 1)) {
    lines.push_back(yaml.substr(at, yaml.find('\n', at + 1) - at));
  }
  ASSERT_EQ(lines.size(), 4u);
  const std::string swapped = lines[1] + lines[0];
  ASSERT_EQ(replace_all(yaml, lines[0] + lines[1], swapped), 1);
  write(dir / "swapped.yaml", yaml);
  const fs::path gen = dir / "generated";
  generate_folder(airframe::load_airframe((dir / "swapped.yaml").string()), gen);

  const ValidationResult bad = validate(quick(truth, gen));
  print(bad);
  EXPECT_FALSE(bad.report.pass());
  EXPECT_FALSE(check(bad, "integrator.generated_scheme_max_err").pass);
  EXPECT_FALSE(check(bad, "model.f_max_err").pass);
}

TEST(ValidateFailures, CvodeAndIpoptFailuresAreFailedChecksWithTheirStatusText) {
  ValidateOptions o = quick(fs::path(LOONG_SOURCE_DIR) / "airframes" / "default.yaml", {});
  o.cvode.max_steps = 1;       // CVODE cannot reach t = dt: CV_TOO_MUCH_WORK
  o.ipopt.max_iterations = 1;  // Ipopt stops: Maximum Number of Iterations Exceeded
  const ValidationResult r = validate(o);
  print(r);
  EXPECT_FALSE(r.report.pass());
  const Check& rk4 = check(r, "integrator.rk4_step_max_err");
  EXPECT_FALSE(rk4.pass);
  EXPECT_NE(rk4.detail.find("CV_TOO_MUCH_WORK"), std::string::npos) << rk4.detail;
  const Check& ip = check(r, "nlp.ipopt_failures");
  EXPECT_FALSE(ip.pass);
  EXPECT_EQ(ip.value, 1.0);
  EXPECT_NE(ip.detail.find("Maximum Number of Iterations Exceeded"), std::string::npos)
      << ip.detail;
  // The integrator checks that need no CVODE still ran.
  EXPECT_TRUE(check(r, "integrator.generated_scheme_max_err").pass);
}

TEST(ValidateFailures, MissingGeneratedFolderIsAClearError) {
  ValidateOptions o;
  o.generated_dir = fs::path(LOONG_BINARY_DIR) / "no_such_generated_folder";
  try {
    validate(o);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_generated_folder"), std::string::npos)
        << e.what();
  }
}

// A wrong entry in a constraint Jacobian of the generated folder (the collective-thrust row's
// d/df_1, 1/m, scaled by 1.01) fails constraints.jacobian_max_err; h itself and the untouched
// copy pass.
TEST(ValidateMutation, SeededConstraintJacobianBugIsCaught) {
  const fs::path dir = scratch("constraint_jacobian");
  std::string yaml = read(fs::path(LOONG_SOURCE_DIR) / "airframes" / "default.yaml");
  ASSERT_EQ(replace_all(yaml, "\nlimits:\n",
                        "\nlimits:\n  collective_thrust: [2.0, 30.0]\n  tilt_max_deg: 50\n"),
            1);
  const fs::path af = dir / "constrained.yaml";
  write(af, yaml);
  const fs::path gen = dir / "generated";
  generate_folder(airframe::load_airframe(af.string()), gen);
  ValidateOptions o = quick(af, gen);
  o.max_cases = 0;  // the constraint checks do not need the MPCC problems
  const ValidationResult clean = validate(o);
  EXPECT_TRUE(check(clean, "constraints.h_max_err").pass);
  EXPECT_TRUE(check(clean, "constraints.jacobian_max_err").pass);
  EXPECT_LE(check(clean, "constraints.jacobian_max_err").value, 1e-8);

  std::string c = read(gen / "loong_default_ocp.c");
  const std::size_t fn = c.find("int loong_default_constr(");
  ASSERT_NE(fn, std::string::npos);
  const std::string entry = "out[1][13] = 0.6451612903225806;";  // dh_0/dx_13 = 1 / 1.55
  const std::size_t at = c.find(entry, fn);
  ASSERT_NE(at, std::string::npos) << "the Jacobian entry was not found: the mutation did nothing";
  c.replace(at, entry.size(), "out[1][13] = 0.6451612903225806 * 1.01;");
  write(gen / "loong_default_ocp.c", c);
  const ValidationResult bad = validate(o);
  print(bad);
  EXPECT_FALSE(bad.report.pass());
  EXPECT_TRUE(check(bad, "constraints.h_max_err").pass);
  EXPECT_FALSE(check(bad, "constraints.jacobian_max_err").pass);
  EXPECT_NEAR(check(bad, "constraints.jacobian_max_err").value, 0.01 * 0.6451612903225806, 1e-6);
}

// The case (default airframe + collective_thrust [3, 30] + tilt_max_deg 60), where both
// kinds of general row bind in the MPCC cases: a 1 % error in one Jacobian entry of a hard row
// (collective_thrust's d/df_1) and a 2 % error in one of a soft row (tilt_3's d/dq_x) each fail
// constraints.jacobian_max_err, which names the row and the entry, and -- through the SQP's wrong
// linearisation of an active row -- the SQP-vs-Ipopt comparison, whose NLP builds its rows from
// the description, not from the folder; the untouched copy passes every check. (A row with one
// nonzero, such as tilt_2 = q_y, scaled by 2 % only rescales its multiplier: the primal optimum
// is the same, and only the difference check sees it.)
TEST(ValidateMutation, SeededJacobianBugsInActiveRowsFailTheIpoptComparison) {
  const fs::path dir = scratch("active_constraint_jacobian");
  std::string yaml = read(fs::path(LOONG_SOURCE_DIR) / "airframes" / "default.yaml");
  ASSERT_EQ(replace_all(yaml, "\nlimits:\n",
                        "\nlimits:\n  collective_thrust: [3.0, 30.0]\n  tilt_max_deg: 60\n"),
            1);
  const fs::path af = dir / "constrained.yaml";
  write(af, yaml);
  const fs::path clean_dir = dir / "clean";
  generate_folder(airframe::load_airframe(af.string()), clean_dir);
  ValidateOptions o;
  o.airframe = af;
  o.under_test_optimisation = "-O1";
  // The untouched folder passes with both rows active (collective_thrust, tilt_3): asserted on
  // the same airframe by ValidateConstrained.GeneralRowsBindAndEveryGateHolds/default_with_limits
  // (three validate runs here took 295 s under ASan); LOONG_LONG_TESTS=1 checks it here too.
  if (std::getenv("LOONG_LONG_TESTS") != nullptr) {
    o.generated_dir = clean_dir;
    const ValidationResult clean = validate(o);
    print(clean);
    EXPECT_TRUE(clean.report.pass());
    const Check& active = check(clean, "nlp.general_rows_active");
    EXPECT_NE(active.detail.find("collective_thrust"), std::string::npos) << active.detail;
    EXPECT_NE(active.detail.find("tilt_3"), std::string::npos) << active.detail;
  }

  struct Seed {
    std::string entry, replacement, row, column;
  };
  // C is row-major nc x nx (nx = 19): row 0 collective_thrust (f_1 = x[13]), row 4 tilt_3
  // (-q_x cos(pi/4) + q_y sin(pi/4); q_x = x[4]): entries 0 * 19 + 13 and 4 * 19 + 4.
  const Seed seeds[] = {
      {"out[1][13] = 0.6451612903225806;", "out[1][13] = 0.6451612903225806 * 1.01;",
       "collective_thrust", "d/dx[13]"},
      {"out[1][80] = (-0.7071067811865475);", "out[1][80] = (-0.7071067811865475 * 1.02);",
       "tilt_3", "d/dx[4]"}};
  for (const Seed& seed : seeds) {
    SCOPED_TRACE(seed.row);
    const fs::path gen = dir / seed.row;
    fs::remove_all(gen);
    fs::copy(clean_dir, gen, fs::copy_options::recursive);
    std::string c = read(gen / "loong_default_ocp.c");
    const std::size_t fn = c.find("int loong_default_constr(");
    ASSERT_NE(fn, std::string::npos);
    const std::size_t at = c.find(seed.entry, fn);
    ASSERT_NE(at, std::string::npos) << seed.entry << " not found: the mutation did nothing";
    c.replace(at, seed.entry.size(), seed.replacement);
    write(gen / "loong_default_ocp.c", c);
    o.generated_dir = gen;
    const ValidationResult bad = validate(o);
    print(bad);
    EXPECT_FALSE(bad.report.pass());
    EXPECT_TRUE(check(bad, "constraints.h_max_err").pass);
    const Check& jac = check(bad, "constraints.jacobian_max_err");
    EXPECT_FALSE(jac.pass);
    EXPECT_NE(jac.detail.find("row " + seed.row + " "), std::string::npos) << jac.detail;
    EXPECT_NE(jac.detail.find(seed.column), std::string::npos) << jac.detail;
    // The SQP converges to the KKT point of the wrong linearisation: off Ipopt's by far more than
    // the 1e-5 gate (measured with the CLI: collective_thrust 5.5e-3 in x, 0.12 in u).
    EXPECT_FALSE(check(bad, "nlp.max_abs_diff_x").pass && check(bad, "nlp.max_abs_diff_u").pass);
    EXPECT_GT(
        std::max(check(bad, "nlp.max_abs_diff_x").value, check(bad, "nlp.max_abs_diff_u").value),
        1e-4);
  }
}

}  // namespace
}  // namespace loong::validation
