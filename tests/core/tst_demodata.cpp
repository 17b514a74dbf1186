// The committed demo (resources/demo/): regenerating it gives the same bytes, and its statistics —
// computed here from the files alone (own CSV reading, the ENU frame, truth interpolated at the
// estimate times) — are those DESIGN §11 asks for.

#include "geo/localframe.h"
#include "sim/demoscenario.h"
#include "sim/experimentsimulator.h"
#include "sim/simulationwriter.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace skytrace;

namespace {

QString demoDir() { return QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo"); }

struct Row
{
    double t = 0.0; // seconds since the epoch
    double lat = 0.0;
    double lon = 0.0;
};

std::vector<Row> readRows(const QString &name, QStringList *header = nullptr)
{
    QFile file(QDir(demoDir()).filePath(name));
    if (!file.open(QIODevice::ReadOnly))
        return {};
    std::vector<Row> rows;
    const QList<QByteArray> lines = file.readAll().split('\n');
    if (header)
        *header = QString::fromLatin1(lines.first()).split(QLatin1Char(','));
    for (qsizetype i = 1; i < lines.size(); ++i) {
        if (lines[i].isEmpty())
            continue;
        const QList<QByteArray> cells = lines[i].split(',');
        const QDateTime time = QDateTime::fromString(QString::fromLatin1(cells[0]), Qt::ISODateWithMs);
        rows.push_back(
            { double(time.toMSecsSinceEpoch()) / 1000.0, cells[1].toDouble(), cells[2].toDouble() });
    }
    return rows;
}

double percentile(std::vector<double> v, double p)
{
    std::sort(v.begin(), v.end());
    const double pos = p * double(v.size() - 1);
    const size_t lo = size_t(pos);
    const size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (pos - double(lo)) * (v[hi] - v[lo]);
}

} // namespace

class TestDemoData : public QObject
{
    Q_OBJECT
private slots:
    void regeneratesByteForByte()
    {
        const auto result = sim::ExperimentSimulator::run(sim::demoScenario());
        QVERIFY2(result.hasValue(), qPrintable(result ? QString() : result.error().toString()));
        QTemporaryDir dir;
        QVERIFY(sim::SimulationWriter::writeAll(*result, dir.path()).hasValue());
        for (const char *name : { "truth.csv", "estimates.csv", "sensors.csv", "demo.skytrace.json" }) {
            QFile fresh(QDir(dir.path()).filePath(QLatin1String(name)));
            QFile committed(QDir(demoDir()).filePath(QLatin1String(name)));
            QVERIFY(fresh.open(QIODevice::ReadOnly));
            QVERIFY2(committed.open(QIODevice::ReadOnly), name);
            QVERIFY2(fresh.readAll() == committed.readAll(),
                qPrintable(QStringLiteral("%1 differs from the committed demo: regenerate it "
                                          "(resources/demo/README.md)")
                               .arg(QLatin1String(name))));
        }
    }

    void projectFile()
    {
        QFile file(QDir(demoDir()).filePath(QStringLiteral("demo.skytrace.json")));
        QVERIFY(file.open(QIODevice::ReadOnly));
        QJsonParseError error;
        const QJsonObject root = QJsonDocument::fromJson(file.readAll(), &error).object();
        QCOMPARE(error.error, QJsonParseError::NoError);
        QCOMPARE(root.value(QStringLiteral("skytrace")).toInt(), 1);
        for (const char *input : { "truth", "estimates", "sensors" }) {
            const QString path
                = root.value(QLatin1String(input)).toObject().value(QStringLiteral("path")).toString();
            QVERIFY2(QFile::exists(QDir(demoDir()).filePath(path)), input);
        }
        QCOMPARE(root.value(QStringLiteral("frame")).toObject().value(QStringLiteral("type")).toString(),
            QStringLiteral("enu"));
        // Eleven analysis segments like the paper's, in order, with excluded stretches between some.
        const QStringList expectedModels { QStringLiteral("CT"), QStringLiteral("CT"), QStringLiteral("CV"),
            QStringLiteral("CA"), QStringLiteral("CA"), QStringLiteral("CV"), QStringLiteral("CA"),
            QStringLiteral("CV"), QStringLiteral("CV"), QStringLiteral("CV"), QStringLiteral("CV") };
        QStringList models;
        int excluded = 0;
        double previousEnd = -1.0;
        for (const QJsonValue &v : root.value(QStringLiteral("segments")).toArray()) {
            const QJsonObject s = v.toObject();
            const double start = s.value(QStringLiteral("start_s")).toDouble();
            const double end = s.value(QStringLiteral("end_s")).toDouble();
            QVERIFY(start > previousEnd && end > start);
            QVERIFY(!s.contains(QStringLiteral("q")) && !s.contains(QStringLiteral("r")));
            previousEnd = end;
            const QString model = s.value(QStringLiteral("model")).toString();
            if (model == QLatin1String("excluded")) {
                ++excluded;
                continue;
            }
            QCOMPARE(
                s.value(QStringLiteral("name")).toString(), QStringLiteral("S%1").arg(models.size() + 1));
            models << model;
        }
        QCOMPARE(models, expectedModels);
        QVERIFY(excluded >= 3);
        const QJsonObject first = root.value(QStringLiteral("segments")).toArray().first().toObject();
        QCOMPARE(first.value(QStringLiteral("model")).toString(), QStringLiteral("excluded")); // take-off
    }

    void statistics()
    {
        QStringList header;
        const std::vector<Row> truth = readRows(QStringLiteral("truth.csv"), &header);
        const std::vector<Row> estimates = readRows(QStringLiteral("estimates.csv"));
        const std::vector<Row> sensors = [] {
            QFile file(QDir(demoDir()).filePath(QStringLiteral("sensors.csv")));
            std::vector<Row> out;
            if (!file.open(QIODevice::ReadOnly))
                return out;
            const QList<QByteArray> lines = file.readAll().split('\n');
            for (qsizetype i = 1; i < lines.size(); ++i) {
                const QList<QByteArray> cells = lines[i].split(',');
                if (cells.size() >= 3)
                    out.push_back({ 0.0, cells[1].toDouble(), cells[2].toDouble() });
            }
            return out;
        }();
        QCOMPARE(header,
            QStringList({ QStringLiteral("time"), QStringLiteral("lat"), QStringLiteral("lon"),
                QStringLiteral("alt") }));
        QCOMPARE(int(sensors.size()), 4);
        QVERIFY(truth.size() > 2000 && truth.size() < 4000);

        double lat0 = 0.0;
        double lon0 = 0.0;
        for (const Row &s : sensors) {
            lat0 += s.lat / 4.0;
            lon0 += s.lon / 4.0;
        }
        auto frame = LocalFrame::create(FrameSpec {}, lat0, lon0);
        QVERIFY(frame.hasValue());
        for (size_t i = 0; i < sensors.size(); ++i)
            for (size_t k = 0; k < i; ++k)
                QVERIFY((frame->toLocal(sensors[i].lat, sensors[i].lon)
                            - frame->toLocal(sensors[k].lat, sensors[k].lon))
                            .norm()
                    >= 50.0);

        std::vector<Eigen::Vector2d> truthXy;
        for (const Row &r : truth)
            truthXy.push_back(frame->toLocal(r.lat, r.lon));

        // Flight duration.
        const double t0 = truth.front().t;
        const double duration = truth.back().t - t0;
        QVERIFY2(duration >= 240.0 && duration <= 360.0, qPrintable(QString::number(duration)));

        // Errors against the truth interpolated at each estimate time (bracketing samples ≤ 0.5 s apart).
        std::vector<double> raw;
        for (const Row &e : estimates) {
            const auto it = std::lower_bound(
                truth.begin(), truth.end(), e.t, [](const Row &r, double t) { return r.t < t; });
            if (it == truth.end())
                continue;
            const size_t hi = size_t(it - truth.begin());
            Eigen::Vector2d at;
            if (it->t == e.t) {
                at = truthXy[hi];
            } else {
                if (hi == 0 || truth[hi].t - truth[hi - 1].t > 0.5)
                    continue;
                const double f = (e.t - truth[hi - 1].t) / (truth[hi].t - truth[hi - 1].t);
                at = (1.0 - f) * truthXy[hi - 1] + f * truthXy[hi];
            }
            raw.push_back((frame->toLocal(e.lat, e.lon) - at).norm());
        }
        QVERIFY2(raw.size() > 0.9 * estimates.size(), "most estimates pair with the truth");
        std::vector<double> clean;
        std::copy_if(raw.begin(), raw.end(), std::back_inserter(clean), [](double d) { return d <= 60.0; });
        double mean = 0.0;
        for (double d : clean)
            mean += d / double(clean.size());
        const double p90 = percentile(clean, 0.9);
        const double rawMax = *std::max_element(raw.begin(), raw.end());
        const double glitchShare = 1.0 - double(clean.size()) / double(raw.size());
        const QString summary = QStringLiteral("K %1, glitch share %2, clean mean %3, p90 %4, raw max %5")
                                    .arg(raw.size())
                                    .arg(glitchShare)
                                    .arg(mean)
                                    .arg(p90)
                                    .arg(rawMax);
        qInfo().noquote() << summary;
        QVERIFY2(mean >= 5.0 && mean <= 11.0, qPrintable(summary));
        QVERIFY2(p90 >= 10.0 && p90 <= 18.0, qPrintable(summary));
        QVERIFY2(glitchShare >= 0.07 && glitchShare <= 0.13, qPrintable(summary));
        QVERIFY2(rawMax >= 150.0 && rawMax <= 260.0, qPrintable(summary));

        // Speeds during the CV segments: 1 s differences of the truth.
        QFile project(QDir(demoDir()).filePath(QStringLiteral("demo.skytrace.json")));
        QVERIFY(project.open(QIODevice::ReadOnly));
        const QJsonArray segments
            = QJsonDocument::fromJson(project.readAll()).object().value(QStringLiteral("segments")).toArray();
        int checked = 0;
        for (const QJsonValue &v : segments) {
            const QJsonObject s = v.toObject();
            if (s.value(QStringLiteral("model")).toString() != QLatin1String("CV"))
                continue;
            const double start = s.value(QStringLiteral("start_s")).toDouble();
            const double end = s.value(QStringLiteral("end_s")).toDouble();
            for (size_t i = 0; i < truth.size(); ++i) {
                const double ti = truth[i].t - t0;
                if (ti < start || ti > end)
                    continue;
                for (size_t k = i + 1; k < truth.size() && truth[k].t - t0 <= end; ++k) {
                    if (truth[k].t - truth[i].t >= 1.0 - 1e-6) {
                        if (truth[k].t - truth[i].t <= 1.3) {
                            const double speed = (truthXy[k] - truthXy[i]).norm() / (truth[k].t - truth[i].t);
                            QVERIFY2(speed >= 10.0 && speed <= 20.0,
                                qPrintable(QStringLiteral("%1 at t=%2: %3 m/s")
                                               .arg(s.value(QStringLiteral("name")).toString())
                                               .arg(ti)
                                               .arg(speed)));
                            ++checked;
                        }
                        break;
                    }
                }
            }
        }
        QVERIFY(checked > 500);
    }
};

QTEST_GUILESS_MAIN(TestDemoData)
#include "tst_demodata.moc"
