#include "panels/panelregistry.h"

#include "panels/glitchespanel.h"
#include "panels/inspectorpanel.h"
#include "panels/parameterspanel.h"
#include "panels/segmentspanel.h"
#include "panels/statisticspanel.h"
#include "panels/strategiespanel.h"

#include <QCoreApplication>

namespace skytrace {

namespace {

template<typename Panel>
QWidget *make(Document *document, QWidget *parent)
{
    return new Panel(document, parent);
}

using Place = PanelInfo::Place;

// Segments | Statistics (tabbed with Strategies) along the bottom; Parameters above Point (tabbed
// with Glitches) on the right.
constexpr PanelInfo kPanels[] = {
    { "segments", QT_TRANSLATE_NOOP("Panels", "Segments"), Qt::BottomDockWidgetArea, Place::Alone, nullptr,
        false, false, make<SegmentsPanel> },
    { "statistics", QT_TRANSLATE_NOOP("Panels", "Statistics"), Qt::BottomDockWidgetArea, Place::RightOf,
        "segments", false, true, make<StatisticsPanel> },
    { "strategies", QT_TRANSLATE_NOOP("Panels", "Strategies"), Qt::BottomDockWidgetArea, Place::TabbedWith,
        "statistics", false, false, make<StrategiesPanel> },
    { "parameters", QT_TRANSLATE_NOOP("Panels", "Parameters"), Qt::RightDockWidgetArea, Place::Alone, nullptr,
        true, false, make<ParametersPanel> },
    { "inspector", QT_TRANSLATE_NOOP("Panels", "Point"), Qt::RightDockWidgetArea, Place::Below, "parameters",
        true, true, make<InspectorPanel> },
    { "glitches", QT_TRANSLATE_NOOP("Panels", "Glitches"), Qt::RightDockWidgetArea, Place::TabbedWith,
        "inspector", false, false, make<GlitchesPanel> },
};

} // namespace

std::span<const PanelInfo> panelRegistry() { return kPanels; }

QString panelTitle(const PanelInfo &panel) { return QCoreApplication::translate("Panels", panel.title); }

} // namespace skytrace
