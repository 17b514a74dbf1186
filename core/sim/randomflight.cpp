#include "sim/randomflight.h"

#include "util/random.h"

#include <algorithm>

namespace skytrace::sim {

namespace {

constexpr double kLatPerMetre = 1.0 / 110950.0;
constexpr double kLonPerMetre = 1.0 / 90315.0;

} // namespace

QString legModelName(const Leg &leg)
{
    if (!leg.model.isEmpty())
        return leg.model;
    switch (leg.kind) {
    case Leg::Kind::ConstantVelocity:
        return QStringLiteral("CV");
    case Leg::Kind::ConstantAcceleration:
        return QStringLiteral("CA");
    case Leg::Kind::ConstantTurn:
        return QStringLiteral("CT");
    case Leg::Kind::Hover:
        return QStringLiteral("excluded");
    }
    return {};
}

Scenario randomFlightScenario(quint64 seed, double durationS)
{
    Random random(seed);
    Scenario s;
    s.name = QStringLiteral("random flight %1").arg(seed);
    s.seed = seed;
    s.startTime = TimeNs(1'715'695'205) * kNsPerSecond; // 2024-05-14 14:00:05 UTC
    const double lat0 = 35.77, lon0 = -78.657;
    s.startLat = lat0;
    s.startLon = lon0;
    s.startAlt = 94.0;
    s.startHeadingDeg = random.uniform(0.0, 360.0);
    for (int i = 0; i < 4; ++i) {
        const double east = (i == 1 || i == 2) ? 400.0 : -400.0, north = i >= 2 ? 400.0 : -400.0;
        s.sensors.push_back({ QStringLiteral("RF%1").arg(i + 1), lat0 + north * kLatPerMetre,
            lon0 + east * kLonPerMetre, 96.0 });
    }

    double speed = random.uniform(8.0, 14.0);
    s.legs.push_back(Leg::hover(random.uniform(6.0, 10.0), 2.0));
    s.legs.push_back(Leg::caAlongTrack(speed / 2.0, 2.0));
    double t = s.legs[0].durationS + s.legs[1].durationS;
    Leg::Kind previous = Leg::Kind::ConstantAcceleration;
    while (t < durationS) {
        if (random.bernoulli(0.08) && previous != Leg::Kind::ConstantAcceleration) {
            const double stop = random.uniform(6.0, 12.0);
            const double next = random.uniform(8.0, 14.0);
            s.legs.push_back(Leg::caAlongTrack(speed / 1.5, -1.5));
            s.legs.push_back(Leg::hover(stop));
            s.legs.push_back(Leg::caAlongTrack(next / 1.5, 1.5));
            t += speed / 1.5 + stop + next / 1.5;
            speed = next;
            previous = Leg::Kind::ConstantAcceleration;
            continue;
        }
        Leg::Kind kind;
        do {
            kind = std::array { Leg::Kind::ConstantVelocity, Leg::Kind::ConstantAcceleration,
                Leg::Kind::ConstantTurn }[std::size_t(random.uniformInt(3))];
        } while (kind == previous);
        Leg leg;
        if (kind == Leg::Kind::ConstantVelocity) {
            leg = Leg::cv(random.uniform(8.0, 20.0));
        } else if (kind == Leg::Kind::ConstantTurn) {
            const double rate = random.uniform(6.0, 20.0) * (random.bernoulli(0.5) ? 1.0 : -1.0);
            leg = Leg::ct(random.uniform(8.0, 20.0), rate);
        } else {
            const bool faster = speed < 8.0 || (speed < 16.0 && random.bernoulli(0.5));
            const double a = random.uniform(0.5, 1.5) * (faster ? 1.0 : -1.0);
            const double room = faster ? 20.0 - speed : speed - 4.0;
            const double d = std::clamp(random.uniform(5.0, 12.0), 3.0, room / std::abs(a));
            leg = Leg::caAlongTrack(d, a);
            speed += a * d;
        }
        s.legs.push_back(leg);
        t += leg.durationS;
        previous = kind;
    }
    s.legs.push_back(Leg::caAlongTrack(speed / 1.5, -1.5));
    s.legs.push_back(Leg::hover(random.uniform(6.0, 10.0), -2.0));

    s.truth.velocityJitter = 0.35;
    s.truth.velocityJitterTimeS = 4.0;
    s.rf.meanIntervalS = 5.0;
    s.rf.glitchProbability = 0.0;
    return s;
}

} // namespace skytrace::sim
