#include "views/legendtoggle.h"

#include "plots/qcpinclude.h"

namespace skytrace {

namespace {

bool toggleable(const QCPAbstractPlottable *plottable)
{
    return plottable && !plottable->objectName().isEmpty()
        && !plottable->objectName().startsWith(QLatin1String("bandLegend:"));
}

} // namespace

LegendToggle::LegendToggle(QCustomPlot *plot)
    : QObject(plot)
    , m_plot(plot)
{
    connect(m_plot, &QCustomPlot::legendClick, this,
        [this](QCPLegend *, QCPAbstractLegendItem *item, QMouseEvent *) {
            if (auto *entry = qobject_cast<QCPPlottableLegendItem *>(item))
                if (toggleable(entry->plottable()))
                    toggle(entry->plottable()->objectName());
        });
}

void LegendToggle::toggle(const QString &objectName)
{
    if (m_hidden.contains(objectName))
        m_hidden.remove(objectName);
    else
        m_hidden.insert(objectName);
    apply();
    m_plot->replot(QCustomPlot::rpQueuedReplot);
    emit toggled(objectName, m_hidden.contains(objectName));
}

void LegendToggle::apply()
{
    for (int i = 0; i < m_plot->plottableCount(); ++i) {
        QCPAbstractPlottable *plottable = m_plot->plottable(i);
        if (!toggleable(plottable))
            continue;
        const bool hidden = m_hidden.contains(plottable->objectName());
        plottable->setVisible(!hidden);
        // The plot's legend or another one (the timeline's IMM strip has its own).
        for (QCPLegend *legend : m_plot->findChildren<QCPLegend *>())
            if (QCPPlottableLegendItem *entry = legend->itemWithPlottable(plottable))
                entry->setTextColor(hidden ? QColor(0x99, 0x99, 0x99) : QColor(Qt::black));
    }
}

void LegendToggle::clear()
{
    m_hidden.clear();
    apply();
}

} // namespace skytrace
