#include "validation/constraint_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "ocp/constraint_functions.hpp"
#include "symbolic/eval.hpp"

namespace loong::validation {

std::string constraint_checks(const ocp::OcpProblem& pb, const CompiledCode& under,
                              const std::vector<FlightState>& states,
                              const ConstraintCheckTolerances& tol, Report& report) {
  const int nc = static_cast<int>(pb.constraints.size());
  if (nc == 0) return "no general constraints in the description (constraints.* not checked)";
  const std::string fn_name = pb.name + "_constr";
  if (!under.has(fn_name)) {
    report.add_failure("constraints.h_max_err", tol.h, true,
                       fmt::format("the airframe declares {} constraint rows but the generated "
                                   "folder has no {}",
                                   nc, fn_name));
    report.add_failure("constraints.jacobian_max_err", tol.jacobian, true,
                       fmt::format("no {} in the generated folder", fn_name));
    return "general constraints: missing in the folder under test";
  }
  const CFunction fn = under.function(fn_name);
  const sym::Interpreter reference(ocp::constraint_function(pb));
  const int nx = pb.nx(), nu = pb.nu(), np = pb.np();
  auto call = [&](const std::vector<double>& x, const std::vector<double>& u,
                  const std::vector<double>& p, std::vector<double>* h, std::vector<double>* C,
                  std::vector<double>* D) {
    h->assign(static_cast<std::size_t>(nc), 0.0);
    C->assign(static_cast<std::size_t>(nc * nx), 0.0);
    D->assign(static_cast<std::size_t>(nc * nu), 0.0);
    const double* in[3] = {x.data(), u.data(), p.data()};
    double* out[3] = {h->data(), C->data(), D->data()};
    fn(in, out);
  };
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> U(-0.2, 0.2);
  double h_err = 0.0, j_err = 0.0;
  std::string worst_row, worst_entry;
  for (const FlightState& s : states) {
    for (int variant = 0; variant < 2; ++variant) {
      std::vector<double> x(s.x.data(), s.x.data() + nx), u(s.u.data(), s.u.data() + nu);
      std::vector<double> p(static_cast<std::size_t>(np), 0.0);
      if (variant == 1) {
        for (double& v : x) v += U(rng);
        for (double& v : u) v += U(rng);
        for (double& v : p) v = U(rng);
      }
      std::vector<double> h, C, D;
      call(x, u, p, &h, &C, &D);
      const auto ref = reference({x, u, p});
      for (int i = 0; i < nc; ++i) {
        const double e =
            std::abs(h[i] - ref[ocp::kConstrH][i]) / std::max(1.0, std::abs(ref[ocp::kConstrH][i]));
        if (e > h_err) {
          h_err = e;
          worst_row = pb.constraints[i].name;
        }
      }
      const double step = 1e-6;
      for (int j = 0; j < nx + nu; ++j) {
        std::vector<double> xp = x, xm = x, up = u, um = u, hp, hm, scratch_c, scratch_d;
        if (j < nx) {
          xp[j] += step;
          xm[j] -= step;
        } else {
          up[j - nx] += step;
          um[j - nx] -= step;
        }
        call(xp, up, p, &hp, &scratch_c, &scratch_d);
        call(xm, um, p, &hm, &scratch_c, &scratch_d);
        for (int i = 0; i < nc; ++i) {
          const double fd = (hp[i] - hm[i]) / (2.0 * step);
          const double an = j < nx ? C[i * nx + j] : D[i * nu + j - nx];
          const double e = std::abs(fd - an) / std::max(1.0, std::abs(an));
          if (e > j_err) {
            j_err = e;
            worst_entry = fmt::format("row {} (constraints[{}]), d/d{}[{}]: {:.10g} vs {:.10g}",
                                      pb.constraints[static_cast<std::size_t>(i)].name, i,
                                      j < nx ? "x" : "u", j < nx ? j : j - nx, an, fd);
          }
        }
      }
    }
  }
  report.add("constraints.h_max_err", h_err, tol.h, true,
             fmt::format("{} vs the {} rows of the OCP built fresh from the airframe (relative; "
                         "worst row {})",
                         fn_name, nc, worst_row.empty() ? "-" : worst_row));
  report.add(
      "constraints.jacobian_max_err", j_err, tol.jacobian, true,
      fmt::format("{} C, D vs central differences of its own h (step 1e-6, relative); worst: {}",
                  fn_name, worst_entry.empty() ? "-" : worst_entry));
  return fmt::format("general constraints: {} rows checked at {} states", nc, 2 * states.size());
}

}  // namespace loong::validation
