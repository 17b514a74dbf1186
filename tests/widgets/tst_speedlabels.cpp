// Segment labels of the speed plot (timeline and exported figure) never overlap, however narrow the
// bands (issue #11 item 8: "12.0 ± 0.512.0 ± 0.4"): on the demo with its long segments split into
// many short ones, the rectangles of the labels that are shown — computed here from each label's
// pixel position, font, alignment and rotation, as QCPItemText draws them — do not intersect, at
// several widths and after a zoom; labels that fit are still shown. (The timeline also refits them
// after each layout and zoom with fitSpeedLabels, which tst_workbenchfeedback drives.)

#include "plots/qcpinclude.h"
#include "plots/speedplot.h"

#include <QtTest>

#include <memory>

using namespace skytrace;

namespace {

// The rectangle QCPItemText paints its text in (padding 0): across a band the text hangs centred
// below its anchor (AlignHCenter | AlignTop); turned by 90° it runs down from the anchor with its
// line height centred on it (AlignLeft | AlignVCenter, then rotated clockwise).
QRectF labelRect(const QCPItemText *label)
{
    const QPointF anchor = label->position->pixelPosition();
    const QFontMetricsF fm(label->font());
    const QSizeF size = fm.boundingRect(QRectF(0, 0, 10000, 10000), Qt::AlignHCenter, label->text()).size();
    if (label->rotation() == 0)
        return { anchor.x() - size.width() / 2, anchor.y(), size.width(), size.height() };
    return { anchor.x() - size.height() / 2, anchor.y(), size.height(), size.width() };
}

QList<QCPItemText *> labels(QCustomPlot &plot, bool visibleOnly)
{
    QList<QCPItemText *> out;
    for (int i = 0; i < plot.itemCount(); ++i)
        if (auto *text = qobject_cast<QCPItemText *>(plot.item(i)); text
            && text->objectName().startsWith(QLatin1String("label:")) && (!visibleOnly || text->visible()))
            out << text;
    return out;
}

// The first pair of shown labels whose rectangles intersect, as a message; empty if none.
QString firstOverlap(QCustomPlot &plot)
{
    const QList<QCPItemText *> shown = labels(plot, true);
    for (int i = 0; i < shown.size(); ++i)
        for (int j = i + 1; j < shown.size(); ++j)
            if (labelRect(shown[i]).intersects(labelRect(shown[j])))
                return QStringLiteral("%1 \"%2\" overlaps %3 \"%4\"")
                    .arg(shown[i]->objectName(), shown[i]->text(), shown[j]->objectName(), shown[j]->text());
    return {};
}

} // namespace

class TestSpeedLabels : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        auto project = loadProject(QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json"));
        QVERIFY(project);
        // S1–S2 (26–73.5 s) and S9 (172.5–192.5 s) cut into 1.5 s pieces, all of them CV.
        std::vector<Segment> segments;
        for (const Segment &seg : project->segments) {
            if (seg.name != QLatin1String("S1") && seg.name != QLatin1String("S2")
                && seg.name != QLatin1String("S9")) {
                segments.push_back(seg);
                continue;
            }
            int n = 0;
            for (double t = seg.startS; t + 1.5 <= seg.endS + 1e-9; t += 1.5) {
                Segment piece = seg;
                piece.name = QStringLiteral("%1.%2").arg(seg.name).arg(++n);
                piece.startS = t;
                piece.endS = std::min(seg.endS, t + 1.499);
                segments.push_back(piece);
            }
        }
        project->segments = segments;
        auto run = runAnalysis(*project);
        QVERIFY2(run, run ? "" : qPrintable(run.error().toString()));
        m_run = std::make_unique<AnalysisRun>(std::move(*run));
        QVERIFY(m_run->result.segments.size() > 50);
    }

    void labelsOfNarrowBandsNeverOverlap_data()
    {
        QTest::addColumn<int>("width");
        QTest::newRow("laptop timeline") << 700;
        QTest::newRow("desktop timeline") << 1100;
        QTest::newRow("wide") << 1800;
    }

    void labelsOfNarrowBandsNeverOverlap()
    {
        QFETCH(int, width);
        QCustomPlot plot;
        plot.resize(width, 380);
        // Built, laid out and built again at the real axis rect size (as the exporter and the timeline
        // do once the plot has a layout).
        buildSpeedPlot(&plot, *m_run, PlotStyle::screen());
        plot.replot(QCustomPlot::rpImmediateRefresh);
        SpeedPlotOptions keep;
        keep.rescale = false;
        buildSpeedPlot(&plot, *m_run, PlotStyle::screen(), keep);
        plot.replot(QCustomPlot::rpImmediateRefresh);
        const QString overlap = firstOverlap(plot);
        QVERIFY2(overlap.isEmpty(), qPrintable(overlap));
        // Not by hiding everything: the wide bands keep theirs, and some narrow ones too.
        const int shown = int(labels(plot, true).size());
        QVERIFY2(shown >= 10, qPrintable(QString::number(shown)));
        QVERIFY(shown < int(labels(plot, false).size()));

        // Zoomed in on the narrow pieces, they have room and more of them show, still apart.
        plot.xAxis->setRange(26.0, 50.0);
        buildSpeedPlot(&plot, *m_run, PlotStyle::screen(), keep);
        plot.replot(QCustomPlot::rpImmediateRefresh);
        const QString zoomedOverlap = firstOverlap(plot);
        QVERIFY2(zoomedOverlap.isEmpty(), qPrintable(zoomedOverlap));
        QVERIFY(int(labels(plot, true).size()) > shown / 2);
    }

private:
    std::unique_ptr<AnalysisRun> m_run;
};

QTEST_MAIN(TestSpeedLabels)
#include "tst_speedlabels.moc"
