#pragma once

// Include QCustomPlot through this header. Skytrace builds with QT_NO_FOREACH, but qcustomplot.h
// 2.1 uses `foreach` in two member templates (plottableAt, itemAt); a range-for stands in for it
// while the header is read. Q_FOREACH copies the container; these loops do not modify it, so the
// range-for is equivalent.

#if defined(QT_NO_FOREACH) && !defined(foreach)
#define SKYTRACE_QCP_FOREACH_SHIM
#define foreach(declaration, container) for (declaration : container)
#endif

#include <qcustomplot.h>

#ifdef SKYTRACE_QCP_FOREACH_SHIM
#undef foreach
#undef SKYTRACE_QCP_FOREACH_SHIM
#endif
