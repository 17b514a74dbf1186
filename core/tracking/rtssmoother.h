#pragma once

// Rauch–Tung–Striebel fixed-interval smoother (DESIGN §7 "smoother") over one forward filter run.
// The forward pass records, per point k, the posterior (s_k|k, P_k|k) and, for k > 0, the prior
// (s_k|k−1, P_k|k−1) and the F that produced it; smooth() then runs the backward recursion in place.
// A point recorded with `restart` (the first point, a re-initialisation) begins an independent chain:
// the point before it is not smoothed with information from after it. The buffers are owned here
// and keep their capacity across runs, so a long-lived smoother allocates only when a longer segment
// than any before comes along.

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace skytrace::tracking {

template<int N>
class RtsSmoother
{
public:
    using State = Eigen::Matrix<double, N, 1>;
    using Matrix = Eigen::Matrix<double, N, N>;

    // Forgets the previous run; reserves room for `points` records (the only allocation).
    void reset(std::size_t points)
    {
        m_steps.clear();
        m_steps.reserve(points);
    }

    // Records point k. prior/priorCov/F are ignored when restart is true. Must not be called more than
    // the `points` given to reset() (it would allocate).
    void push(const State &prior, const Matrix &priorCov, const Matrix &F, const State &posterior,
        const Matrix &posteriorCov, bool restart) noexcept
    {
        m_steps.push_back(Step { prior, posterior, priorCov, posteriorCov, F, restart });
    }

    // Backward pass: afterwards state(k)/covariance(k) are s_k|n, P_k|n (n = the end of k's chain).
    // C_k = P_k|k F_k+1ᵀ P_k+1|k⁻¹, s_k|n = s_k|k + C_k (s_k+1|n − s_k+1|k),
    // P_k|n = P_k|k + C_k (P_k+1|n − P_k+1|k) C_kᵀ.
    void smooth() noexcept
    {
        if (m_steps.size() < 2)
            return;
        for (std::size_t k = m_steps.size() - 1; k-- > 0;) {
            Step &cur = m_steps[k];
            const Step &next = m_steps[k + 1];
            if (next.restart)
                continue; // end of a chain: the filtered estimate is already the smoothed one
            // P_k+1|k is symmetric positive definite; solve instead of inverting.
            const Eigen::LDLT<Matrix> ldlt(next.priorCov);
            Matrix FP;
            FP.noalias() = next.F * cur.posteriorCov; // = (C_k P_k+1|k)ᵀ
            const Matrix Ct = ldlt.solve(FP);
            cur.posterior.noalias() += Ct.transpose() * (next.posterior - next.prior);
            const Matrix dP = next.posteriorCov - next.priorCov;
            Matrix tmp;
            tmp.noalias() = Ct.transpose() * dP;
            cur.posteriorCov.noalias() += tmp * Ct;
            const Matrix sym = cur.posteriorCov.transpose();
            cur.posteriorCov = 0.5 * (cur.posteriorCov + sym);
        }
    }

    std::size_t size() const noexcept { return m_steps.size(); }
    const State &state(std::size_t k) const noexcept { return m_steps[k].posterior; }
    const Matrix &covariance(std::size_t k) const noexcept { return m_steps[k].posteriorCov; }

private:
    struct Step
    {
        State prior;
        State posterior; // filtered before smooth(), smoothed after
        Matrix priorCov;
        Matrix posteriorCov;
        Matrix F;
        bool restart;
    };
    std::vector<Step> m_steps;
};

} // namespace skytrace::tracking
