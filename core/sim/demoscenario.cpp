#include "sim/demoscenario.h"

#include <QDateTime>
#include <QTimeZone>

namespace skytrace::sim {

namespace {

// Degrees per metre near the field (35.77° N): enough to place the sensors by their offsets.
constexpr double kOriginLat = 35.7700;
constexpr double kOriginLon = -78.6570;
constexpr double kLatPerMetre = 1.0 / 110950.0;
constexpr double kLonPerMetre = 1.0 / 90315.0;

Sensor sensorAt(const char *name, double east, double north, double alt)
{
    return Sensor { QString::fromLatin1(name), kOriginLat + north * kLatPerMetre,
        kOriginLon + east * kLonPerMetre, alt };
}

double startOfLeg(const std::vector<Leg> &legs, const QString &segment)
{
    double t = 0.0;
    for (const Leg &leg : legs) {
        if (leg.segment == segment)
            return t;
        t += leg.durationS;
    }
    return t;
}

} // namespace

Scenario demoScenario(quint64 seed)
{
    Scenario s;
    s.name = QStringLiteral("Dorothea Dix Park demo");
    s.seed = seed;
    s.startTime
        = QDateTime(QDate(2024, 5, 14), QTime(14, 0, 5), QTimeZone::utc()).toMSecsSinceEpoch() * kNsPerMs;

    // Sensors on masts around the field, 240–310 m apart (diagonals ~400 m).
    s.sensors = {
        sensorAt("RF1", -175.0, -140.0, 96.5),
        sensorAt("RF2", 145.0, -125.0, 97.8),
        sensorAt("RF3", 120.0, 140.0, 95.2),
        sensorAt("RF4", -185.0, 105.0, 96.9),
    };
    s.startLat = kOriginLat + 95.0 * kLatPerMetre;
    s.startLon = kOriginLon + 45.0 * kLonPerMetre;
    s.startAlt = 94.0;
    s.startHeadingDeg = 0.0;

    const QString gap1 = QStringLiteral("gap 1");
    const QString gap2 = QStringLiteral("gap 2");
    const QString turn2 = QStringLiteral("turn 2");
    s.legs = {
        Leg::hover(20.0, 1.8).excluded(QStringLiteral("take-off")), // climb to 36 m
        Leg::ca(6.0, 0.0, 2.0).excluded(QStringLiteral("take-off")), // north, to 12 m/s
        Leg::ct(22.5, 12.0).inSegment(QStringLiteral("S1")), // right, 270°
        Leg::ct(25.0, -8.0).inSegment(QStringLiteral("S2")), // left, 200°
        Leg::cv(10.0).inSegment(QStringLiteral("S3")),
        Leg::ct(9.0, -20.0).excluded(gap1).withRfDropout(),
        Leg::caAlongTrack(12.0, 0.45).inSegment(QStringLiteral("S4")), // 12 → 17.4 m/s
        Leg::caAlongTrack(12.0, -0.35, 0.9).inSegment(QStringLiteral("S5")), // curving right, slowing
        Leg::cv(5.0).inSegment(QStringLiteral("S6")),
        Leg::ct(9.0, -20.0).excluded(QStringLiteral("turn 1")),
        Leg::caAlongTrack(16.0, -0.3).inSegment(QStringLiteral("S7")), // braking to ~12 m/s
        Leg::cv(12.0).inSegment(QStringLiteral("S8")),
        Leg::ct(10.0, -18.0).excluded(gap2).withRfDropout(),
        Leg::caAlongTrack(4.0, 0.8).excluded(gap2),
        Leg::cv(20.0).inSegment(QStringLiteral("S9")),
        Leg::ct(9.0, -20.0).excluded(turn2),
        Leg::cv(14.0).inSegment(QStringLiteral("S10")),
        Leg::ct(9.0, -15.0).excluded(QStringLiteral("turn 3")),
        Leg::cv(15.0).inSegment(QStringLiteral("S11")),
        Leg::caAlongTrack(8.0, -1.8).excluded(QStringLiteral("landing")),
        Leg::hover(25.0, -1.44).excluded(QStringLiteral("landing")),
    };

    s.truth.rateHz = 10.0;
    s.truth.gpsSigmaM = 0.3;
    s.truth.gpsCorrelationS = 20.0;
    s.truth.altSigmaM = 0.5;
    s.truth.dropProbability = 0.01;
    s.truth.velocityJitter = 0.35;
    s.truth.velocityJitterTimeS = 4.0;
    // GPS outages inside the excluded stretches, like the paper's white bands.
    const double g1 = startOfLeg(s.legs, gap1);
    const double g2 = startOfLeg(s.legs, gap2);
    const double t2 = startOfLeg(s.legs, turn2);
    s.truth.gaps = { { g1 + 3.0, g1 + 5.5 }, { g2 + 2.0, g2 + 5.0 }, { t2 + 4.0, t2 + 5.5 } };

    s.rf.meanIntervalS = 1.0;
    s.rf.intervalJitterS = 0.25;
    s.rf.timingSigmaNs = 15.0;
    s.rf.multipathProbability = 0.12;
    s.rf.multipathMinNs = 20.0;
    s.rf.multipathMaxNs = 60.0;
    s.rf.glitchProbability = 0.10;
    s.rf.glitchMinM = 70.0;
    s.rf.glitchMaxM = 200.0;
    s.rf.dropoutProbability = 0.015;
    s.rf.dropoutMinS = 2.0;
    s.rf.dropoutMaxS = 5.0;
    s.rf.syncProbability = 0.6;
    s.rf.referenceSensor = 0;
    return s;
}

} // namespace skytrace::sim
