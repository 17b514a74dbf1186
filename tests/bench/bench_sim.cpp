// Simulation and RF geometry costs: one multilateration solve, one GDOP evaluation (the unit cost of a
// GDOP map) and generating the whole demo experiment.

#include "rf/multilaterationsolver.h"
#include "rf/tdoacrlb.h"
#include "rf/tdoamodel.h"
#include "sim/demoscenario.h"
#include "sim/experimentsimulator.h"
#include "sim/simulationwriter.h"
#include "util/random.h"

#include <benchmark/benchmark.h>

using namespace skytrace;

namespace {

std::vector<Eigen::Vector3d> sensors()
{
    return { { -175.0, -140.0, 96.5 }, { 145.0, -125.0, 97.8 }, { 120.0, 140.0, 95.2 },
        { -185.0, 105.0, 96.9 } };
}

void BM_MultilaterationSolve(benchmark::State &state)
{
    const rf::TdoaModel model = rf::TdoaModel::create(sensors()).value();
    rf::MultilaterationOptions options;
    options.altitude = 130.0;
    options.timingSigmaNs = 15.0;
    const rf::MultilaterationSolver solver(options);
    // A fixed set of noisy measurements at points over the flight area.
    Random random(1);
    std::vector<rf::MeasurementVector> measurements;
    for (int i = 0; i < 256; ++i) {
        const Eigen::Vector3d p(random.uniform(-250, 250), random.uniform(-250, 250), 130.0);
        rf::MeasurementVector arrivals(4);
        for (int s = 0; s < 4; ++s)
            arrivals[s] = rf::metresToNs((p - model.sensors()[size_t(s)]).norm()) + random.normal(0.0, 15.0);
        measurements.push_back(model.tdoasFromArrivals(arrivals));
    }
    size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(solver.solve(model, measurements[i++ & 255]));
    }
}
BENCHMARK(BM_MultilaterationSolve);

void BM_GdopAt(benchmark::State &state)
{
    const auto s = sensors();
    double x = -300.0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(rf::gdopAt(s, { x, 40.0, 130.0 }));
        x = x > 300.0 ? -300.0 : x + 0.37;
    }
}
BENCHMARK(BM_GdopAt);

void BM_GenerateDemo(benchmark::State &state)
{
    const sim::Scenario scenario = sim::demoScenario();
    for (auto _ : state) {
        const auto result = sim::ExperimentSimulator::run(scenario);
        benchmark::DoNotOptimize(sim::SimulationWriter::truthCsv(*result));
        benchmark::DoNotOptimize(sim::SimulationWriter::estimatesCsv(*result));
    }
}
BENCHMARK(BM_GenerateDemo)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
