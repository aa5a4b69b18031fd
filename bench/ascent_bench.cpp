// Google Benchmark for the native core. Besides the usual table it prints
// "name: value unit" lines that the README quotes (make bench).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <random>

#include <algorithm>
#include <vector>

#include "ascent/diagnosis.hpp"
#include "ascent/effects.hpp"
#include "ascent/scenario.hpp"
#include "ascent/simulation.hpp"

namespace {

using namespace ascent;

constexpr double three_hours_s = 10800.0;

Scenario default_three_hours() {
  Scenario s = default_scenario();
  s.integration.stop_time_s = three_hours_s;
  return s;
}

// The default scenario's first three hours, with the columns the web page plots.
void simulate_default_flight(benchmark::State& state) {
  const Scenario s = default_three_hours();
  const FlightModel model(s);
  SimulationOptions o;
  o.sample_interval_s = s.integration.output_interval_s;
  for (auto _ : state) {
    SimulationResult r = simulate(model, o);
    benchmark::DoNotOptimize(r.summary.max_altitude_m);
  }
}
BENCHMARK(simulate_default_flight)->Unit(benchmark::kMillisecond)->MinTime(1.0);

// A measured 3-hour flight of 300 points (every 36 s) with 10 m noise, made
// by the default scenario with a Froude-number drag it lacks (issue 3's case).
MeasuredFlight hidden_froude_flight() {
  Scenario truth = default_three_hours();
  truth.model.effects.push_back({"drag.froude", {{"froude_exponent", 0.3}}});
  SimulationOptions o;
  for (int i = 0; i < 300; ++i) o.sample_times_s.push_back(36.0 * i);
  o.diagnostics = false;
  const SimulationResult r = simulate(FlightModel(truth), o);
  std::mt19937 engine(1985);
  std::normal_distribution<double> noise_m(0.0, 10.0);
  MeasuredFlight m;
  m.source = "benchmark";
  m.time_s = r.trajectory.column(Channel::time_s);
  for (double z : r.trajectory.column(Channel::altitude_m)) m.altitude_m.push_back(z + noise_m(engine));
  return m;
}

// The whole catalog fitted to that flight, pairs included when needed.
void diagnose_three_hour_flight(benchmark::State& state) {
  const Scenario nominal = default_three_hours();
  const MeasuredFlight measured = hidden_froude_flight();
  int simulations = 0;
  for (auto _ : state) {
    const Diagnosis d = diagnose(nominal, measured, {});
    simulations = d.simulations;
    benchmark::DoNotOptimize(d.effects.front().rmse_after_m);
  }
  state.counters["simulations"] = simulations;
}
BENCHMARK(diagnose_three_hour_flight)->Unit(benchmark::kMillisecond)->Iterations(3);

// Median wall time of fn over runs, in milliseconds.
template <class F>
double median_ms(int runs, F&& fn) {
  std::vector<double> t;
  for (int i = 0; i < runs; ++i) {
    const auto start = std::chrono::steady_clock::now();
    fn();
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// The figures the README quotes, one per line.
void print_figures() {
  const Scenario s = default_three_hours();
  const FlightModel model(s);
  SimulationOptions o;
  o.sample_interval_s = s.integration.output_interval_s;
  SimulationResult last;
  const double flight_ms = median_ms(51, [&] { last = simulate(model, o); });
  std::printf("simulate_default_flight_ms: %.2f ms\n", flight_ms);
  std::printf("simulate_default_flight_steps: %ld steps\n", last.stats.accepted);
  const MeasuredFlight measured = hidden_froude_flight();
  Diagnosis d;
  const double diagnose_ms = median_ms(3, [&] { d = diagnose(s, measured, {}); });
  std::printf("diagnose_3h_300_points_ms: %.0f ms\n", diagnose_ms);
  std::printf("diagnose_3h_300_points_simulations: %d simulations\n", d.simulations);
  std::printf("diagnose_3h_300_points_top_effect: %s (rmse %.1f m -> %.1f m)\n", d.effects.front().id.c_str(),
              d.effects.front().rmse_before_m, d.effects.front().rmse_after_m);
  // The same on one thread, as the page's Web Worker runs it.
  DiagnosisOptions one;
  one.threads = 1;
  std::printf("diagnose_3h_300_points_one_thread_ms: %.0f ms\n", median_ms(3, [&] { d = diagnose(s, measured, one); }));
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  // The figures first, on a machine not yet warmed by seconds of benchmark
  // loops (this one's clock then slows by a quarter), then the usual table.
  print_figures();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
