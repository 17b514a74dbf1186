#include "project/project.h"

#include "specialfiles.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace skytrace;

namespace {
const char *kExample = R"({
  "skytrace": 1,
  "truth":     {"path": "gps.csv", "format": "auto", "columns": {"time": "ts"}, "time_format": "auto", "timezone": "UTC", "note": "kept"},
  "estimates": {"path": "sub/rf.csv"},
  "sensors":   {"path": "sensors.csv"},
  "frame":     {"type": "utm", "origin": "sensors"},
  "alignment": {"mode": "nearest", "tolerance_s": 0.1, "max_gap_s": 0.5, "offset_s": -1.5},
  "cleaning":  {"max_error_m": 55},
  "filter":    {"noise": "discrete", "init": {"sigma_v": 8, "sigma_a": 2, "sigma_omega": 0.2},
                "gating": {"enabled": true, "probability": 0.95, "max_consecutive": 4},
                "smoother": true, "imm": {"enabled": true, "p_stay": 0.9}},
  "segments":  [{"name": "S1", "start_s": 12.0, "end_s": 40.5, "model": "CT",
                 "q": {"x": 0.5, "y": 0.5, "omega": 0.01}, "r": {"x": 60, "y": 60}, "colour": "red"},
                {"name": "S2", "start_s": 41, "end_s": 60, "model": "excluded"}],
  "future_section": {"a": 1}
})";
} // namespace

class TestProject : public QObject
{
    Q_OBJECT
private slots:
    void parseExample()
    {
        auto p = parseProject(kExample, QStringLiteral("/data/exp/flight.skytrace.json"));
        QVERIFY2(p, qPrintable(p ? QString() : p.error().toString()));
        QCOMPARE(p->truth.path, QStringLiteral("/data/exp/gps.csv"));
        QCOMPARE(p->estimates.path, QStringLiteral("/data/exp/sub/rf.csv"));
        QCOMPARE(p->truth.columns.value(QStringLiteral("time")), QStringLiteral("ts"));
        QCOMPARE(p->frame.spec.kind, FrameSpec::Kind::Utm);
        QCOMPARE(p->alignment.mode, AlignmentMode::Nearest);
        QCOMPARE(p->alignment.offsetS, -1.5);
        QCOMPARE(p->maxErrorM, 55.0);
        QCOMPARE(p->filter.noise, NoiseConvention::Discrete);
        QCOMPARE(p->filter.init.sigmaV, 8.0);
        QVERIFY(p->filter.gating.enabled);
        QCOMPARE(p->filter.gating.maxConsecutive, 4);
        QVERIFY(p->filter.smoother);
        QVERIFY(p->filter.imm.enabled);
        QCOMPARE(p->filter.imm.pStay, 0.9);
        QCOMPARE(int(p->segments.size()), 2);
        QCOMPARE(p->segments[0].model, MotionModel::CT);
        QVERIFY(p->segments[0].q);
        QCOMPARE(p->segments[0].q->third, 0.01);
        QCOMPARE(p->segments[0].r->ry, 60.0);
        QCOMPARE(p->segments[1].model, SegmentModel::Excluded);
        QVERIFY(!p->segments[1].q);
        QCOMPARE(p->displayName(), QStringLiteral("flight"));
    }

    void saveKeepsUnknownKeysAndRelativePaths()
    {
        QTemporaryDir dir;
        auto p = parseProject(kExample, dir.filePath(QStringLiteral("a.skytrace.json")));
        QVERIFY(p);
        const QString target = dir.filePath(QStringLiteral("nested/b.skytrace.json"));
        QVERIFY(QDir().mkpath(dir.filePath(QStringLiteral("nested"))));
        QVERIFY(saveProject(*p, target));
        QFile f(target);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject root = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(root.value(QStringLiteral("truth")).toObject().value(QStringLiteral("path")).toString(),
            QStringLiteral("../gps.csv"));
        QCOMPARE(root.value(QStringLiteral("truth")).toObject().value(QStringLiteral("note")).toString(),
            QStringLiteral("kept"));
        QCOMPARE(
            root.value(QStringLiteral("future_section")).toObject().value(QStringLiteral("a")).toInt(), 1);
        QCOMPARE(root.value(QStringLiteral("segments"))
                     .toArray()
                     .at(0)
                     .toObject()
                     .value(QStringLiteral("colour"))
                     .toString(),
            QStringLiteral("red"));
        // Reloading gives the same project (paths resolve to the same absolute files).
        auto again = loadProject(target);
        QVERIFY2(again, qPrintable(again ? QString() : again.error().toString()));
        QCOMPARE(again->truth.path, p->truth.path);
        QCOMPARE(again->estimates.path, p->estimates.path);
        QCOMPARE(again->segments.size(), p->segments.size());
        for (std::size_t i = 0; i < p->segments.size(); ++i)
            QVERIFY(again->segments[i] == p->segments[i]);
        QCOMPARE(again->filter.gating.probability, 0.95);
        QVERIFY(again->filter.imm == p->filter.imm);
        QCOMPARE(serializeProject(*again, target), serializeProject(*p, target));
    }

    // A path that starts with ':' is a file next to the project, not one of Qt's resources, and
    // survives Save As to another folder (a fuzzer finding: ":truth.csv" came back as "/:truth.csv").
    void colonPathsAreFiles()
    {
        const QByteArray json
            = R"({"skytrace": 1, "truth": {"path": ":truth.csv"}, "estimates": {"path": "sub/:rf.csv"},
            "sensors": [{"name": "A", "lat": 35.7, "lon": -78.6}], "basemap": {"path": ":map.tif"}})";
        const Expected<Project> p = parseProject(json, QStringLiteral("/data/exp/p.skytrace.json"));
        QVERIFY2(p, qPrintable(p ? QString() : p.error().toString()));
        QCOMPARE(p->truth.path, QStringLiteral("/data/exp/:truth.csv"));
        QCOMPARE(p->estimates.path, QStringLiteral("/data/exp/sub/:rf.csv"));
        QVERIFY(p->basemap);
        QCOMPARE(p->basemap->path, QStringLiteral("/data/exp/:map.tif"));
        for (const QString &other : { QStringLiteral("/data/exp/p.skytrace.json"),
                 QStringLiteral("/data/elsewhere/deep/q.skytrace.json") }) {
            const Expected<Project> moved = parseProject(serializeProject(*p, other), other);
            QVERIFY2(moved, qPrintable(moved ? QString() : moved.error().toString()));
            QCOMPARE(moved->truth.path, p->truth.path);
            QCOMPARE(moved->estimates.path, p->estimates.path);
            QCOMPARE(moved->basemap->path, p->basemap->path);
        }
    }

    void errors_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("expected");
        QTest::addColumn<int>("line");
        QTest::newRow("syntax") << QByteArray("{\n \"skytrace\": 1,\n \"truth\": ,\n}")
                                << QStringLiteral("not valid JSON") << 3;
        QTest::newRow("not object") << QByteArray("[1]") << QStringLiteral("JSON object") << 1;
        QTest::newRow("tuning objective")
            << QByteArray(R"({"skytrace": 1, "truth": "a.csv", "tuning": {"objective": "guess"}})")
            << QStringLiteral("\"tuning.objective\" must be \"oracle\" or \"likelihood\"") << 0;
        QTest::newRow("tuning range")
            << QByteArray(R"({"skytrace": 1, "truth": "a.csv", "tuning": {"range_decades": 60}})")
            << QStringLiteral("\"tuning.range_decades\" must be a number from 0.1 to 6") << 0;
        QTest::newRow("tuning r") << QByteArray(R"({"skytrace": 1, "truth": "a.csv", "tuning": {"r": 1}})")
                                  << QStringLiteral("\"tuning.r\" must be true or false") << 0;
        QTest::newRow("no version") << QByteArray(R"({"truth": "a.csv"})")
                                    << QStringLiteral("version key is missing") << 0;
        QTest::newRow("newer") << QByteArray(R"({"skytrace": 2, "truth": "a", "estimates": "b"})")
                               << QStringLiteral("version 2 is newer") << 0;
        QTest::newRow("no truth") << QByteArray(R"({"skytrace": 1, "estimates": "b"})")
                                  << QStringLiteral("no \"truth\"") << 0;
        QTest::newRow("bad mode") << QByteArray(
            R"({"skytrace":1,"truth":"a","estimates":"b","alignment":{"mode":"x"}})")
                                  << QStringLiteral("alignment.mode") << 0;
        QTest::newRow("bad model") << QByteArray(
            R"({"skytrace":1,"truth":"a","estimates":"b","segments":[{"name":"A","start_s":0,"end_s":1,"model":"jerk"}]})")
                                   << QStringLiteral("segments[0].model") << 0;
        QTest::newRow("end before start") << QByteArray(
            R"({"skytrace":1,"truth":"a","estimates":"b","segments":[{"name":"A","start_s":5,"end_s":1}]})")
                                          << QStringLiteral("before start_s") << 0;
        QTest::newRow("overlap") << QByteArray(
            R"({"skytrace":1,"truth":"a","estimates":"b","segments":[{"name":"A","start_s":0,"end_s":10},{"name":"B","start_s":5,"end_s":20}]})")
                                 << QStringLiteral("overlaps") << 0;
        QTest::newRow("negative q") << QByteArray(
            R"({"skytrace":1,"truth":"a","estimates":"b","segments":[{"name":"A","start_s":0,"end_s":10,"q":{"x":-1,"y":1}}]})")
                                    << QStringLiteral("q values must be positive") << 0;
        QTest::newRow("zero r") << QByteArray(
            R"({"skytrace":1,"truth":"a","estimates":"b","segments":[{"name":"A","start_s":0,"end_s":10,"r":{"x":0,"y":1}}]})")
                                << QStringLiteral("r values must be positive") << 0;
        QTest::newRow("bad sigma") << QByteArray(
            R"({"skytrace":1,"truth":"a","estimates":"b","filter":{"init":{"sigma_v":0}}})")
                                   << QStringLiteral("sigma_v") << 0;
        QTest::newRow("bad p_stay") << QByteArray(
            R"({"skytrace":1,"truth":"a","estimates":"b","filter":{"imm":{"enabled":true,"p_stay":1.0}}})")
                                    << QStringLiteral("filter.imm.p_stay") << 0;
        QTest::newRow("bad threshold")
            << QByteArray(R"({"skytrace":1,"truth":"a","estimates":"b","cleaning":{"max_error_m":-3}})")
            << QStringLiteral("max_error_m") << 0;
    }
    // Values that were silently accepted (or cast to int with undefined behaviour): each is refused
    // with a message naming its key path.
    void absurdValues_data()
    {
        QTest::addColumn<QString>("json"); // inserted after "estimates"
        QTest::addColumn<QString>("expected");
        QTest::newRow("version 1e10") << R"("skytrace": 1e10)"
                                      << "version 10000000000 is newer";
        QTest::newRow("offset_s 9e9") << R"("alignment": {"offset_s": 9e9})"
                                      << "\"alignment.offset_s\"";
        QTest::newRow("offset_s -1e300") << R"("alignment": {"offset_s": -1e300})"
                                         << "\"alignment.offset_s\"";
        QTest::newRow("tolerance_s 1e300") << R"("alignment": {"tolerance_s": 1e300})"
                                           << "\"alignment.tolerance_s\"";
        QTest::newRow("tolerance_s negative") << R"("alignment": {"tolerance_s": -1})"
                                              << "\"alignment.tolerance_s\"";
        QTest::newRow("max_gap_s 1e11") << R"("alignment": {"max_gap_s": 1e11})"
                                        << "\"alignment.max_gap_s\"";
        QTest::newRow("max_gap_s 0") << R"("alignment": {"max_gap_s": 0})"
                                     << "\"alignment.max_gap_s\"";
        QTest::newRow("sigma_v 1e308") << R"("filter": {"init": {"sigma_v": 1e308}})"
                                       << "\"filter.init.sigma_v\"";
        QTest::newRow("sigma_a 0") << R"("filter": {"init": {"sigma_a": 0}})"
                                   << "\"filter.init.sigma_a\"";
        QTest::newRow("sigma_a -2") << R"("filter": {"init": {"sigma_a": -2}})"
                                    << "\"filter.init.sigma_a\"";
        QTest::newRow("sigma_omega 1e308") << R"("filter": {"init": {"sigma_omega": 1e308}})"
                                           << "\"filter.init.sigma_omega\"";
        QTest::newRow("q 1e308")
            << R"("segments": [{"name": "A", "start_s": 0, "end_s": 9, "q": {"x": 1e308, "y": 1}}])"
            << "segments[0] \"A\": q values must be positive numbers of at most";
        QTest::newRow("r 1e308")
            << R"("segments": [{"name": "A", "start_s": 0, "end_s": 9, "r": {"x": 1, "y": 1e308}}])"
            << "segments[0] \"A\": r values must be positive";
        QTest::newRow("max_consecutive 1e300") << R"("filter": {"gating": {"max_consecutive": 1e300}})"
                                               << "\"filter.gating.max_consecutive\" must be a whole number";
        QTest::newRow("max_consecutive 2.5") << R"("filter": {"gating": {"max_consecutive": 2.5}})"
                                             << "\"filter.gating.max_consecutive\"";
        QTest::newRow("zone 1e20") << R"("frame": {"type": "utm", "zone": 1e20})"
                                   << "\"frame.zone\"";
        QTest::newRow("zone -3") << R"("frame": {"type": "utm", "zone": -3})"
                                 << "\"frame.zone\"";
        QTest::newRow("origin lat 1e300") << R"("frame": {"origin": {"lat": 1e300, "lon": 0}})"
                                          << "\"frame.origin\"";
        QTest::newRow("NUL in a path") << R"("sensors": {"path": "s\u0000.csv"})"
                                       << "\"sensors.path\" contains a NUL character";
        QTest::newRow("NUL in the basemap path") << R"("basemap": {"path": "m\u0000.tif"})"
                                                 << "\"basemap.path\" contains a NUL character";
        QTest::newRow("unknown time zone")
            << R"("sensors": {"path": "s.csv", "timezone": "Mars/Olympus\nMons"})"
            << "\"sensors.timezone\": unknown time zone \"Mars/Olympus\\nMons\"";
        QTest::newRow("unknown time format") << R"("sensors": {"path": "s.csv", "time_format": "julian"})"
                                             << "\"sensors.time_format\" must be one of";
        QTest::newRow("hms without a date") << R"("sensors": {"path": "s.csv", "time_format": "hms"})"
                                            << "\"sensors.date\" is needed";
        QTest::newRow("sensor alt 1e308") << R"("sensors": [{"name": "A", "lat": 1, "lon": 2, "alt": 1e308}])"
                                          << "\"sensors[0].alt\"";
    }
    void absurdValues()
    {
        QFETCH(QString, json);
        QFETCH(QString, expected);
        QString text = QStringLiteral(R"({"skytrace": 1, "truth": "a", "estimates": "b", %1})").arg(json);
        if (json.startsWith(QLatin1String("\"skytrace\"")))
            text = QStringLiteral(R"({%1, "truth": "a", "estimates": "b"})").arg(json);
        auto p = parseProject(text.toUtf8(), QStringLiteral("x.skytrace.json"));
        QVERIFY2(!p, qPrintable(text));
        QVERIFY2(p.error().message.contains(expected), qPrintable(p.error().toString()));
        QCOMPARE(p.error().file, QStringLiteral("x.skytrace.json"));
    }

    // Issue #29: values that were accepted and then made the filter NaN or the run absurd; each is
    // refused with one message naming the file, the key and the range.
    void valuesOutsideTheirRange_data()
    {
        QTest::addColumn<QString>("json"); // inserted after "estimates"
        QTest::addColumn<QString>("expected");
        const QString segment
            = QStringLiteral(R"("segments": [{"name": "A", "start_s": 0, "end_s": 9, %1}])");
        QTest::newRow("Singer tau 1e-300")
            << segment.arg(QStringLiteral(R"("model": "Singer", "q": {"x": 1, "y": 1, "tau": 1e-300})"))
            << "segments[0] \"A\": q.tau must be from 0.001 to 1e+06, got 1e-300";
        QTest::newRow("Singer tau 2e6")
            << segment.arg(QStringLiteral(R"("model": "Singer", "q": {"x": 1, "y": 1, "tau": 2e6})"))
            << "segments[0] \"A\": q.tau must be from 0.001 to 1e+06, got 2e+06";
        QTest::newRow("q.x 1e-300") << segment.arg(QStringLiteral(R"("q": {"x": 1e-300, "y": 1})"))
                                    << "segments[0] \"A\": q.x must be from 1e-12 to 1e+12, got 1e-300";
        QTest::newRow("CT q.omega 1e-20")
            << segment.arg(QStringLiteral(R"("model": "CT", "q": {"x": 1, "y": 1, "omega": 1e-20})"))
            << "segments[0] \"A\": q.omega must be from 1e-12 to 1e+12, got 1e-20";
        QTest::newRow("r.y 1e-300") << segment.arg(QStringLiteral(R"("r": {"x": 1, "y": 1e-300})"))
                                    << "segments[0] \"A\": r.y must be from 1e-08 to 1e+12, got 1e-300";
        QTest::newRow("max_error_m 1e300") << R"("cleaning": {"max_error_m": 1e300})"
                                           << "\"cleaning.max_error_m\" must be a positive number of metres "
                                              "of at most 1e+07, got 1e+300";
        QTest::newRow("gating probability 5, gating off")
            << R"("filter": {"gating": {"enabled": false, "probability": 5}})"
            << "\"filter.gating.probability\" must lie strictly between 0 and 1, got 5";
        QTest::newRow("gating probability 0")
            << R"("filter": {"gating": {"probability": 0}})"
            << "\"filter.gating.probability\" must lie strictly between 0 and 1, got 0";
        QTest::newRow("sigma_v 1e-300") << R"("filter": {"init": {"sigma_v": 1e-300}})"
                                        << "\"filter.init.sigma_v\" must be a positive number from 1e-06 to "
                                           "1e+06, got 1e-300";
        QTest::newRow("two roles, one column (estimates)")
            << R"("estimates": {"path": "b", "columns": {"lat": "lat", "lon": "lat"}})"
            << "\"estimates.columns\": column \"lat\" is given for both lat and lon";
        QTest::newRow("two roles, one column (truth)")
            << R"("truth": {"path": "a", "columns": {"time": "t", "alt": "h", "sigma": "t"}})"
            << "\"truth.columns\": column \"t\" is given for both sigma and time";
        QTest::newRow("one role twice") << R"("truth": {"path": "a", "columns": {"lat": "x", "LAT": "y"}})"
                                        << "\"truth.columns\": role lat is given twice";
        // Columns by position (a file without a header, issue #26).
        QTest::newRow("one index, two roles") << R"("truth": {"path": "a", "columns": {"lat": 2, "lon": 2}})"
                                              << "\"truth.columns\": column 2 is given for both lat and lon";
        QTest::newRow("one role by name and by index")
            << R"("truth": {"path": "a", "columns": {"lat": 2, "LAT": "y"}})"
            << "\"truth.columns\": role lat is given twice";
        QTest::newRow("negative index") << R"("truth": {"path": "a", "columns": {"lat": -1}})"
                                        << "\"truth.columns.lat\" must be a column name or a column index "
                                           "from 0 (the first column) to 1000000";
        QTest::newRow("fractional index") << R"("truth": {"path": "a", "columns": {"lon": 1.5}})"
                                          << "\"truth.columns.lon\" must be a column name or a column index";
        QTest::newRow("index 1e300") << R"("truth": {"path": "a", "columns": {"lon": 1e300}})"
                                     << "\"truth.columns.lon\" must be a column name or a column index";
        QTest::newRow("index true") << R"("truth": {"path": "a", "columns": {"time": true}})"
                                    << "\"truth.columns.time\" must be a column name or a column index";
        QTest::newRow("header not a flag") << R"("truth": {"path": "a", "header": "no"})"
                                           << "\"truth.header\"";
    }
    void valuesOutsideTheirRange()
    {
        QFETCH(QString, json);
        QFETCH(QString, expected);
        QString text = QStringLiteral(R"({"skytrace": 1, "truth": "a", "estimates": "b", %1})").arg(json);
        // A replaced input: the key once.
        for (const char *input : { "truth", "estimates" })
            if (json.startsWith(QStringLiteral("\"%1\"").arg(QLatin1String(input))))
                text = QStringLiteral(R"({"skytrace": 1, %1, "%2": "x"})")
                           .arg(json,
                               QLatin1String(input) == QLatin1String("truth") ? QStringLiteral("estimates")
                                                                              : QStringLiteral("truth"));
        auto p = parseProject(text.toUtf8(), QStringLiteral("x.skytrace.json"));
        QVERIFY2(!p, qPrintable(text));
        QVERIFY2(p.error().message.contains(expected), qPrintable(p.error().toString()));
        QCOMPARE(p.error().file, QStringLiteral("x.skytrace.json"));
        QVERIFY(!p.error().toString().contains(QLatin1Char('\n')));
    }

    // The ends of the ranges themselves are accepted, and saved back as they were.
    void smallestAndLargestInRangeAccepted()
    {
        auto p = parseProject(
            R"({"skytrace": 1, "truth": {"path": "a", "columns": {"lat": "y", "lon": "x", "time": ""}},
                "estimates": {"path": "b", "columns": {"lat": "lat"}}, "cleaning": {"max_error_m": 1e7},
                "filter": {"gating": {"probability": 0.999999}},
                "segments": [{"name": "A", "start_s": 0, "end_s": 9, "model": "Singer",
                              "q": {"x": 1e-12, "y": 1e12, "tau": 0.001}, "r": {"x": 1e-8, "y": 1e12}},
                             {"name": "B", "start_s": 10, "end_s": 19, "model": "Singer",
                              "q": {"x": 1, "y": 1, "tau": 1e6}},
                             {"name": "C", "start_s": 20, "end_s": 29, "model": "CT",
                              "q": {"x": 1, "y": 1, "omega": 1e-12}}]})",
            QStringLiteral("x.skytrace.json"));
        QVERIFY2(p, qPrintable(p ? QString() : p.error().toString()));
        QCOMPARE(p->segments.at(0).q->third, 1e-3);
        QCOMPARE(p->segments.at(0).r->rx, 1e-8);
        QCOMPARE(p->segments.at(1).q->third, 1e6);
        QCOMPARE(p->maxErrorM, 1e7);
        const Expected<Project> again = parseProject(
            serializeProject(*p, QStringLiteral("x.skytrace.json")), QStringLiteral("x.skytrace.json"));
        QVERIFY(again);
        QCOMPARE(again->segments, p->segments);
    }

    void largestAcceptedValues()
    {
        auto p = parseProject(
            R"({"skytrace": 1, "truth": "a", "estimates": "b",
                "alignment": {"offset_s": -1e9, "tolerance_s": 1e9, "max_gap_s": 1e9},
                "filter": {"init": {"sigma_v": 1e6, "sigma_a": 1e6, "sigma_omega": 1e6},
                           "gating": {"max_consecutive": 1000000}},
                "frame": {"type": "utm", "zone": 60}})",
            QStringLiteral("x.skytrace.json"));
        QVERIFY2(p, qPrintable(p ? QString() : p.error().toString()));
        QCOMPARE(p->alignment.offsetS, -1e9);
        QCOMPARE(p->filter.gating.maxConsecutive, 1000000);
        QCOMPARE(p->frame.spec.utmZone, 60);
    }

    void errors()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, expected);
        QFETCH(int, line);
        auto p = parseProject(json, QStringLiteral("x.skytrace.json"));
        QVERIFY(!p);
        QVERIFY2(p.error().message.contains(expected), qPrintable(p.error().toString()));
        QCOMPARE(p.error().file, QStringLiteral("x.skytrace.json"));
        QCOMPARE(int(p.error().line), line);
    }

    // A FIFO as the project blocked forever; /dev/zero (size() 0) was read without end.
    void specialFilesAreRefused()
    {
        QTemporaryDir dir;
        const QString fifo = dir.filePath(QStringLiteral("p.skytrace.json"));
        QVERIFY(test::makeFifo(fifo));
        Expected<Project> p = makeError(QStringLiteral("not run"));
        QVERIFY2(
            test::finishesWithin([&] { p = loadProject(fifo); }, 10, fifo), "loadProject blocked on a FIFO");
        QVERIFY(!p);
        QCOMPARE(p.error().toString(),
            fifo + QStringLiteral(": is not a regular file (a device, pipe or socket)"));
        const auto zero = loadProject(QStringLiteral("/dev/zero"));
        QVERIFY(!zero);
        QVERIFY(zero.error().toString().startsWith(QStringLiteral("/dev/zero: is not a regular file")));
    }

    void missingFile()
    {
        auto p = loadProject(QStringLiteral("/nonexistent/p.skytrace.json"));
        QVERIFY(!p);
        QVERIFY(p.error().toString().startsWith(QStringLiteral("/nonexistent/p.skytrace.json: ")));
    }

    // "tuning": absent = none; read, written back, its unknown keys kept.
    void tuningRoundTrip()
    {
        auto none = parseProject(R"({"skytrace": 1, "truth": "a.csv"})", QStringLiteral("x.skytrace.json"));
        QVERIFY(none && !none->tuning);
        QVERIFY(!serializeProject(*none, QStringLiteral("x.skytrace.json")).contains("tuning"));
        auto p = parseProject(
            R"({"skytrace": 1, "truth": "a.csv", "tuning": {"objective": "likelihood", "r": true, "range_decades": 2, "note": "kept"}})",
            QStringLiteral("x.skytrace.json"));
        QVERIFY2(p, qPrintable(p ? QString() : p.error().toString()));
        QVERIFY(p->tuning);
        QCOMPARE(p->tuning->objective, TuningObjective::InnovationLikelihood);
        QVERIFY(p->tuning->tuneR);
        QCOMPARE(p->tuning->rangeDecades, 2.0);
        auto again = parseProject(
            serializeProject(*p, QStringLiteral("x.skytrace.json")), QStringLiteral("x.skytrace.json"));
        QVERIFY(again && again->tuning);
        QVERIFY(*again->tuning == *p->tuning);
        QCOMPARE(again->tuningExtra.value(QStringLiteral("note")).toString(), QStringLiteral("kept"));
    }

    void inlineSensors()
    {
        auto p = parseProject(
            R"({"skytrace":1,"truth":"a","estimates":"b","sensors":[{"name":"N1","lat":35.77,"lon":-78.66},{"name":"N2","lat":35.771,"lon":-78.659,"alt":90}]})",
            QStringLiteral("/tmp/x.json"));
        QVERIFY(p);
        QVERIFY(p->sensorsInline);
        QCOMPARE(int(p->inlineSensors.size()), 2);
        QCOMPARE(p->inlineSensors[1].alt, 90.0);
    }
};

QTEST_GUILESS_MAIN(TestProject)
#include "tst_project.moc"
