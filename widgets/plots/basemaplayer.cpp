#include "plots/basemaplayer.h"

#include "geo/basemap.h"

#include "plots/qcpinclude.h"

#include <QDateTime>
#include <QFileInfo>
#include <QImage>
#include <QPixmap>

#include <optional>

namespace skytrace {

namespace {

struct CachedBasemap
{
    QString key;
    QPixmap pixmap;
    Basemap geometry; // extent only (argb cleared)
    QString error;
};

// One entry: a project has one basemap, and the GUI thread is the only caller (QPixmap).
CachedBasemap &cached(const BasemapSpec &spec, const LocalFrame &frame)
{
    static CachedBasemap cache;
    const QFileInfo info(spec.path);
    const QString key = spec.path + QLatin1Char('|')
        + QString::number(info.lastModified().toMSecsSinceEpoch()) + QLatin1Char('|') + frame.definition()
        + QLatin1Char('|') + QString::number(spec.opacity, 'g', 6);
    if (cache.key == key)
        return cache;
    cache = CachedBasemap {};
    cache.key = key;
    Expected<Basemap> map = loadBasemap(spec.path, frame);
    if (!map) {
        cache.error = map.error().toString();
        return cache;
    }
    QImage image(map->width, map->height, QImage::Format_ARGB32);
    for (int r = 0; r < map->height; ++r) {
        auto *line = reinterpret_cast<QRgb *>(image.scanLine(r));
        for (int c = 0; c < map->width; ++c) {
            const QRgb px = map->pixel(c, r);
            line[c] = qRgba(qRed(px), qGreen(px), qBlue(px), int(qAlpha(px) * spec.opacity + 0.5));
        }
    }
    cache.pixmap = QPixmap::fromImage(image);
    map->argb.clear();
    cache.geometry = std::move(*map);
    return cache;
}

} // namespace

QString basemapError(const AnalysisRun &run)
{
    if (!run.project.basemap || !run.data->frame)
        return {};
    return cached(*run.project.basemap, *run.data->frame).error;
}

bool addBasemap(QCustomPlot *plot, QCPAxisRect *rect, const AnalysisRun &run)
{
    if (!run.project.basemap || !run.data->frame)
        return false;
    const CachedBasemap &map = cached(*run.project.basemap, *run.data->frame);
    if (!plot->layer(QStringLiteral("basemap")))
        plot->addLayer(QStringLiteral("basemap"), plot->layer(QStringLiteral("grid")), QCustomPlot::limBelow);
    if (!map.error.isEmpty()) {
        auto *text = new QCPItemText(plot);
        text->setObjectName(QStringLiteral("basemap:error"));
        text->setClipAxisRect(rect);
        text->position->setAxisRect(rect);
        text->position->setType(QCPItemPosition::ptAxisRectRatio);
        text->position->setCoords(0.01, 0.99);
        text->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
        text->setText(QStringLiteral("basemap: ") + map.error);
        text->setColor(QColor(0xb0, 0x00, 0x00));
        return false;
    }
    auto *item = new QCPItemPixmap(plot);
    item->setObjectName(QStringLiteral("basemap"));
    item->setLayer(QStringLiteral("basemap"));
    item->setClipAxisRect(rect);
    item->setSelectable(false);
    for (QCPItemPosition *p : { item->topLeft, item->bottomRight }) {
        p->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        p->setAxisRect(rect);
        p->setType(QCPItemPosition::ptPlotCoords);
    }
    item->topLeft->setCoords(map.geometry.xMin, map.geometry.yMax);
    item->bottomRight->setCoords(map.geometry.xMax, map.geometry.yMin);
    item->setPixmap(map.pixmap);
    item->setScaled(true, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    return true;
}

} // namespace skytrace
