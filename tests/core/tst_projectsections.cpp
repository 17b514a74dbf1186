// One round trip per section of the project file (core/project/projectsections.cpp): a value other
// than the default survives save → load, the values that are written only when they differ from the
// default are absent at the default, and an unknown key inside the section is kept.

#include "project/project.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <functional>
#include <type_traits>

using namespace skytrace;

namespace {

using Edit = std::function<void(Project &)>;
using Describe = std::function<QString(const Project &)>;

const QString kPath = QStringLiteral("/data/exp/p.skytrace.json");

QString text(double v) { return QString::number(v, 'g', 17); }
QString text(int v) { return QString::number(v); }
QString text(bool v) { return v ? QStringLiteral("true") : QStringLiteral("false"); }
QString text(const QString &v) { return v; }
template<typename E>
requires std::is_enum_v<E> QString text(E v) { return QString::number(int(v)); }

// The section's values as one line, to compare a project with its reloaded copy.
template<typename... T>
QString describe(const T &...values)
{
    return QStringList { text(values)... }.join(QLatin1Char('|'));
}

Project baseProject()
{
    Project p;
    p.truth.path = QStringLiteral("/data/exp/gps.csv");
    return p;
}

// A section's object in the saved file: its path is keys and array indexes ("segments", "0", "q").
QJsonValue find(const QJsonValue &root, const QStringList &path)
{
    QJsonValue v = root;
    for (const QString &step : path)
        v = v.isArray() ? v.toArray().at(step.toInt()) : v.toObject().value(step);
    return v;
}

QJsonValue withUnknownKey(const QJsonValue &v, const QStringList &path, qsizetype depth = 0)
{
    if (depth == path.size()) {
        QJsonObject o = v.toObject();
        o.insert(QStringLiteral("zz_unknown"), QJsonObject { { QStringLiteral("kept"), 7 } });
        return o;
    }
    const QString &step = path.at(depth);
    if (v.isArray()) {
        QJsonArray a = v.toArray();
        a.replace(step.toInt(), withUnknownKey(a.at(step.toInt()), path, depth + 1));
        return a;
    }
    QJsonObject o = v.toObject();
    o.insert(step, withUnknownKey(o.value(step), path, depth + 1));
    return o;
}

QJsonObject saved(const Project &p) { return QJsonDocument::fromJson(serializeProject(p, kPath)).object(); }

} // namespace

Q_DECLARE_METATYPE(Edit)
Q_DECLARE_METATYPE(Describe)

class TestProjectSections : public QObject
{
    Q_OBJECT
private slots:
    void sections_data()
    {
        QTest::addColumn<QStringList>("section"); // where it is in the file
        QTest::addColumn<Edit>("present"); // makes the section exist, at its defaults as far as it can
        QTest::addColumn<Edit>("edit"); // values other than the defaults
        QTest::addColumn<Describe>("values"); // what edit changed
        QTest::addColumn<QStringList>("notWrittenAtDefault");
        QTest::addColumn<bool>("keepsUnknownKeys");

        const Edit none = [](Project &) {};
        const auto input = [](InputSpec &in) {
            in.format = QStringLiteral("csv");
            in.timeFormat = QStringLiteral("hms");
            in.date = QDate(2024, 5, 1);
            in.timezone = QStringLiteral("Europe/Berlin");
            in.maxBadRows = 0.2;
            in.columns.insert(QStringLiteral("time"), QStringLiteral("ts"));
            // By position too (a file without a header): "columns": {"lat": 2, "lon": 1, …}.
            in.columnIndices.insert(QStringLiteral("lat"), 2);
            in.columnIndices.insert(QStringLiteral("lon"), 1);
            in.header = false;
        };
        const auto inputValues = [](const InputSpec &in) {
            return describe(in.path, in.format, in.timeFormat, in.date.toString(Qt::ISODate), in.timezone,
                in.maxBadRows, in.columns.value(QStringLiteral("time")),
                in.columnIndices.value(QStringLiteral("lat"), -1),
                in.columnIndices.value(QStringLiteral("lon"), -1), in.header.has_value(),
                in.header.value_or(true));
        };
        const QStringList inputDefaults { QStringLiteral("date"), QStringLiteral("max_bad_rows"),
            QStringLiteral("header") };

        QTest::addRow("top level") << QStringList {} << none << Edit([](Project &p) {
            p.estimates.path = QStringLiteral("/data/exp/rf.csv");
        }) << Describe([](const Project &p) { return describe(p.hasEstimates()); })
                                   << QStringList { QStringLiteral("estimates"), QStringLiteral("sensors"),
                                          QStringLiteral("basemap"), QStringLiteral("tuning"),
                                          QStringLiteral("segmentation"), QStringLiteral("export") }
                                   << true;
        QTest::addRow("truth") << QStringList { QStringLiteral("truth") } << none
                               << Edit([input](Project &p) {
                                      p.truth.path = QStringLiteral("/data/exp/sub/truth.csv");
                                      input(p.truth);
                                  })
                               << Describe([inputValues](const Project &p) { return inputValues(p.truth); })
                               << inputDefaults << true;
        QTest::addRow("estimates") << QStringList { QStringLiteral("estimates") } << Edit([](Project &p) {
            p.estimates.path = QStringLiteral("/data/exp/rf.csv");
        }) << Edit([input](Project &p) {
            p.estimates.path = QStringLiteral("/data/rf/rf.csv");
            input(p.estimates);
        }) << Describe([inputValues](const Project &p) { return inputValues(p.estimates); })
                                   << inputDefaults << true;
        QTest::addRow("sensors file") << QStringList { QStringLiteral("sensors") } << Edit([](Project &p) {
            p.sensorsFile.path = QStringLiteral("/data/exp/sensors.csv");
        }) << Edit([input](Project &p) {
            p.sensorsFile.path = QStringLiteral("/data/exp/s.csv");
            input(p.sensorsFile);
        }) << Describe([inputValues](const Project &p) { return inputValues(p.sensorsFile); })
                                      << inputDefaults << true;
        QTest::addRow("sensors inline") << QStringList { QStringLiteral("sensors"),
            QStringLiteral("0") } << Edit([](Project &p) {
            p.sensorsInline = true;
            p.inlineSensors.push_back(Sensor { QStringLiteral("A"), 35.7, -78.6, kNaN });
        }) << Edit([](Project &p) {
            p.sensorsInline = true;
            p.inlineSensors.push_back(Sensor { QStringLiteral("B"), -12.5, 100.25, 12.0 });
        }) << Describe([](const Project &p) {
            if (p.inlineSensors.empty())
                return QString();
            const Sensor &s = p.inlineSensors.at(0);
            return describe(p.sensorsInline, s.name, s.lat, s.lon, s.alt);
        }) << QStringList { QStringLiteral("alt") }
                                        << true;
        QTest::addRow("frame") << QStringList { QStringLiteral("frame") } << none << Edit([](Project &p) {
            p.frame.spec.kind = FrameSpec::Kind::Utm;
            p.frame.spec.utmZone = 17;
            p.frame.spec.utmNorth = false;
            p.frame.origin = FrameOrigin::Truth;
        }) << Describe([](const Project &p) {
            const FrameSettings &f = p.frame;
            return describe(f.spec.kind, f.spec.utmZone, f.spec.utmNorth, f.origin);
        }) << QStringList { QStringLiteral("zone"), QStringLiteral("hemisphere"), QStringLiteral("crs") }
                               << true;
        QTest::addRow("frame crs") << QStringList { QStringLiteral("frame") } << none << Edit([](Project &p) {
            p.frame.spec.kind = FrameSpec::Kind::Crs;
            p.frame.spec.crs = QStringLiteral("EPSG:32617");
        }) << Describe([](const Project &p) { return describe(p.frame.spec.kind, p.frame.spec.crs); })
                                   << QStringList {} << true;
        QTest::addRow("frame.origin")
            << QStringList { QStringLiteral("frame"), QStringLiteral("origin") }
            << Edit([](Project &p) { p.frame.origin = FrameOrigin::Explicit; }) << Edit([](Project &p) {
                   p.frame.origin = FrameOrigin::Explicit;
                   p.frame.originLat = 35.5;
                   p.frame.originLon = -78.25;
               })
            << Describe([](const Project &p) {
                   return describe(p.frame.origin, p.frame.originLat, p.frame.originLon);
               })
            << QStringList {} << true;
        QTest::addRow("alignment") << QStringList { QStringLiteral(
            "alignment") } << none << Edit([](Project &p) {
            p.alignment.mode = AlignmentMode::Nearest;
            p.alignment.toleranceS = 0.1;
            p.alignment.maxGapS = 0.7;
            p.alignment.offsetS = -1.5;
            p.alignment.searchS = 7.0;
        }) << Describe([](const Project &p) {
            const AlignmentSettings &a = p.alignment;
            return describe(a.mode, a.toleranceS, a.maxGapS, a.offsetS, a.searchS);
        }) << QStringList { QStringLiteral("search_s") }
                                   << true;
        QTest::addRow("alignment auto offset")
            << QStringList { QStringLiteral("alignment") } << none
            << Edit([](Project &p) { p.alignment.offsetAuto = true; }) << Describe([](const Project &p) {
                   return describe(p.alignment.offsetAuto, p.alignment.searchS);
               })
            << QStringList { QStringLiteral("search_s") } << true;
        QTest::addRow("cleaning") << QStringList { QStringLiteral("cleaning") } << none
                                  << Edit([](Project &p) { p.maxErrorM = 55.5; })
                                  << Describe([](const Project &p) { return describe(p.maxErrorM); })
                                  << QStringList {} << true;
        QTest::addRow("filter") << QStringList { QStringLiteral("filter") } << none << Edit([](Project &p) {
            p.filter.noise = NoiseConvention::Discrete;
            p.filter.smoother = true;
            p.filter.rDefault = MeasurementNoisePreset::PaperLiteral;
        }) << Describe([](const Project &p) {
            return describe(p.filter.noise, p.filter.smoother, p.filter.rDefault);
        }) << QStringList { QStringLiteral("adaptive_r") }
                                << true;
        QTest::addRow("filter.init") << QStringList { QStringLiteral("filter"), QStringLiteral("init") }
                                     << none << Edit([](Project &p) {
                                            p.filter.init = FilterInit { 8.0, 2.0, 0.2 };
                                        })
                                     << Describe([](const Project &p) {
                                            const FilterInit &i = p.filter.init;
                                            return describe(i.sigmaV, i.sigmaA, i.sigmaOmega);
                                        })
                                     << QStringList {} << true;
        QTest::addRow("filter.gating") << QStringList { QStringLiteral("filter"), QStringLiteral("gating") }
                                       << none << Edit([](Project &p) {
                                              p.filter.gating.enabled = true;
                                              p.filter.gating.probability = 0.95;
                                              p.filter.gating.maxConsecutive = 4;
                                          })
                                       << Describe([](const Project &p) {
                                              const GatingOptions &g = p.filter.gating;
                                              return describe(g.enabled, g.probability, g.maxConsecutive);
                                          })
                                       << QStringList {} << true;
        QTest::addRow("filter.adaptive_r")
            << QStringList { QStringLiteral("filter"), QStringLiteral("adaptive_r") } << Edit([](Project &p) {
                   p.filter.adaptiveR.enabled = true;
               }) // written only when not the default
            << Edit([](Project &p) {
                   p.filter.adaptiveR = AdaptiveR { true, 40, 1.25 };
               })
            << Describe([](const Project &p) {
                   const AdaptiveR &a = p.filter.adaptiveR;
                   return describe(a.enabled, a.window, a.floorM);
               })
            << QStringList {} << true;
        QTest::addRow("filter.imm") << QStringList { QStringLiteral("filter"), QStringLiteral("imm") } << none
                                    << Edit([](Project &p) {
                                           p.filter.imm = ImmOptions { true, 0.9 };
                                       })
                                    << Describe([](const Project &p) {
                                           return describe(p.filter.imm.enabled, p.filter.imm.pStay);
                                       })
                                    << QStringList {} << true;
        QTest::addRow("filter.bounds") << QStringList { QStringLiteral("filter"), QStringLiteral("bounds") }
                                       << none << Edit([](Project &p) {
                                              p.filter.divergence.maxSpeedMps = 55.0;
                                              p.filter.divergence.maxTurnRateRadps = 2.0;
                                          })
                                       << Describe([](const Project &p) {
                                              const DivergenceCriteria &d = p.filter.divergence;
                                              return describe(d.maxSpeedMps, d.maxTurnRateRadps);
                                          })
                                       << QStringList {} << true;
        QTest::addRow("filter.divergence") << QStringList {
            QStringLiteral("filter"), QStringLiteral("divergence")
        } << none << Edit([](Project &p) {
            p.filter.divergence.nisWindow = 12;
            p.filter.divergence.nisProbability = 0.99;
            p.filter.divergence.reinitialize = true;
        }) << Describe([](const Project &p) {
            const DivergenceCriteria &d = p.filter.divergence;
            return describe(d.nisWindow, d.nisProbability, d.reinitialize);
        }) << QStringList {} << true;

        const Edit oneSegment = [](Project &p) {
            Segment s;
            s.name = QStringLiteral("S1");
            s.endS = 10.0;
            p.segments.push_back(s);
        };
        const Edit ctSegment = [](Project &p) {
            Segment s;
            s.name = QStringLiteral("turn");
            s.startS = 2.5;
            s.endS = 40.5;
            s.model = MotionModel::CT;
            s.q = ProcessNoise { 0.5, 0.6, 0.02 };
            s.r = MeasurementNoise { 60.0, 61.0 };
            p.segments.push_back(s);
        };
        const Describe segmentValues = [](const Project &p) {
            if (p.segments.empty())
                return QString();
            const Segment &s = p.segments.at(0);
            return describe(s.name, s.startS, s.endS, segmentModelName(s.model), s.q.has_value(),
                s.q ? s.q->qx : 0.0, s.q ? s.q->qy : 0.0, s.q ? s.q->third : 0.0, s.r.has_value(),
                s.r ? s.r->rx : 0.0, s.r ? s.r->ry : 0.0);
        };
        QTest::addRow("segments[0]") << QStringList { QStringLiteral("segments"), QStringLiteral("0") }
                                     << oneSegment << ctSegment << segmentValues
                                     << QStringList { QStringLiteral("q"), QStringLiteral("r") } << true;
        QTest::addRow("segments[0].q")
            << QStringList { QStringLiteral("segments"), QStringLiteral("0"), QStringLiteral("q") }
            << ctSegment << ctSegment << segmentValues << QStringList {} << true;
        QTest::addRow("segments[0].r")
            << QStringList { QStringLiteral("segments"), QStringLiteral("0"), QStringLiteral("r") }
            << ctSegment << ctSegment << segmentValues << QStringList {} << true;

        const Describe segmentationValues = [](const Project &p) {
            const SegmentationSettings &s = p.segmentation;
            return describe(s.automatic, s.source, s.settings.penalty, s.settings.minDurationS,
                s.settings.maxGapS.value_or(-1.0), s.rf.minDurationS, s.rf.hysteresis, s.rf.smoothingS);
        };
        QTest::addRow("segmentation")
            << QStringList { QStringLiteral("segmentation") }
            << Edit([](Project &p) { p.segmentation.automatic = true; }) << Edit([](Project &p) {
                   p.segmentation.automatic = true;
                   p.segmentation.settings.penalty = 2.0;
                   p.segmentation.settings.minDurationS = 7.0;
                   p.segmentation.settings.maxGapS = 2.5;
               })
            << segmentationValues
            << QStringList { QStringLiteral("source"), QStringLiteral("hysteresis"),
                   QStringLiteral("smoothing_s"), QStringLiteral("max_gap_s") }
            << true;
        QTest::addRow("segmentation rf")
            << QStringList { QStringLiteral("segmentation") } << Edit([](Project &p) {
                   p.segmentation.automatic = true;
                   p.segmentation.source = SegmentationSource::Rf;
               })
            << Edit([](Project &p) {
                   p.segmentation.automatic = true;
                   p.segmentation.source = SegmentationSource::Rf;
                   p.segmentation.rf.minDurationS = 7.0;
                   p.segmentation.rf.hysteresis = 0.2;
                   p.segmentation.rf.smoothingS = 3.0;
               })
            << segmentationValues << QStringList { QStringLiteral("penalty") } << true;
        QTest::addRow("tuning") << QStringList { QStringLiteral("tuning") } << Edit([](Project &p) {
            p.tuning = TuningOptions {};
        }) << Edit([](Project &p) {
            p.tuning = TuningOptions {};
            p.tuning->objective = TuningObjective::InnovationLikelihood;
            p.tuning->tuneR = true;
            p.tuning->rangeDecades = 2.0;
        }) << Describe([](const Project &p) {
            return !p.tuning ? QString()
                             : describe(p.tuning->objective, p.tuning->tuneR, p.tuning->rangeDecades);
        }) << QStringList {} << true;
        QTest::addRow("basemap") << QStringList { QStringLiteral("basemap") } << Edit([](Project &p) {
            p.basemap = BasemapSpec { QStringLiteral("/data/exp/map.tif") };
        }) << Edit([](Project &p) {
            p.basemap = BasemapSpec { QStringLiteral("/data/maps/map.tif"), 0.5 };
        }) << Describe([](const Project &p) {
            return !p.basemap ? QString() : describe(p.basemap->path, p.basemap->opacity);
        }) << QStringList {} << true;
        QTest::addRow("export") << QStringList { QStringLiteral("export") } << Edit([](Project &p) {
            p.exportSettings = ExportSettings {};
        }) << Edit([](Project &p) {
            p.exportSettings = ExportSettings {};
            p.exportSettings->trackToleranceM = 0.0;
            p.exportSettings->segmentColours = QStringLiteral("paper");
        }) << Describe([](const Project &p) {
            return !p.exportSettings ? QString()
                                     : describe(p.exportSettings->trackToleranceM.value_or(-1),
                                         p.exportSettings->segmentColours.value_or(QStringLiteral("-")));
        }) << QStringList { QStringLiteral("track_tolerance_m"), QStringLiteral("segment_colours") }
                                << true;
    }

    // The edited values differ from the defaults, survive save → load, and a second save gives the
    // same bytes.
    void sections()
    {
        QFETCH(Edit, edit);
        QFETCH(Describe, values);
        Project p = baseProject();
        edit(p);
        QVERIFY(values(p) != values(baseProject()));
        const QByteArray json = serializeProject(p, kPath);
        const Expected<Project> back = parseProject(json, kPath);
        QVERIFY2(back, qPrintable(back ? QString() : back.error().toString()));
        QCOMPARE(values(*back), values(p));
        QCOMPARE(serializeProject(*back, kPath), json);
    }

    void defaultsAreNotWritten_data() { sections_data(); }
    void defaultsAreNotWritten()
    {
        QFETCH(QStringList, section);
        QFETCH(Edit, present);
        QFETCH(QStringList, notWrittenAtDefault);
        Project p = baseProject();
        present(p);
        const QJsonValue object = find(saved(p), section);
        QVERIFY(object.isObject());
        for (const QString &key : notWrittenAtDefault)
            QVERIFY2(!object.toObject().contains(key), qPrintable(key));
    }

    void unknownKeysAreKept_data() { sections_data(); }
    void unknownKeysAreKept()
    {
        QFETCH(QStringList, section);
        QFETCH(Edit, edit);
        QFETCH(bool, keepsUnknownKeys);
        Project p = baseProject();
        edit(p);
        const QJsonValue file = withUnknownKey(saved(p), section);
        const Expected<Project> back = parseProject(QJsonDocument(file.toObject()).toJson(), kPath);
        QVERIFY2(back, qPrintable(back ? QString() : back.error().toString()));
        const QJsonValue kept = find(saved(*back), section).toObject().value(QStringLiteral("zz_unknown"));
        if (!keepsUnknownKeys) // the struct has no `extra` member (yet): not a promise, a known gap
            QEXPECT_FAIL("", "this section's unknown keys are dropped on load", Continue);
        QCOMPARE(kept.toObject().value(QStringLiteral("kept")).toInt(), 7);
    }

    // The key tables name every key a section writes: a project at its defaults writes exactly the
    // keys it wrote before the tables (the file format of version 1 at its defaults).
    void defaultProjectKeys()
    {
        const QJsonObject root = saved(baseProject());
        QCOMPARE(root.keys(),
            QStringList({ QStringLiteral("alignment"), QStringLiteral("cleaning"), QStringLiteral("filter"),
                QStringLiteral("frame"), QStringLiteral("segments"), QStringLiteral("skytrace"),
                QStringLiteral("truth") }));
        QCOMPARE(root.value(QStringLiteral("filter")).toObject().keys(),
            QStringList({ QStringLiteral("bounds"), QStringLiteral("divergence"), QStringLiteral("gating"),
                QStringLiteral("imm"), QStringLiteral("init"), QStringLiteral("noise"),
                QStringLiteral("r_default"), QStringLiteral("smoother") }));
        QCOMPARE(root.value(QStringLiteral("truth")).toObject().keys(),
            QStringList({ QStringLiteral("columns"), QStringLiteral("format"), QStringLiteral("path"),
                QStringLiteral("time_format"), QStringLiteral("timezone") }));
        QCOMPARE(root.value(QStringLiteral("alignment")).toObject().keys(),
            QStringList({ QStringLiteral("max_gap_s"), QStringLiteral("mode"), QStringLiteral("offset_s"),
                QStringLiteral("tolerance_s") }));
        QCOMPARE(root.value(QStringLiteral("frame")).toObject().keys(),
            QStringList({ QStringLiteral("origin"), QStringLiteral("type") }));
    }
};

QTEST_GUILESS_MAIN(TestProjectSections)
#include "tst_projectsections.moc"
