#pragma once

// A random flight of the simulator's legs for testing the automatic segmentation (issue #15): after a
// climbing hover (take-off) and an acceleration, legs of CV, CA (along-track) and CT follow each other,
// never two of one kind in a row, with an occasional stop (decelerate, hover, accelerate), until
// `durationS`; then a deceleration and a descending hover (landing). Speeds stay in 4–20 m/s, turn
// rates 6–20 °/s, accelerations 0.5–1.5 m/s². The truth noise is the demo's (GPS 0.3 m correlated
// over 20 s, 1 % dropped samples, 0.35 m/s velocity jitter); RF detections are sparse (the scenario is
// about the truth). Deterministic for a seed.

#include "sim/scenario.h"

namespace skytrace::sim {

Scenario randomFlightScenario(quint64 seed, double durationS = 300.0);

// The model a leg stands for when a segmentation is scored: its `model`, else CV/CA/CT by kind and a
// hover excluded (unlike the simulator's own segment list, where a hover counts as CV).
QString legModelName(const Leg &leg);

} // namespace skytrace::sim
