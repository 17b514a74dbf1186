// Cost of the filter: one EKF step (predict + innovation + Joseph update) per model, and a whole
// 3,600-point segment (an hour at 1 Hz) through runSegmentFilter, with and without gating/smoothing.
// Targets (issue #13): ≤ 40 ns per CV step, ≤ 80 ns CA, ≤ 120 ns CT (CPU time).

#include "tracking/camodel.h"
#include "tracking/ctmodel.h"
#include "tracking/cvmodel.h"
#include "tracking/ekf.h"
#include "tracking/immfilter.h"
#include "tracking/segmentfilter.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

using namespace skytrace;

namespace {

// A gently turning flight at 15 m/s, ~1 Hz with jitter, σ = 7 m noise.
std::vector<Measurement> flight(int n)
{
    std::mt19937_64 rng(1);
    std::normal_distribution<double> g(0, 7);
    std::uniform_real_distribution<double> dt(0.8, 1.2);
    std::vector<Measurement> m;
    double t = 0, x = 0, y = 0, heading = 0;
    for (int k = 0; k < n; ++k) {
        const double T = k ? dt(rng) : 0.0;
        t += T;
        heading += 0.05 * T * std::sin(0.01 * k);
        x += 15 * T * std::cos(heading);
        y += 15 * T * std::sin(heading);
        m.push_back({ t, Eigen::Vector2d(x + g(rng), y + g(rng)) });
    }
    return m;
}

// One step as a segment filter runs it: the per-axis form for CV and CA (P free of x–y terms), the
// coupled form for CT. BM_EkfStepCoupled forces the coupled form (what every step was before the
// per-axis form, and what the IMM's mixed estimates run), for a comparison in the same process.
template<typename Model, bool kAllowAxisForm = true>
void BM_EkfStep(benchmark::State &state)
{
    const std::vector<Measurement> m = flight(1024);
    tracking::Ekf<Model> ekf(
        ProcessNoise { 0.5, 0.5, 0.01 }, NoiseConvention::Continuous, { 50, 50 }, FilterInit {});
    ekf.allowAxisForm(kAllowAxisForm);
    ekf.initialize(m[0].z);
    std::size_t k = 1;
    for (auto _ : state) {
        ekf.predict(m[k].t - m[k - 1].t);
        ekf.update(ekf.innovation(m[k].z));
        benchmark::DoNotOptimize(ekf.state().data());
        benchmark::ClobberMemory();
        if (++k == m.size()) {
            k = 1;
            ekf.initialize(m[0].z);
        }
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_Segment3600(benchmark::State &state)
{
    const std::vector<Measurement> m = flight(3600);
    FilterSettings s;
    s.model = MotionModel(state.range(0));
    s.q = { 0.5, 0.5, 0.01 };
    s.r = { 50, 50 };
    s.gating.enabled = state.range(1) != 0;
    s.smoother = state.range(2) != 0;
    std::vector<FilterPoint> filtered, smoothed;
    for (auto _ : state) {
        runSegmentFilter(m, s, filtered, &smoothed);
        benchmark::DoNotOptimize(filtered.data());
        benchmark::DoNotOptimize(smoothed.data());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(m.size()));
    state.SetLabel(motionModelName(s.model).toStdString() + (s.gating.enabled ? " gated" : "")
        + (s.smoother ? " smoothed" : ""));
}

// The IMM over {CV, CA, CT} on one hour at 1 Hz (its modes behind ImmMode since the registry).
void BM_Imm3600(benchmark::State &state)
{
    const std::vector<Measurement> m = flight(3600);
    ImmSettings s;
    s.r = { 50, 50 };
    std::vector<ImmPoint> out;
    for (auto _ : state) {
        runImm(m, s, out);
        benchmark::DoNotOptimize(out.data());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(m.size()));
}

} // namespace

BENCHMARK(BM_Imm3600);
BENCHMARK_TEMPLATE(BM_EkfStep, tracking::CvModel);
BENCHMARK_TEMPLATE(BM_EkfStep, tracking::CaModel);
BENCHMARK_TEMPLATE(BM_EkfStep, tracking::CtModel);
template<typename Model>
void BM_EkfStepCoupled(benchmark::State &state)
{
    BM_EkfStep<Model, false>(state);
}
BENCHMARK_TEMPLATE(BM_EkfStepCoupled, tracking::CvModel);
BENCHMARK_TEMPLATE(BM_EkfStepCoupled, tracking::CaModel);
BENCHMARK(BM_Segment3600)
    ->ArgNames({ "model", "gating", "smoother" })
    ->Args({ int(MotionModel::CV), 0, 0 })
    ->Args({ int(MotionModel::CA), 0, 0 })
    ->Args({ int(MotionModel::CT), 0, 0 })
    ->Args({ int(MotionModel::CV), 1, 1 })
    ->Args({ int(MotionModel::CT), 1, 1 })
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
