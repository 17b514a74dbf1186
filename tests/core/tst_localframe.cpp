#include "geo/localframe.h"

#include <QTest>

#include <cmath>
#include <numbers>
#include <thread>
#include <vector>

using namespace skytrace;

// Independent reference: the local ENU east/north of a small offset, from the WGS84 radii of curvature
// (N = a/sqrt(1-e²sin²φ) for east, M = a(1-e²)/(1-e²sin²φ)^1.5 for north).
static double primeVerticalRadius(double latDeg)
{
    const double a = 6378137.0;
    const double f = 1.0 / 298.257223563;
    const double e2 = f * (2 - f);
    const double s = std::sin(latDeg * std::numbers::pi / 180.0);
    return a / std::sqrt(1 - e2 * s * s);
}

class TestLocalFrame : public QObject
{
    Q_OBJECT
private slots:
    void enuKnownDistance()
    {
        auto frame = LocalFrame::create(FrameSpec {}, 47.0, 8.0);
        QVERIFY2(frame, qPrintable(frame ? QString() : frame.error().toString()));
        const Eigen::Vector2d p = frame->toLocal(47.0, 8.001);
        // 0.001° east at 47°N: 76.06 m (issue #2), ±0.01 m.
        QVERIFY2(std::abs(p.x() - 76.06) < 0.01, qPrintable(QString::number(p.x(), 'f', 4)));
        QVERIFY(std::abs(p.y()) < 0.01); // topocentric: the point drops slightly below the tangent plane
        const double expectedEast = primeVerticalRadius(47.0) * std::cos(47.0 * std::numbers::pi / 180.0)
            * 0.001 * std::numbers::pi / 180.0;
        QVERIFY(std::abs(p.x() - expectedEast) < 0.001);
        const Eigen::Vector2d o = frame->toLocal(47.0, 8.0);
        QVERIFY(o.norm() < 1e-6);
    }

    void roundTrip_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<double>("lat");
        QTest::addColumn<double>("lon");
        QTest::newRow("enu near") << 0 << 47.0012 << 7.9987;
        QTest::newRow("enu 5 km") << 0 << 47.04 << 8.05;
        QTest::newRow("utm") << 1 << 47.0012 << 7.9987;
        QTest::newRow("crs epsg") << 2 << 47.0012 << 7.9987;
        QTest::newRow("crs proj") << 3 << 47.0012 << 7.9987;
    }
    void roundTrip()
    {
        QFETCH(int, kind);
        QFETCH(double, lat);
        QFETCH(double, lon);
        FrameSpec spec;
        spec.kind = FrameSpec::Kind(std::min(kind, 2));
        spec.crs = kind == 2
            ? QStringLiteral("EPSG:32632")
            : QStringLiteral("+proj=tmerc +lat_0=47 +lon_0=8 +k=1 +x_0=0 +y_0=0 +ellps=WGS84 +units=m");
        auto frame = LocalFrame::create(spec, 47.0, 8.0);
        QVERIFY2(frame, qPrintable(frame ? QString() : frame.error().toString()));
        const Eigen::Vector2d p = frame->toLocal(lat, lon);
        const GeoPoint back = frame->toGeo(p.x(), p.y());
        QVERIFY2(std::abs(back.lat - lat) < 1e-9, qPrintable(QString::number(back.lat - lat)));
        QVERIFY(std::abs(back.lon - lon) < 1e-9);
    }

    void batchMatchesSingle()
    {
        auto frame = LocalFrame::create(FrameSpec {}, 35.77, -78.657);
        QVERIFY(frame);
        std::vector<double> a { 35.771, 35.769, 35.7705 };
        std::vector<double> b { -78.656, -78.658, -78.657 };
        const auto lat = a;
        const auto lon = b;
        frame->toLocal(a.data(), b.data(), 3);
        for (int i = 0; i < 3; ++i) {
            const Eigen::Vector2d p = frame->toLocal(lat[i], lon[i]);
            QCOMPARE(a[i], p.x());
            QCOMPARE(b[i], p.y());
        }
    }

    // One frame, shared by several threads converting at once (the GUI thread, the rerun worker and a
    // basemap job read the same PreparedData): each gets what it gets alone.
    void sharedAcrossThreads_data()
    {
        QTest::addColumn<int>("kind");
        QTest::newRow("enu") << int(FrameSpec::Kind::Enu);
        QTest::newRow("utm") << int(FrameSpec::Kind::Utm);
    }

    void sharedAcrossThreads()
    {
        QFETCH(int, kind);
        FrameSpec spec;
        spec.kind = FrameSpec::Kind(kind);
        const auto frame = LocalFrame::create(spec, 35.77, -78.657);
        QVERIFY(frame);
        constexpr int kPoints = 4000;
        const auto latOf = [](int i) { return 35.76 + 1e-5 * i; };
        const auto lonOf = [](int i) { return -78.66 + 7e-6 * i; };
        std::vector<Eigen::Vector2d> local(kPoints);
        std::vector<GeoPoint> geo(kPoints);
        for (int i = 0; i < kPoints; ++i) {
            local[std::size_t(i)] = frame->toLocal(latOf(i), lonOf(i));
            geo[std::size_t(i)] = frame->toGeo(local[std::size_t(i)].x(), local[std::size_t(i)].y());
        }
        constexpr int kThreads = 4;
        std::vector<int> mismatches(kThreads, 0);
        std::vector<std::thread> threads;
        for (int t = 0; t < kThreads; ++t) {
            threads.emplace_back([&, t] {
                for (int round = 0; round < 3; ++round) {
                    for (int i = 0; i < kPoints; ++i) {
                        const Eigen::Vector2d p = frame->toLocal(latOf(i), lonOf(i));
                        const GeoPoint g = frame->toGeo(p.x(), p.y());
                        if (p != local[std::size_t(i)] || g.lat != geo[std::size_t(i)].lat
                            || g.lon != geo[std::size_t(i)].lon)
                            ++mismatches[std::size_t(t)];
                    }
                    std::vector<double> a(64), b(64);
                    for (int i = 0; i < 64; ++i) {
                        a[std::size_t(i)] = latOf(i * 50);
                        b[std::size_t(i)] = lonOf(i * 50);
                    }
                    frame->toLocal(a.data(), b.data(), 64);
                    for (int i = 0; i < 64; ++i)
                        if (a[std::size_t(i)] != local[std::size_t(i * 50)].x()
                            || b[std::size_t(i)] != local[std::size_t(i * 50)].y())
                            ++mismatches[std::size_t(t)];
                }
            });
        }
        for (std::thread &thread : threads)
            thread.join();
        for (int t = 0; t < kThreads; ++t)
            QCOMPARE(mismatches[std::size_t(t)], 0);
    }

    void utmZone()
    {
        QCOMPARE(LocalFrame::utmZoneFor(35.77, -78.66), 17);
        QCOMPARE(LocalFrame::utmZoneFor(47.0, 8.0), 32);
        QCOMPARE(LocalFrame::utmZoneFor(60.0, 5.0), 32); // Norway exception
        FrameSpec spec;
        spec.kind = FrameSpec::Kind::Utm;
        auto frame = LocalFrame::create(spec, 35.77, -78.66);
        QVERIFY(frame);
        QCOMPARE(frame->utmZone(), 17);
        QVERIFY(frame->utmNorth());
        QCOMPARE(frame->description(), QStringLiteral("utm 17N"));
        // UTM easting of the central meridian (-81° for zone 17) is 500 km.
        const Eigen::Vector2d cm = frame->toLocal(35.77, -81.0);
        QVERIFY(std::abs(cm.x() - 500000.0) < 1e-3);
    }

    void badSpecs()
    {
        FrameSpec spec;
        spec.kind = FrameSpec::Kind::Crs;
        spec.crs = QStringLiteral("EPSG:999999");
        auto unknown = LocalFrame::create(spec, 47, 8);
        QVERIFY(!unknown);
        QVERIFY(unknown.error().message.contains(QStringLiteral("EPSG:999999")));
        spec.crs = QStringLiteral("EPSG:4326");
        auto geographic = LocalFrame::create(spec, 47, 8);
        QVERIFY(!geographic);
        QVERIFY(geographic.error().message.contains(QStringLiteral("geographic")));
        QVERIFY(!LocalFrame::create(FrameSpec {}, 95, 8));
    }

    // frame.crs must be a plane in metres (issue #29): EPSG:4978 (geocentric) was taken as one, and
    // its X, Y (metres from the Earth's centre) were used as east and north.
    void crsThatIsNoPlaneInMetresIsRefused_data()
    {
        QTest::addColumn<QString>("crs");
        QTest::addColumn<QString>("problem");
        QTest::newRow("geocentric") << QStringLiteral("EPSG:4978") << QStringLiteral("geocentric");
        QTest::newRow("geographic 2-D") << QStringLiteral("EPSG:4326") << QStringLiteral("geographic");
        QTest::newRow("geographic 3-D") << QStringLiteral("EPSG:4979") << QStringLiteral("geographic 3-D");
        QTest::newRow("projected in US feet")
            << QStringLiteral("EPSG:2264") << QStringLiteral("not metres"); // NC State Plane, ftUS
        QTest::newRow("engineering") << QStringLiteral(R"(LOCAL_CS["site grid",UNIT["metre",1]])")
                                     << QStringLiteral("engineering");
        QTest::newRow("vertical") << QStringLiteral("EPSG:5773") << QStringLiteral("vertical");
        QTest::newRow("geocentric PROJ string")
            << QStringLiteral("+proj=geocent +datum=WGS84 +units=m") << QStringLiteral("geocentric");
    }
    void crsThatIsNoPlaneInMetresIsRefused()
    {
        QFETCH(QString, crs);
        QFETCH(QString, problem);
        FrameSpec spec;
        spec.kind = FrameSpec::Kind::Crs;
        spec.crs = crs;
        const auto frame = LocalFrame::create(spec, 35.77, -78.66);
        QVERIFY2(!frame, qPrintable(crs));
        const QString message = frame.error().message;
        QVERIFY2(message.contains(QStringLiteral("\"frame.crs\"")) && message.contains(problem)
                && message.contains(QStringLiteral("projected CRS in metres")),
            qPrintable(message));
    }

    void projectedCrsInMetresIsAccepted_data()
    {
        QTest::addColumn<QString>("crs");
        QTest::newRow("utm") << QStringLiteral("EPSG:32617");
        QTest::newRow("web mercator") << QStringLiteral("EPSG:3857");
        QTest::newRow("state plane metres") << QStringLiteral("EPSG:32119"); // NC State Plane, m
        QTest::newRow("compound utm + height") << QStringLiteral("EPSG:32617+5773");
    }
    void projectedCrsInMetresIsAccepted()
    {
        QFETCH(QString, crs);
        FrameSpec spec;
        spec.kind = FrameSpec::Kind::Crs;
        spec.crs = crs;
        const auto frame = LocalFrame::create(spec, 35.77, -78.66);
        QVERIFY2(frame, qPrintable(frame ? QString() : frame.error().toString()));
        // 0.001° north is about 111 m in any of them (scale factors differ by < 0.1 %, Mercator's
        // 1/cos 35.77° = 1.23 aside).
        const double dy = (frame->toLocal(35.771, -78.66) - frame->toLocal(35.77, -78.66)).norm();
        QVERIFY2(dy > 110.0 && dy < 111.5 * 1.24, qPrintable(QString::number(dy)));
    }

    // The circular mean of longitudes against an independent one: the direction of the summed unit
    // vectors (atan2 of the summed sines and cosines), which agrees with the mean on the shortest arc
    // to the third order of the spread (< 1e-9° for a spread of a few hundredths of a degree).
    void meanLongitudeIsCircular_data()
    {
        QTest::addColumn<std::vector<double>>("lons");
        QTest::newRow("across 180") << std::vector<double> { 179.999, -179.999 };
        QTest::newRow("across 180, uneven") << std::vector<double> { 179.98, 179.995, -179.99, -179.97 };
        QTest::newRow("west of 180 only") << std::vector<double> { 179.97, 179.99, 179.995 };
        QTest::newRow("across 0") << std::vector<double> { -0.01, 0.02, 0.005 };
        QTest::newRow("Raleigh") << std::vector<double> { -78.661, -78.659, -78.66 };
        QTest::newRow("one") << std::vector<double> { -179.5 };
        QTest::newRow("on 180 and -180") << std::vector<double> { 180.0, -180.0 };
    }
    void meanLongitudeIsCircular()
    {
        QFETCH(std::vector<double>, lons);
        double sumSin = 0.0, sumCos = 0.0;
        for (const double lon : lons) {
            sumSin += std::sin(lon * std::numbers::pi / 180.0);
            sumCos += std::cos(lon * std::numbers::pi / 180.0);
        }
        const double expected = std::atan2(sumSin, sumCos) * 180.0 / std::numbers::pi;
        const double mean = meanLongitude(lons);
        QVERIFY2(mean >= -180.0 && mean <= 180.0, qPrintable(QString::number(mean, 'g', 17)));
        // As directions: 180 and -180 are one meridian.
        const double difference = std::remainder(mean - expected, 360.0);
        QVERIFY2(std::abs(difference) < 1e-9,
            qPrintable(QStringLiteral("%1 against %2").arg(mean, 0, 'g', 17).arg(expected, 0, 'g', 17)));
    }

    // Away from ±180° the mean is exactly the plain one (the frame origin, and so every output, keeps
    // its bits), and meanPosition() averages the latitudes plainly.
    void meanPositionAwayFromTheAntimeridianIsThePlainMean()
    {
        const std::vector<GeoPoint> sensors { { 35.769, -78.661 }, { 35.771, -78.659 },
            { 35.7703, -78.6571 } };
        double sumLat = 0, sumLon = 0;
        for (const GeoPoint &s : sensors) {
            sumLat += s.lat;
            sumLon += s.lon;
        }
        const GeoPoint mean = meanPosition(sensors);
        QCOMPARE(mean.lat, sumLat / 3.0); // bitwise: QCOMPARE on doubles is fuzzy, so compare again
        QVERIFY(mean.lat == sumLat / 3.0 && mean.lon == sumLon / 3.0);
        QVERIFY(std::isnan(meanPosition({}).lat) && std::isnan(meanLongitude({})));
        // Across 180°: the middle of 179.999 and -179.999 is 180 (the plain mean, 0, is 20,000 km away).
        const GeoPoint across
            = meanPosition(std::vector<GeoPoint> { { 35.769, 179.999 }, { 35.771, -179.999 } });
        QVERIFY2(std::abs(std::remainder(across.lon - 180.0, 360.0)) < 1e-9,
            qPrintable(QString::number(across.lon)));
        QVERIFY(std::abs(across.lat - 35.77) < 1e-12);
    }
};

QTEST_GUILESS_MAIN(TestLocalFrame)
#include "tst_localframe.moc"
