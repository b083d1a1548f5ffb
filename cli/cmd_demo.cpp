// `loong demo`: the main job on its defaults. It generates the default airframe's model code,
// checks it numerically against the symbolic interpreter at a few flight states, then flies the
// closed-loop 100 m mission with the generated MPCC on the CVODE plant (loong sim), prints the
// result tables and writes the report (report.md, flight.json, flight/).
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <numbers>

#include "commands.hpp"
#include "model_codegen.hpp"
#include "symbolic/ad.hpp"
#include "symbolic/eval.hpp"

namespace loong::cli {

void print_codegen_table(const ModelCodegenResult& r, std::ostream& os);

namespace {

struct FlightState {
  const char* name;
  std::vector<double> x, u;
};

std::vector<FlightState> demo_states(const models::QuadrotorParams& P) {
  const double hover = P.mass * P.gravity / P.n_rotors();
  std::vector<double> x(static_cast<std::size_t>(P.nx()), 0.0),
      u(static_cast<std::size_t>(P.nu()), 0.0);
  x[3] = 1.0;
  for (int i = 0; i < P.n_rotors(); ++i) x[static_cast<std::size_t>(13 + i)] = hover;
  std::vector<FlightState> s{{"hover", x, u}};
  auto fast = x;
  fast[7] = 20.0;  // 20 m/s forward, pitched 30 degrees
  fast[3] = std::cos(std::numbers::pi / 12);
  fast[5] = std::sin(std::numbers::pi / 12);
  s.push_back({"forward 20 m/s, 30 deg pitch", fast, u});
  auto roll = x;
  roll[10] = 8.0;  // 8 rad/s roll rate, uneven thrust
  roll[13] += 2.0;
  roll[15] -= 2.0;
  s.push_back({"roll 8 rad/s", roll, u});
  return s;
}

}  // namespace

void register_demo(CLI::App& app, CommandList& commands) {
  auto* sub = app.add_subcommand("demo", "the main job on its defaults (default airframe)");
  auto out = std::make_shared<std::string>("out/demo");
  sub->add_option("--out", *out, "report folder")->capture_default_str();
  commands.emplace_back(sub, [out] {
    const auto P = models::QuadrotorParams::paper_default();
    auto t0 = std::chrono::steady_clock::now();
    ModelCodegenResult r = generate_model_code(P);
    r.module.write(std::filesystem::path(*out) / "generated");
    double gen_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

    std::cout << "loong demo: model code generation for airframe '" << P.name << "' (" << P.nx()
              << " states, " << P.nu() << " inputs)\n\n";
    print_codegen_table(r, std::cout);

    // Dynamics at a few flight states, evaluated by the interpreter of the same expressions.
    auto model = models::build_quadrotor(P);
    sym::Mat A = sym::jacobian(model.xdot, model.x);
    std::string table = fmt::format("\n{:<30} {:>10} {:>10} {:>10} {:>12}\n", "state", "|p'|",
                                    "|v'|", "|w'|", "max |df/dx|");
    for (const auto& s : demo_states(P)) {
      std::vector<std::pair<sym::Expr, double>> b;
      for (int i = 0; i < P.nx(); ++i) b.emplace_back(model.x[i], s.x[static_cast<std::size_t>(i)]);
      for (int i = 0; i < P.nu(); ++i) b.emplace_back(model.u[i], s.u[static_cast<std::size_t>(i)]);
      auto xd = sym::evaluate(model.xdot.elements(), b);
      auto a = sym::evaluate(A.elements(), b);
      auto n3 = [&](int k) {
        return std::sqrt(xd[k] * xd[k] + xd[k + 1] * xd[k + 1] + xd[k + 2] * xd[k + 2]);
      };
      double amax = 0;
      for (double v : a) amax = std::max(amax, std::fabs(v));
      table += fmt::format("{:<30} {:>10.4f} {:>10.4f} {:>10.4f} {:>12.4f}\n", s.name, n3(0), n3(7),
                           n3(10), amax);
    }
    std::cout << table;

    std::filesystem::create_directories(*out);
    std::ofstream rep(std::filesystem::path(*out) / "report.md");
    rep << "# loong demo report\n\nAirframe `" << P.name
        << "`: generated model code in `generated/` (" << gen_ms
        << " ms including writing).\n\n```\n";
    print_codegen_table(r, rep);
    rep << table << "```\n\n";
    // The closed-loop flights: the paper's SUPER-map mission through the front end, then the
    // straight 100 m mission against its point-mass bound.
    std::cout << "\nloong demo: closed-loop flights of the generated MPCC (default airframe, "
                 "CVODE plant, simulated LiDAR)\n";
    const int flight = run_demo_flight(*out);
    rep << "## Closed-loop flights\n\nThe default airframe's generated SQP-RTI MPCC flies "
           "(0,-50,1.5) -> (0,50,1.5) on the CVODE plant: the SUPER map through the planning "
           "front end, 10 trials (`flight.json`, pictures and summary in `flight/`, failed trials "
           "drawn as `failure_<i>_*.svg`), and the empty world along the straight reference "
           "(`straight.json`, `straight/`).\n";
    rep.close();
    std::cout << "\nreport: " << (std::filesystem::path(*out) / "report.md").string() << "\n";
    return flight;
  });
}

}  // namespace loong::cli
