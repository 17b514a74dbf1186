#pragma once

// Includes qcustomplot.h for code compiled with QT_NO_FOREACH: QCustomPlot 2.1's header uses Qt's
// `foreach` keyword in two templates (plottableAt, itemAt), so it is defined as a range-for for this
// header only.

#ifndef foreach
#define foreach(declaration, container) for (declaration : container)
#define SKYTRACE_DEFINED_FOREACH
#endif
#include <qcustomplot.h>
#ifdef SKYTRACE_DEFINED_FOREACH
#undef foreach
#undef SKYTRACE_DEFINED_FOREACH
#endif
