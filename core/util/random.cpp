#include "util/random.h"

#include <cmath>
#include <numbers>

namespace skytrace {

namespace {

quint64 splitMix64(quint64 &x) noexcept
{
    quint64 z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

constexpr quint64 rotl(quint64 x, int k) noexcept { return (x << k) | (x >> (64 - k)); }

} // namespace

Random::Random(quint64 seed) noexcept
{
    quint64 x = seed;
    for (quint64 &word : m_state)
        word = splitMix64(x);
}

quint64 Random::nextU64() noexcept
{
    const quint64 result = rotl(m_state[1] * 5, 7) * 9;
    const quint64 t = m_state[1] << 17;
    m_state[2] ^= m_state[0];
    m_state[3] ^= m_state[1];
    m_state[1] ^= m_state[2];
    m_state[0] ^= m_state[3];
    m_state[2] ^= t;
    m_state[3] = rotl(m_state[3], 45);
    return result;
}

double Random::uniform() noexcept { return double(nextU64() >> 11) * 0x1.0p-53; }

int Random::uniformInt(int n) noexcept
{
    if (n <= 1)
        return 0;
    const quint64 range = quint64(n);
    const quint64 limit = ~quint64(0) - (~quint64(0) % range); // reject the biased tail
    quint64 x = nextU64();
    while (x >= limit)
        x = nextU64();
    return int(x % range);
}

double Random::normal() noexcept
{
    if (m_hasSpare) {
        m_hasSpare = false;
        return m_spare;
    }
    const double u1 = 1.0 - uniform(); // (0, 1]: log is finite
    const double u2 = uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * std::numbers::pi * u2;
    m_spare = radius * std::sin(angle);
    m_hasSpare = true;
    return radius * std::cos(angle);
}

Random Random::split(quint64 stream) noexcept
{
    quint64 x = nextU64() ^ (stream * 0xd1342543de82ef95ULL);
    return Random(splitMix64(x));
}

} // namespace skytrace
