#include "plots/basemaplayer.h"

#include "plots/qcpinclude.h"

#include <QImage>
#include <QPixmap>
#include <QVariant>

namespace skytrace {

namespace {

// The pixmap of the basemap last drawn on this plot, kept by the plot itself: a rebuild after a
// segment edit does not convert the run's pixels again (2048² pixels are 16 MB, ~20 ms to convert).
// The key names the file version, frame and opacity, so equal keys are equal pixels.
QPixmap pixmapFor(QCustomPlot *plot, const RunBasemap &basemap)
{
    constexpr const char *kKey = "skytraceBasemapKey";
    constexpr const char *kPixmap = "skytraceBasemapPixmap";
    if (plot->property(kKey).toString() == basemap.key) {
        const QPixmap kept = plot->property(kPixmap).value<QPixmap>();
        if (!kept.isNull())
            return kept;
    }
    const Basemap &map = basemap.map;
    // The run's pixels as they are (0xAARRGGBB words are QImage's ARGB32), converted once.
    const QImage image(reinterpret_cast<const uchar *>(map.argb.data()), map.width, map.height,
        qsizetype(map.width) * 4, QImage::Format_ARGB32);
    const QPixmap pixmap = QPixmap::fromImage(image);
    plot->setProperty(kKey, basemap.key);
    plot->setProperty(kPixmap, pixmap);
    return pixmap;
}

} // namespace

QString basemapError(const AnalysisRun &run)
{
    return run.basemap && run.basemap->error ? run.basemap->error->toString() : QString();
}

bool addBasemap(QCustomPlot *plot, QCPAxisRect *rect, const AnalysisRun &run)
{
    if (!run.basemap)
        return false;
    const RunBasemap &basemap = *run.basemap;
    if (!plot->layer(QStringLiteral("basemap")))
        plot->addLayer(QStringLiteral("basemap"), plot->layer(QStringLiteral("grid")), QCustomPlot::limBelow);
    if (basemap.error) {
        auto *text = new QCPItemText(plot);
        text->setObjectName(QStringLiteral("basemap:error"));
        text->setClipAxisRect(rect);
        text->position->setAxisRect(rect);
        text->position->setType(QCPItemPosition::ptAxisRectRatio);
        text->position->setCoords(0.01, 0.99);
        text->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
        text->setText(QStringLiteral("basemap: ") + basemap.error->toString());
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
    item->topLeft->setCoords(basemap.map.xMin, basemap.map.yMax);
    item->bottomRight->setCoords(basemap.map.xMax, basemap.map.yMin);
    item->setPixmap(pixmapFor(plot, basemap));
    item->setScaled(true, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    return true;
}

} // namespace skytrace
