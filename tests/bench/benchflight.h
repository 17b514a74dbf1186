#pragma once

// The long simulated flights of the benchmarks (issue #13): a racetrack over the demo field, 30 s
// straight legs and 12 s turns, each its own segment, after an excluded 10 s take-off hover. One hour
// is 36,000 truth samples, 3,600 RF estimates and ~170 segments; ten hours ~356 k, ~33.6 k and 1,715.
// Written with SimulationWriter into dir like a user's experiment; returns the project file.

#include "sim/demoscenario.h"
#include "sim/experimentsimulator.h"
#include "sim/simulationwriter.h"

#include <QString>

namespace skytrace::bench {

inline QString writeRacetrackFlight(const QString &dir, double durationS, const QString &projectName)
{
    sim::Scenario s = sim::demoScenario();
    s.legs.clear();
    s.legs.push_back(sim::Leg::hover(10.0, 2.0).excluded(QStringLiteral("take-off")));
    int n = 0;
    for (double t = 10.0; t < durationS; t += 42.0) {
        const QString id = QString::number(++n);
        s.legs.push_back(sim::Leg::cv(30.0, 10.0, n % 2 ? 90.0 : 270.0).inSegment(QStringLiteral("L") + id));
        s.legs.push_back(sim::Leg::ct(12.0, 15.0).inSegment(QStringLiteral("T") + id));
    }
    Expected<sim::SimulationResult> result = sim::ExperimentSimulator::run(s);
    if (!result)
        qFatal("simulation failed: %s", qPrintable(result.error().toString()));
    sim::SimulationFileNames names;
    names.project = projectName;
    if (!sim::SimulationWriter::writeAll(*result, dir, names))
        qFatal("cannot write the simulated flight");
    return dir + QLatin1Char('/') + names.project;
}

} // namespace skytrace::bench
