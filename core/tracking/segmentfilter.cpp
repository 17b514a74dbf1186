#include "tracking/segmentfilter.h"

#include "tracking/camodel.h"
#include "tracking/chisquare.h"
#include "tracking/ctmodel.h"
#include "tracking/cvmodel.h"
#include "tracking/ekf.h"
#include "tracking/rtssmoother.h"

namespace skytrace {

namespace {

using namespace tracking;

// Scatters a model-sized estimate into the common layout; absent components stay 0.
template<typename Model>
void writeEstimate(const typename Model::State &s, const typename Model::Matrix &P, FilterPoint &out) noexcept
{
    out.state.setZero();
    out.covariance.setZero();
    for (int i = 0; i < Model::N; ++i) {
        const int ci = Model::kCommonIndex[i];
        out.state(ci) = s(i);
        for (int j = 0; j < Model::N; ++j)
            out.covariance(ci, Model::kCommonIndex[j]) = P(i, j);
    }
}

template<typename Model>
void runModel(std::span<const Measurement> in, const FilterSettings &settings,
    std::vector<FilterPoint> &filtered, std::vector<FilterPoint> *smoothed) noexcept
{
    using State = typename Model::State;
    using Matrix = typename Model::Matrix;

    // One smoother per thread and model: its buffers outlive the call so that repeated runs (live
    // editing reruns every segment) do not allocate.
    thread_local RtsSmoother<Model::N> smoother;
    const bool smooth = smoothed != nullptr && settings.smoother;
    if (smooth)
        smoother.reset(in.size());

    const GatingOptions &gating = settings.gating;
    const double gate
        = gating.enabled ? chiSquareQuantile(2, gating.probability) : std::numeric_limits<double>::infinity();

    Ekf<Model> ekf(settings.q, settings.noise, settings.r, settings.init);
    filtered.resize(in.size());
    int consecutiveGated = 0;
    State prior = State::Zero();
    Matrix priorCov = Matrix::Identity();
    for (std::size_t k = 0; k < in.size(); ++k) {
        FilterPoint &out = filtered[k];
        out.nis = std::numeric_limits<double>::quiet_NaN();
        out.gated = false;
        out.reinitialized = false;
        bool restart = false;
        if (k == 0) {
            ekf.initialize(in[k].z);
            restart = true;
        } else {
            ekf.predict(in[k].t - in[k - 1].t);
            if (smooth) {
                prior = ekf.state();
                priorCov = ekf.covariance();
            }
            const auto innovation = ekf.innovation(in[k].z);
            out.nis = innovation.nis;
            if (innovation.nis > gate) {
                if (consecutiveGated >= gating.maxConsecutive) {
                    // The track has been lost for too long to trust the prediction: start over.
                    ekf.initialize(in[k].z);
                    out.reinitialized = true;
                    consecutiveGated = 0;
                    restart = true;
                } else {
                    ++consecutiveGated;
                    out.gated = true;
                }
            } else {
                consecutiveGated = 0;
                ekf.update(innovation);
            }
        }
        writeEstimate<Model>(ekf.state(), ekf.covariance(), out);
        if (smooth)
            smoother.push(prior, priorCov, ekf.transition(), ekf.state(), ekf.covariance(), restart);
    }

    if (!smoothed)
        return;
    if (!smooth) {
        smoothed->clear();
        return;
    }
    smoother.smooth();
    smoothed->resize(in.size());
    for (std::size_t k = 0; k < in.size(); ++k) {
        FilterPoint &out = (*smoothed)[k];
        writeEstimate<Model>(smoother.state(k), smoother.covariance(k), out);
        out.nis = filtered[k].nis;
        out.gated = filtered[k].gated;
        out.reinitialized = filtered[k].reinitialized;
    }
}

} // namespace

void runSegmentFilter(std::span<const Measurement> measurements, const FilterSettings &settings,
    std::vector<FilterPoint> &filtered, std::vector<FilterPoint> *smoothed) noexcept
{
    switch (settings.model) {
    case MotionModel::CV:
        return runModel<CvModel>(measurements, settings, filtered, smoothed);
    case MotionModel::CA:
        return runModel<CaModel>(measurements, settings, filtered, smoothed);
    case MotionModel::CT:
        return runModel<CtModel>(measurements, settings, filtered, smoothed);
    }
}

} // namespace skytrace
