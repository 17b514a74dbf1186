// Scatter symbols drawn as sprites on raster painters (plots/piecewiselines.h, issue #13): painted
// into real images at the figures' export scale, a PiecewiseCurve's and a PiecewiseGraph's symbols
// land where QCustomPlot's own QCPCurve / QCPGraph draw them (every pixel within a small colour
// difference; symbols half a pixel off fail the same comparison), and the sprites are used only where
// they are allowed (raster, enough symbols, plain shapes, no rotation).

#include "imagecompare.h"

#include "plots/piecewiselines.h"
#include "plots/qcpinclude.h"

#include <QBuffer>
#include <QImage>
#include <QRandomGenerator>
#include <QSvgGenerator>
#include <QtTest>

using namespace skytrace;

namespace {

constexpr double kScale = 300.0 / 96.0; // a 300 dpi PNG of a plot laid out at 96 dpi

// The largest difference of one colour channel between two images of the same size.
int maxChannelDifference(const QImage &a, const QImage &b)
{
    int worst = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            worst = std::max({ worst, std::abs(qRed(p) - qRed(q)), std::abs(qGreen(p) - qGreen(q)),
                std::abs(qBlue(p) - qBlue(q)) });
        }
    return worst;
}

// The plot painted as the PNG export paints it: at kScale, non-cosmetic pens.
QImage paint(QCustomPlot &plot)
{
    const QSize logical(320, 240);
    QImage image(
        int(logical.width() * kScale), int(logical.height() * kScale), QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    QCPPainter painter(&image);
    painter.setMode(QCPPainter::pmNonCosmetic);
    painter.scale(kScale, kScale);
    plot.toPainter(&painter, logical.width(), logical.height());
    return image.convertToFormat(QImage::Format_RGB32);
}

struct Symbols
{
    QVector<double> x, y;
};

Symbols randomSymbols(int n, double shift = 0)
{
    QRandomGenerator rng(7);
    Symbols s;
    for (int i = 0; i < n; ++i) {
        s.x << rng.bounded(100.0) + shift;
        s.y << rng.bounded(100.0);
    }
    std::sort(s.x.begin(), s.x.end()); // a graph's keys ascend
    return s;
}

// One plot with the symbols of `style` through a QCPCurve (piecewise or QCustomPlot's) or a graph.
QImage symbolsImage(const QCPScatterStyle &style, const Symbols &s, bool piecewise, bool graph)
{
    QCustomPlot plot;
    plot.resize(320, 240);
    QCPAxisRect *rect = plot.axisRect();
    rect->axis(QCPAxis::atBottom)->setRange(-5, 105);
    rect->axis(QCPAxis::atLeft)->setRange(-5, 105);
    QCPAbstractPlottable *p = nullptr;
    if (graph) {
        QCPGraph *g = piecewise ? addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft))
                                : plot.addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        g->setData(s.x, s.y, true);
        g->setLineStyle(QCPGraph::lsNone);
        g->setScatterStyle(style);
        p = g;
    } else {
        QCPCurve *c = piecewise ? addCurve(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft))
                                : new QCPCurve(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        c->setData(s.x, s.y);
        c->setLineStyle(QCPCurve::lsNone);
        c->setScatterStyle(style);
        p = c;
    }
    p->setPen(QPen(Qt::black, 0.8));
    return paint(plot);
}

} // namespace

class TestPiecewiseLines : public QObject
{
    Q_OBJECT

private slots:
    void spritesLandWhereQCustomPlotDraws_data();
    void spritesLandWhereQCustomPlotDraws();
    void spritesOnlyWhereAllowed();
    void vectorDiscsAreOnePath();
};

void TestPiecewiseLines::spritesLandWhereQCustomPlotDraws_data()
{
    QTest::addColumn<int>("shape");
    QTest::addColumn<bool>("graph");
    const QList<std::pair<const char *, QCPScatterStyle::ScatterShape>> shapes {
        { "disc", QCPScatterStyle::ssDisc }, { "circle", QCPScatterStyle::ssCircle },
        { "cross", QCPScatterStyle::ssCross }, { "square", QCPScatterStyle::ssSquare },
        { "diamond", QCPScatterStyle::ssDiamond }
    };
    for (const auto &[name, shape] : shapes) {
        QTest::newRow(qPrintable(QStringLiteral("curve %1").arg(QLatin1String(name)))) << int(shape) << false;
        QTest::newRow(qPrintable(QStringLiteral("graph %1").arg(QLatin1String(name)))) << int(shape) << true;
    }
}

void TestPiecewiseLines::spritesLandWhereQCustomPlotDraws()
{
    QFETCH(int, shape);
    QFETCH(bool, graph);
    const QCPScatterStyle style(
        QCPScatterStyle::ScatterShape(shape), QColor(86, 180, 233), QColor(86, 180, 233, 200), 5);
    const Symbols symbols = randomSymbols(400);
    const QImage sprites = symbolsImage(style, symbols, true, graph);
    const QImage own = symbolsImage(style, symbols, false, graph);
    QVERIFY(test::differingPixels(sprites, own) > 0); // drawn differently (else nothing is tested)
    const int worst = maxChannelDifference(sprites, own);
    QVERIFY2(worst <= 64, qPrintable(QString::number(worst)));
    QCOMPARE(test::unmatchedPixels(sprites, own), 0);
    // About half an image pixel off (0.5 / kScale logical px, at a little under 320 px for the
    // 110 units of the axis) is seen: the comparison can fail (35–42 above, 83–100 here).
    const double halfPixel = 0.5 / kScale * 110.0 / 320.0;
    const QImage off = symbolsImage(style, randomSymbols(400, halfPixel), false, graph);
    QVERIFY2(
        maxChannelDifference(off, own) > 64, qPrintable(QString::number(maxChannelDifference(off, own))));
}

void TestPiecewiseLines::spritesOnlyWhereAllowed()
{
    QImage image(200, 200, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    QVector<QPointF> many, few;
    for (int i = 0; i < 100; ++i)
        many << QPointF(1 + i * 1.7, 2 + i * 1.3);
    for (int i = 0; i < kMinSpriteSymbols - 1; ++i)
        few << many[i];
    const QCPScatterStyle disc(QCPScatterStyle::ssDisc, Qt::blue, Qt::blue, 4);
    QCPPainter painter(&image);
    painter.setPen(QPen(Qt::blue));
    painter.setBrush(Qt::blue);
    painter.setAntialiasing(true);
    QVERIFY(drawScattersAsSprites(&painter, disc, many));
    QVERIFY(!drawScattersAsSprites(&painter, disc, few));
    QVERIFY(!drawScattersAsSprites(&painter, QCPScatterStyle(QCPScatterStyle::ssNone), many));
    QVERIFY(!drawScattersAsSprites(&painter, QCPScatterStyle(QPixmap(3, 3)), many));
    painter.rotate(10);
    QVERIFY(!drawScattersAsSprites(&painter, disc, many));
    painter.resetTransform();
    painter.setAntialiasing(false); // QCustomPlot then rounds the symbols' lines
    QVERIFY(!drawScattersAsSprites(&painter, disc, many));
    painter.setAntialiasing(true);
    QVERIFY(drawScattersAsSprites(&painter, disc, many));
    painter.setMode(QCPPainter::pmVectorized); // PDF and SVG
    QVERIFY(!drawScattersAsSprites(&painter, disc, many));
}

// On a vector painter, discs filled and stroked in one opaque colour are one path (one SVG element)
// instead of one each; other symbols, translucent fills and raster painters are left to QCustomPlot.
void TestPiecewiseLines::vectorDiscsAreOnePath()
{
    QVector<QPointF> points;
    for (int i = 0; i < 100; ++i)
        points << QPointF(5 + i * 1.7, 5 + (i % 10) * 9.0);
    const auto svgPaths = [&points](const QCPScatterStyle &style, bool *onePath) {
        QByteArray bytes;
        QBuffer buffer(&bytes);
        buffer.open(QIODevice::WriteOnly);
        QSvgGenerator generator;
        generator.setOutputDevice(&buffer);
        generator.setSize(QSize(200, 100));
        {
            QCPPainter painter(&generator);
            painter.setMode(QCPPainter::pmVectorized);
            style.applyTo(&painter, QPen(Qt::black));
            *onePath = drawDiscsAsOnePath(&painter, style, points);
            if (!*onePath)
                for (const QPointF &p : points)
                    style.drawShape(&painter, p);
        }
        return int(bytes.count("<path") + bytes.count("<ellipse") + bytes.count("<circle"));
    };
    const QColor blue(86, 180, 233);
    bool onePath = false;
    QCOMPARE(svgPaths(QCPScatterStyle(QCPScatterStyle::ssDisc, blue, blue, 4), &onePath), 1);
    QVERIFY(onePath);
    QCOMPARE(svgPaths(QCPScatterStyle(QCPScatterStyle::ssDisc, Qt::black, blue, 4), &onePath), 100);
    QVERIFY(!onePath); // an outline of another colour: each disc's covers the one below
    QCOMPARE(svgPaths(QCPScatterStyle(QCPScatterStyle::ssDisc, blue, QColor(86, 180, 233, 100), 4), &onePath),
        100);
    QVERIFY(!onePath); // translucent: overlaps would blend once instead of twice
    QImage image(50, 50, QImage::Format_ARGB32_Premultiplied);
    QCPPainter raster(&image);
    QVERIFY(!drawDiscsAsOnePath(&raster, QCPScatterStyle(QCPScatterStyle::ssDisc, blue, blue, 4), points));
}

QTEST_MAIN(TestPiecewiseLines)
#include "tst_piecewiselines.moc"
