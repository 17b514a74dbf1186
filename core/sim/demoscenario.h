#pragma once

// The demo experiment of DESIGN §11: four sensors in the open field of Dorothea Dix Park, Raleigh, a
// ~5 minute flight at 10–20 m/s shaped like the paper's (S1–S2 CT; S4, S5, S7 CA; S3, S6, S8–S11 CV;
// excluded take-off, turns and gaps with missing data), RF estimates with the paper's error level and
// ~10 % detections of other emitters. resources/demo/ holds its output for kDemoSeed.

#include "sim/scenario.h"

namespace skytrace::sim {

inline constexpr quint64 kDemoSeed = 20240514;

Scenario demoScenario(quint64 seed = kDemoSeed);

} // namespace skytrace::sim
