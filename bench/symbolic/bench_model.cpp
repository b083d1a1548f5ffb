// Speed of the emitted quadrotor model and of the generator itself.
//   model/f_jac: one call of the generated [f, df/dx, df/du] (checked-in generated code, -O3)
//   generator/model: build the model, differentiate, emit the C module
// Run: build/release/bench/symbolic/bench_model  (prints mean, median, stddev over repetitions)
#include <benchmark/benchmark.h>

#include <vector>

#include "loong_default_model.h"
#include "model_codegen.hpp"

namespace {

void model_f_jac(benchmark::State& state) {
  std::vector<double> x(19, 0.0), u(5, 0.0), xdot(19), A(LOONG_DEFAULT_F_JAC_OUT1_NNZ),
      B(LOONG_DEFAULT_F_JAC_OUT2_NNZ);
  x[3] = 0.8;
  x[4] = 0.2;
  x[5] = -0.4;
  x[6] = 0.4;
  for (int i = 7; i < 19; ++i) x[i] = 0.1 * i;
  const double* in[] = {x.data(), u.data()};
  double* out[] = {xdot.data(), A.data(), B.data()};
  for (auto _ : state) {
    benchmark::DoNotOptimize(x.data());
    loong_default_f_jac(in, out, nullptr);
    benchmark::DoNotOptimize(A.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(model_f_jac)
    ->Iterations(200000)
    ->Repetitions(11)
    ->ReportAggregatesOnly(true)
    ->Unit(benchmark::kNanosecond);

void generator_model(benchmark::State& state) {
  for (auto _ : state) {
    auto r = loong::generate_model_code(loong::models::QuadrotorParams::paper_default());
    benchmark::DoNotOptimize(r.module.functions().size());
  }
}
BENCHMARK(generator_model)
    ->Iterations(5)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
