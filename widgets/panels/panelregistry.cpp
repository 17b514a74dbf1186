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
    { .id = "segments",
        .title = QT_TRANSLATE_NOOP("Panels", "Segments"),
        .area = Qt::BottomDockWidgetArea,
        .place = Place::Alone,
        .relativeTo = nullptr,
        .scrolls = false,
        .raised = false,
        .create = make<SegmentsPanel> },
    { .id = "statistics",
        .title = QT_TRANSLATE_NOOP("Panels", "Statistics"),
        .area = Qt::BottomDockWidgetArea,
        .place = Place::RightOf,
        .relativeTo = "segments",
        .scrolls = false,
        .raised = true,
        .create = make<StatisticsPanel> },
    { .id = "strategies",
        .title = QT_TRANSLATE_NOOP("Panels", "Strategies"),
        .area = Qt::BottomDockWidgetArea,
        .place = Place::TabbedWith,
        .relativeTo = "statistics",
        .scrolls = false,
        .raised = false,
        .create = make<StrategiesPanel> },
    { .id = "parameters",
        .title = QT_TRANSLATE_NOOP("Panels", "Parameters"),
        .area = Qt::RightDockWidgetArea,
        .place = Place::Alone,
        .relativeTo = nullptr,
        .scrolls = true,
        .raised = false,
        .create = make<ParametersPanel> },
    { .id = "inspector",
        .title = QT_TRANSLATE_NOOP("Panels", "Point"),
        .area = Qt::RightDockWidgetArea,
        .place = Place::Below,
        .relativeTo = "parameters",
        .scrolls = true,
        .raised = true,
        .create = make<InspectorPanel> },
    { .id = "glitches",
        .title = QT_TRANSLATE_NOOP("Panels", "Glitches"),
        .area = Qt::RightDockWidgetArea,
        .place = Place::TabbedWith,
        .relativeTo = "inspector",
        .scrolls = false,
        .raised = false,
        .create = make<GlitchesPanel> },
};

} // namespace

std::span<const PanelInfo> panelRegistry() { return kPanels; }

QString panelTitle(const PanelInfo &panel) { return QCoreApplication::translate("Panels", panel.title); }

} // namespace skytrace
