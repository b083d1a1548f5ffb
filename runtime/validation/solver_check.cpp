#include "validation/solver_check.hpp"

#include <fmt/format.h>

#include "validation/mpcc_nlp.hpp"

namespace loong::validation {

std::vector<std::filesystem::path> solver_include_dirs() {
  return {std::filesystem::path(LOONG_TEMPLATE_DIR) / "sqp",
          std::filesystem::path(LOONG_TEMPLATE_DIR) / "qp"};
}

void solver_checks(const airframe::Airframe& af, const ReferenceCode& ref,
                   const CompiledCode& under, const std::filesystem::path& generated_dir,
                   const std::vector<MpccCase>& cases, const ValidateOptions& o,
                   ValidationResult& res) {
  (void)generated_dir;
  Report& r = res.report;
  int failed = 0;
  std::string failures;
  nlohmann::json per_case = nlohmann::json::object();
  for (const MpccCase& c : cases) {
    const MpccNlpSolution ip = solve_mpcc_nlp(ref, c, o.ipopt);
    per_case[c.name] = {{"status", ip.status_text},
                        {"iterations", ip.iterations},
                        {"cost", ip.cost},
                        {"max_slack", ip.max_slack}};
    res.notes.push_back(fmt::format("Ipopt on `{}` ({}): {} in {} iterations, cost {:.9g}, max "
                                    "slack {:.3g}",
                                    c.name, c.description, ip.status_text, ip.iterations, ip.cost,
                                    ip.max_slack));
    if (!ip.ok) {
      ++failed;
      failures += c.name + ": " + ip.status_text + "; ";
    }
  }
  Check& ck = r.add("nlp.ipopt_failures", failed, 0.0, true,
                    failed == 0 ? fmt::format("Ipopt solved all {} cases", cases.size())
                                : failures);
  ck.extra = per_case;
  const std::string name = af.params.name;
  if (!under.has(name + "_interface")) {
    const std::string why = "the generated folder has no " + name + "_interface (no SQP solver)";
    r.add_failure("nlp.max_abs_diff_x", o.tol.nlp_x, true, why);
    r.add_failure("nlp.max_abs_diff_u", o.tol.nlp_u, true, why);
    r.add_failure("nlp.rel_cost_gap", o.tol.nlp_rel_cost, true, why);
    r.add_failure("qp.max_kkt_residual", o.tol.qp_kkt, true, why);
  }
}

}  // namespace loong::validation
