#pragma once

// Random is Skytrace's own pseudo-random generator (the simulator's noise, the clock-offset bootstrap):
// xoshiro256** seeded through SplitMix64, with uniform and Box–Muller normal variates. Standard-library
// distributions differ between implementations; the integer and uniform streams here are identical for a seed
// on every platform. Normal variates go through std::log, std::sin and std::cos, which mainstream C libraries
// round alike in practice (not by guarantee); the simulator's 8-decimal output absorbs ulp-level differences.
// Cheap to copy; a copy continues the same sequence independently.

#include <QtGlobal>

#include <array>

namespace skytrace {

class Random
{
public:
    explicit Random(quint64 seed) noexcept;

    quint64 nextU64() noexcept;
    // Uniform in [0, 1) with 53 random bits.
    double uniform() noexcept;
    double uniform(double low, double high) noexcept { return low + (high - low) * uniform(); }
    // Uniform integer in [0, n) for n > 0, unbiased (rejection sampling).
    int uniformInt(int n) noexcept;
    bool bernoulli(double probability) noexcept { return uniform() < probability; }
    // Standard normal (Box–Muller; the second variate of each pair is kept for the next call).
    double normal() noexcept;
    double normal(double mean, double sigma) noexcept { return mean + sigma * normal(); }

    // A generator for an independent sub-stream (e.g. one per noise source), so that adding draws to
    // one source does not shift the others.
    Random split(quint64 stream) noexcept;

private:
    std::array<quint64, 4> m_state {};
    double m_spare = 0.0;
    bool m_hasSpare = false;
};

} // namespace skytrace
