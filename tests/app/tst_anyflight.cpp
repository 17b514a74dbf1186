// Starting from any flight: a truth-only experiment (import dialog, project file, headless run),
// simulated RF estimates (skytrace-sim --truth, and the GUI's "Simulate RF estimates…" as one undo
// step), the import dialog's data-quality checks, and failed loads (the progress dialog is gone
// before the message box; a failed import brings the dialog back with its paths).

#include "dialogs/importdialog.h"
#include "dialogs/simulaterfdialog.h"
#include "document/autosaver.h"
#include "document/document.h"
#include "document/splitsegmentcommand.h"
#include "guiapp.h"
#include "mainwindow.h"
#include "panels/inspectorpanel.h"
#include "sim/truthrfsimulation.h"
#include "util/folders.h"
#include "views/cdfview.h"
#include "views/pointtooltip.h"

#include "testfiles.h"
#include "workbenchhelpers.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QMimeData>
#include <QProcess>
#include <QProgressDialog>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTimer>
#include <QUndoStack>
#include <QUrl>
#include <QtTest>

#include <cmath>
#include <memory>

using namespace skytrace;
using skytrace::test::writeTestFile;

namespace {

QString demoDir() { return QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/"); }
QString flightCsv() { return QStringLiteral(SKYTRACE_TEST_DATA_DIR "/flights/dji-air2s-airdata.csv"); }

struct Run
{
    int exitCode = -1;
    QString out;
    QString err;
};

Run runProgram(const QString &program, const QStringList &args)
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    p.setProcessEnvironment(env);
    p.start(program, args);
    if (!p.waitForFinished(240000))
        return {};
    return { p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2,
        QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError()) };
}

QJsonObject readJson(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

void dropFiles(QWidget *window, const QStringList &paths)
{
    QMimeData mime;
    QList<QUrl> urls;
    for (const QString &p : paths)
        urls << QUrl::fromLocalFile(p);
    mime.setUrls(urls);
    QDragEnterEvent enter(QPoint(20, 20), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(window, &enter);
    QDropEvent drop(QPointF(20, 20), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(window, &drop);
}

// Truth at 10 Hz for [0, 10] s and [100, 110] s (a long outage between), straight east.
QByteArray truthWithOutage()
{
    QByteArray csv = "time,lat,lon\n";
    for (int i = 0; i <= 1100; ++i) {
        if (i > 100 && i < 1000)
            continue;
        csv += QStringLiteral("%1,35.77,%2\n")
                   .arg(1715695200.0 + i * 0.1, 0, 'f', 1)
                   .arg(-78.66 + i * 1e-5, 0, 'f', 6)
                   .toUtf8();
    }
    return csv;
}

} // namespace

class TestAnyFlight : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QVERIFY2(skytrace::test::setUpMainWindowTests(), "the demo experiment is missing");
    }

    void truthOnlyImportOpensAndSegments()
    {
        ImportDialog dialog;
        dialog.setFile(InputRole::Truth, flightCsv());
        QVERIFY2(dialog.isAcceptable(), qPrintable(dialog.blockers()));
        // The preview resolved the AirData clock: the start and the time base are shown.
        QVERIFY2(dialog.quality(InputRole::Truth).contains(QStringLiteral("start 2021-09-06")),
            qPrintable(dialog.quality(InputRole::Truth)));
        QVERIFY2(dialog.quality(InputRole::Truth).contains(QStringLiteral("without GPS fix dropped")),
            qPrintable(dialog.quality(InputRole::Truth)));
        const Project project = dialog.project();
        QVERIFY(!project.hasEstimates());
        QVERIFY(project.sensorsFile.path.isEmpty());

        MainWindow window;
        Document *document = window.document();
        document->setSyncBudgetMs(1e9);
        QVERIFY(document->load(project, true));
        const auto &data = *document->preparedData();
        QVERIFY(data.truthCount() > 1000);
        QCOMPARE(document->run()->result.paired, 0);
        QVERIFY(!window.cdfView()->emptyText().isEmpty());

        // Segmentation works on the truth alone: one segment, split, kinematics from the truth.
        Segment whole;
        whole.name = QStringLiteral("S1");
        whole.endS = data.truthT.back();
        document->insertSegment(0, whole);
        document->undoStack()->push(new SplitSegmentCommand(document, 0, data.truthT.back() / 2));
        QVERIFY(document->waitForRerun());
        QCOMPARE(int(document->run()->result.segments.size()), 2);
        for (const SegmentResult &s : document->run()->result.segments)
            QVERIFY(s.meanSpeed >= 0.0 && std::isfinite(s.meanSpeed));
        QVERIFY(document->run()->result.segments.front().meanSpeed > 0.0
            || document->run()->result.segments.back().meanSpeed > 0.0);

        // Saved without "estimates", and read back as truth only.
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("flight.skytrace.json"));
        QVERIFY(document->saveAs(path));
        QVERIFY(!readJson(path).contains(QStringLiteral("estimates")));
        Document again;
        QVERIFY(again.open(path));
        QCOMPARE(again.run()->result.paired, 0);
        QCOMPARE(int(again.project().segments.size()), 2);
    }

    void truthOnlyHeadlessRun()
    {
        QTemporaryDir dir;
        const QJsonObject json { { QStringLiteral("skytrace"), 1 },
            { QStringLiteral("truth"), QJsonObject { { QStringLiteral("path"), flightCsv() } } },
            { QStringLiteral("segments"),
                QJsonArray { QJsonObject { { QStringLiteral("name"), QStringLiteral("S1") },
                    { QStringLiteral("start_s"), 0 }, { QStringLiteral("end_s"), 300 },
                    { QStringLiteral("model"), QStringLiteral("CV") } } } } };
        const QString project
            = writeTestFile(dir, QStringLiteral("truth-only.skytrace.json"), QJsonDocument(json).toJson());
        const QString out = dir.filePath(QStringLiteral("report"));
        const Run run = runProgram(QStringLiteral(SKYTRACE_BINARY_DIR "/app/skytrace"),
            { QStringLiteral("--headless"), QStringLiteral("--project"), project, QStringLiteral("--out"),
                out });
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        const QJsonObject report = readJson(out + QStringLiteral("/report.json"));
        QVERIFY(!report.isEmpty());
        const QJsonObject counts = report.value(QStringLiteral("counts")).toObject();
        QCOMPARE(counts.value(QStringLiteral("estimates")).toInt(-1), 0);
        QCOMPARE(counts.value(QStringLiteral("paired")).toInt(-1), 0);
        QVERIFY(counts.value(QStringLiteral("truth_samples")).toInt() > 1000);
        QVERIFY(QFileInfo::exists(out + QStringLiteral("/trajectory.png")));
        QVERIFY(QFileInfo::exists(out + QStringLiteral("/speed.png")));
        QVERIFY(!QFileInfo::exists(out + QStringLiteral("/cdf.png")));
    }

    void skytraceSimTruthRoundTrip()
    {
        QTemporaryDir dir;
        const QString simDir = dir.filePath(QStringLiteral("D"));
        const Run sim = runProgram(QStringLiteral(SKYTRACE_BINARY_DIR "/tools/skytrace-sim"),
            { QStringLiteral("--truth"), flightCsv(), QStringLiteral("--sensor-layout"),
                QStringLiteral("square:300"), QStringLiteral("--out"), simDir, QStringLiteral("--seed"),
                QStringLiteral("5") });
        QVERIFY2(sim.exitCode == 0, qPrintable(sim.err));
        const QString project = simDir + QStringLiteral("/dji-air2s-airdata-rf.skytrace.json");
        QVERIFY2(QFileInfo::exists(project), qPrintable(sim.out));
        const QString out = dir.filePath(QStringLiteral("R"));
        const Run headless = runProgram(QStringLiteral(SKYTRACE_BINARY_DIR "/app/skytrace"),
            { QStringLiteral("--headless"), QStringLiteral("--project"), project, QStringLiteral("--out"),
                out });
        QVERIFY2(headless.exitCode == 0, qPrintable(headless.err));
        for (const char *name : { "report.json", "trajectory.png", "speed.png", "cdf.png", "points.csv" })
            QVERIFY2(QFileInfo::exists(out + QLatin1Char('/') + QLatin1String(name)), name);
        // The project opens in the GUI's document as well, with its four sensors.
        Document document;
        QVERIFY(document.open(project));
        QCOMPARE(int(document.run()->experiment->sensors.size()), 4);
        QVERIFY(document.run()->result.paired > 500);
        // Bad usage is refused.
        QCOMPARE(runProgram(QStringLiteral(SKYTRACE_BINARY_DIR "/tools/skytrace-sim"),
                     { QStringLiteral("--truth"), flightCsv(), QStringLiteral("--sensor-layout"),
                         QStringLiteral("circle"), QStringLiteral("--out"), simDir })
                     .exitCode,
            1);
    }

    void simulateRfEstimatesIsOneUndoStep()
    {
        MainWindow window;
        Document *document = window.document();
        document->setSyncBudgetMs(1e9);
        Project project;
        project.truth.path = flightCsv();
        QVERIFY(document->load(project, true));
        QCOMPARE(document->run()->result.paired, 0);
        const int before = document->undoStack()->count();

        // Through the menu action: the dialog comes up; pick a layout and simulate.
        QAction *action = window.findChild<QAction *>(QStringLiteral("simulateRfAction"));
        QVERIFY(action);
        bool dialogSeen = false;
        QTimer::singleShot(0, &window, [&] {
            auto *dialog = qobject_cast<SimulateRfDialog *>(QApplication::activeModalWidget());
            if (!dialog)
                return;
            dialogSeen = true;
            dialog->findChild<QDoubleSpinBox *>(QStringLiteral("side"))->setValue(400.0);
            dialog->findChild<QSpinBox *>(QStringLiteral("seed"))->setValue(11);
            dialogSeen = dialog->findChild<QTableWidget *>(QStringLiteral("sensorTable"))->rowCount() == 4;
            dialog->accept();
        });
        action->trigger();
        QVERIFY(dialogSeen);
        QVERIFY(document->waitForRerun());
        QVERIFY2(window.lastError().isEmpty(), qPrintable(window.lastError()));
        QCOMPARE(document->undoStack()->count(), before + 1);
        QVERIFY(document->project().hasEstimates());
        QVERIFY(QFileInfo::exists(document->project().estimates.path));
        const int paired = document->run()->result.paired;
        QVERIFY2(paired > 500, qPrintable(QString::number(paired)));
        QCOMPARE(int(document->run()->experiment->sensors.size()), 4);
        QVERIFY(window.cdfView()->emptyText().isEmpty());

        document->undoStack()->undo();
        QVERIFY(document->waitForRerun());
        QVERIFY(!document->project().hasEstimates());
        QCOMPARE(document->run()->result.paired, 0);
        QVERIFY(document->run()->experiment->sensors.empty());
        QVERIFY(!window.cdfView()->emptyText().isEmpty());

        document->undoStack()->redo();
        QVERIFY(document->waitForRerun());
        QCOMPARE(document->run()->result.paired, paired);
    }

    // "Simulate RF estimates…" on an untitled project writes into the temporary folder, which the
    // input warnings point out; Save As copies those files into "<name>-simulated" beside the
    // project and points the project at them (one undo step), so that the saved project reads them
    // from there: no ../../skytrace-simulated/… in it, no warning left (issue #28 item 4).
    void savingCopiesSimulatedInputsBesideTheProject()
    {
        Document document;
        document.setSyncBudgetMs(1e9);
        Project project;
        project.truth.path = flightCsv();
        QVERIFY(document.load(project, true));
        {
            SimulateRfDialog dialog(&document);
            dialog.findChild<QDoubleSpinBox *>(QStringLiteral("side"))->setValue(400.0);
            dialog.findChild<QSpinBox *>(QStringLiteral("seed"))->setValue(5);
            const Status simulated = dialog.apply();
            QVERIFY2(simulated, qPrintable(simulated ? QString() : simulated.error().toString()));
        }
        QVERIFY(document.waitForRerun());
        const QString temporary = sim::temporarySimulationFolder();
        const InputPaths simulated = document.inputPaths();
        QVERIFY2(isInsideFolder(simulated.estimates, temporary), qPrintable(simulated.estimates));
        QVERIFY2(isInsideFolder(simulated.sensors, temporary), qPrintable(simulated.sensors));
        const auto temporaryWarnings = [&document] {
            QStringList out;
            for (const QString &w : inputWarnings(*document.run()->experiment, document.run()->project))
                if (w.contains(QStringLiteral("temporary folder")))
                    out << w;
            return out;
        };
        const QStringList before = temporaryWarnings();
        QCOMPARE(before.size(), 2);
        // A project file in the temporary folder too: all of it is temporary, no warning.
        Project inTemp = document.run()->project;
        inTemp.filePath = QDir(QDir::tempPath()).filePath(QStringLiteral("scratch.skytrace.json"));
        for (const QString &w : inputWarnings(*document.run()->experiment, inTemp))
            QVERIFY2(!w.contains(QStringLiteral("temporary folder")), qPrintable(w));
        QVERIFY2(before[0].startsWith(QFileInfo(simulated.estimates).fileName()
                     + QStringLiteral(": the estimates file is in the temporary folder ")),
            qPrintable(before[0]));

        // Saved outside any temporary folder (the build tree).
        QTemporaryDir dir(QStringLiteral(SKYTRACE_BINARY_DIR "/tst_anyflight-XXXXXX"));
        QVERIFY(dir.isValid());
        QVERIFY(!temporaryFolderHolding(dir.path()));
        const QString path = dir.filePath(QStringLiteral("air2s.skytrace.json"));
        const int steps = document.undoStack()->count();
        QVERIFY(document.saveAs(path));
        QVERIFY(document.waitForRerun());
        QCOMPARE(document.undoStack()->count(), steps + 1);
        QVERIFY(!document.isModified());
        const QString beside = dir.filePath(QStringLiteral("air2s-simulated"));
        const InputPaths saved = document.inputPaths();
        QCOMPARE(saved.truth, simulated.truth); // not simulated: where it was
        QCOMPARE(saved.estimates, QDir(beside).filePath(QFileInfo(simulated.estimates).fileName()));
        QCOMPARE(saved.sensors, QDir(beside).filePath(QFileInfo(simulated.sensors).fileName()));
        for (const auto &[copy, original] : { std::pair { saved.estimates, simulated.estimates },
                 std::pair { saved.sensors, simulated.sensors } }) {
            QFile a(copy), b(original);
            QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
            QCOMPARE(a.readAll(), b.readAll());
        }
        const QJsonObject json = readJson(path);
        QCOMPARE(json.value(QStringLiteral("estimates")).toObject().value(QStringLiteral("path")).toString(),
            QStringLiteral("air2s-simulated/") + QFileInfo(simulated.estimates).fileName());
        QVERIFY(!QJsonDocument(json).toJson().contains("skytrace-simulated"));
        QVERIFY2(temporaryWarnings().isEmpty(), qPrintable(temporaryWarnings().join(QLatin1Char('\n'))));
        const int paired = document.run()->result.paired;

        // The saved project reads its copies.
        Document reopened;
        QVERIFY(reopened.open(path));
        QCOMPARE(reopened.project().estimates.path, saved.estimates);
        QCOMPARE(reopened.run()->result.paired, paired);

        // Undo points back at the temporary files (and the project is modified again).
        document.undoStack()->undo();
        QVERIFY(document.waitForRerun());
        QCOMPARE(document.inputPaths(), simulated);
        QVERIFY(document.isModified());
        QCOMPARE(document.run()->result.paired, paired);
        // Saving again copies again, beside the first copies.
        QVERIFY(document.save());
        QVERIFY(isInsideFolder(document.inputPaths().estimates, beside));
        QVERIFY(document.inputPaths().estimates != saved.estimates);
    }

    void importDialogRefusesTooManyBadRows()
    {
        QTemporaryDir dir;
        // 8 estimates during the demo flight, 2 of them with an impossible latitude: 25 % bad.
        QByteArray csv = "time,lat,lon\n";
        for (int i = 0; i < 8; ++i)
            csv += QStringLiteral("2024-05-14T14:01:%1.000Z,%2,-78.657\n")
                       .arg(10 + i * 5)
                       .arg(i % 4 == 1 ? QStringLiteral("135.77") : QStringLiteral("35.7705"))
                       .toUtf8();
        const QString estimates = writeTestFile(dir, QStringLiteral("rf.csv"), csv);
        ImportDialog dialog;
        dialog.setFile(InputRole::Truth, demoDir() + QStringLiteral("truth.csv"));
        dialog.setFile(InputRole::Estimates, estimates);
        QVERIFY(!dialog.isAcceptable());
        QVERIFY2(dialog.blockers().contains(QStringLiteral("25.0 %")), qPrintable(dialog.blockers()));
        QVERIFY2(dialog.problem(InputRole::Estimates).contains(QStringLiteral("rf.csv")),
            qPrintable(dialog.problem(InputRole::Estimates)));
        auto *buttons = dialog.findChild<QDialogButtonBox *>();
        QVERIFY(!buttons->button(QDialogButtonBox::Ok)->isEnabled());
        const QString summary = dialog.findChild<QLabel *>(QStringLiteral("importSummary"))->text();
        QVERIFY2(summary.contains(QStringLiteral("25.0 %")), qPrintable(summary));
        // max_bad_rows is editable: at 30 % the file is accepted, and the project keeps the limit.
        dialog.findChild<QDoubleSpinBox *>(QStringLiteral("estimatesMaxBadRows"))->setValue(30.0);
        QVERIFY2(dialog.isAcceptable(), qPrintable(dialog.blockers()));
        QVERIFY(buttons->button(QDialogButtonBox::Ok)->isEnabled());
        QCOMPARE(dialog.project().estimates.maxBadRows, 0.30);
        Document document;
        QVERIFY(document.load(dialog.project()));
    }

    void importDialogFlagsGpsAsEstimatesAndDisjointSpans()
    {
        ImportDialog dialog;
        dialog.setFile(InputRole::Truth, demoDir() + QStringLiteral("truth.csv"));
        dialog.setFile(InputRole::Estimates, demoDir() + QStringLiteral("truth.csv"));
        QVERIFY(!dialog.isAcceptable()); // the truth file itself
        dialog.setFile(InputRole::Truth, flightCsv());
        dialog.setFile(InputRole::Estimates, demoDir() + QStringLiteral("truth.csv"));
        QVERIFY2(dialog.blockers().contains(QStringLiteral("do not overlap")), qPrintable(dialog.blockers()));
        QVERIFY2(dialog.warnings().contains(QStringLiteral("GPS track")), qPrintable(dialog.warnings()));
        dialog.setFile(InputRole::Truth, demoDir() + QStringLiteral("truth.csv"));
        dialog.setFile(InputRole::Estimates, demoDir() + QStringLiteral("estimates.csv"));
        QVERIFY2(dialog.isAcceptable(), qPrintable(dialog.blockers()));
        QVERIFY(dialog.warnings().isEmpty());
    }

    // Issue #26: the AERPAW vehicle log (no header, US Eastern local time) with Keysight estimates
    // (UTC). Its zone is the format's (shown), editable; set to UTC the clocks are 4 h apart, which
    // the dialog says with the zone that fixes it — and one click sets that zone.
    void importDialogProposesTheZoneOfAVehicleLog()
    {
        const QString data = QStringLiteral(SKYTRACE_TEST_DATA_DIR "/aerpaw/");
        ImportDialog dialog;
        dialog.setFile(InputRole::Truth, data + QStringLiteral("air2s_vehicleOut.txt"));
        dialog.setFile(InputRole::Estimates, data + QStringLiteral("AADM_air2s.csv"));
        QVERIFY2(dialog.isAcceptable(), qPrintable(dialog.blockers()));
        QVERIFY2(dialog.quality(InputRole::Truth).contains(QStringLiteral("local times in America/New_York")),
            qPrintable(dialog.quality(InputRole::Truth)));
        QVERIFY2(dialog.quality(InputRole::Truth).contains(QStringLiteral("preset aerpaw-vehicle")),
            qPrintable(dialog.quality(InputRole::Truth)));
        QCOMPARE(dialog.project().truth.timezone, QStringLiteral("auto"));
        auto *apply = dialog.findChild<QPushButton *>(QStringLiteral("applyProposedZone"));
        QVERIFY(apply && apply->isHidden());

        auto *zone = dialog.findChild<QComboBox *>(QStringLiteral("truthTimeZone"));
        QVERIFY(zone);
        zone->setCurrentText(QStringLiteral("UTC"));
        QTest::keyClick(zone->lineEdit(), Qt::Key_Return);
        QVERIFY(!dialog.isAcceptable());
        QVERIFY2(
            dialog.blockers().contains(QStringLiteral(
                "air2s_vehicleOut.txt and AADM_air2s.csv do not overlap in time; they would after shifting "
                "the truth by +4 h: its times were read in UTC; set its time zone to America/New_York")),
            qPrintable(dialog.blockers()));
        InputRole role = InputRole::Sensors;
        QCOMPARE(dialog.proposedZone(&role), QStringLiteral("America/New_York"));
        QCOMPARE(role, InputRole::Truth);
        QVERIFY(!apply->isHidden());
        QTest::mouseClick(apply, Qt::LeftButton);
        QVERIFY2(dialog.isAcceptable(), qPrintable(dialog.blockers()));
        QVERIFY(apply->isHidden());
        QCOMPARE(zone->currentText(), QStringLiteral("America/New_York"));
        QCOMPARE(dialog.project().truth.timezone, QStringLiteral("America/New_York"));
    }

    // What the Keysight file says about each estimate (its CEP as σ, the sensors that took part) is
    // in the Point inspector and the hover read-out of that point.
    void keysightAttributesInTheInspectorAndHover()
    {
        const QString data = QStringLiteral(SKYTRACE_TEST_DATA_DIR "/aerpaw/");
        Project project;
        project.truth.path = data + QStringLiteral("air2s_vehicleOut.txt");
        project.estimates.path = data + QStringLiteral("AADM_air2s.csv");
        project.frame.origin = FrameOrigin::Truth;
        project.alignment.maxGapS = 1.5; // the fixture's log is at 1 Hz
        Document document;
        QVERIFY(document.load(project));
        InspectorPanel inspector(&document);
        document.selection()->setPoint(0); // k = 1: "…,7.87,4,3,0,"LW1,CC2,LW2",2021-09-06 02:48:09.500,"
        const QString text = inspector.text();
        for (const QString &expected : { QStringLiteral("RF σ (from the file)"), QStringLiteral("6.68 m"),
                 QStringLiteral("valid sensors</b>&nbsp;</td><td>3"), QStringLiteral("LW1,CC2,LW2") })
            QVERIFY2(text.contains(expected), qPrintable(expected + QStringLiteral(" not in ") + text));
        const QString hover = pointToolTip(*document.run(), 0);
        for (const QString &expected : { QStringLiteral("RF σ (from the file)"), QStringLiteral("6.7 m"),
                 QStringLiteral("valid sensors"), QStringLiteral("LW1,CC2,LW2") })
            QVERIFY2(hover.contains(expected), qPrintable(expected + QStringLiteral(" not in ") + hover));
        // The demo's estimates have a σ but no sensors: no sensor rows.
        QVERIFY(document.open(demoDir() + QStringLiteral("demo.skytrace.json")));
        const QString demoHover = pointToolTip(*document.run(), 0);
        QVERIFY(demoHover.contains(QStringLiteral("RF σ (from the file)")));
        QVERIFY(!demoHover.contains(QStringLiteral("valid sensors")));
    }

    // A CSV without a header is mapped by position: the combos list its columns by index, and the
    // project keeps the indices ("columns": {"time": 0, …}).
    void importDialogMapsAHeaderlessFileByPosition()
    {
        QTemporaryDir dir;
        QByteArray csv;
        for (int i = 0; i < 30; ++i)
            csv += QStringLiteral("%1.5,%2,-78.69\n")
                       .arg(1715695200 + i)
                       .arg(35.77 + i * 1e-5, 0, 'f', 6)
                       .toUtf8();
        const QString truth = writeTestFile(dir, QStringLiteral("log.txt"), csv);
        ImportDialog dialog;
        dialog.setFile(InputRole::Truth, truth);
        QVERIFY(!dialog.isAcceptable());
        QVERIFY2(dialog.problem(InputRole::Truth).contains(QStringLiteral("no header")),
            qPrintable(dialog.problem(InputRole::Truth)));
        auto *lat = dialog.findChild<QComboBox *>(QStringLiteral("truth_lat"));
        QVERIFY(lat);
        QCOMPARE(lat->count(), 1 + 3); // auto, column 0 … column 2
        QCOMPARE(lat->itemText(2), QStringLiteral("column 1"));

        Project mapped;
        mapped.truth.path = truth;
        mapped.truth.columnIndices
            = { { QStringLiteral("time"), 0 }, { QStringLiteral("lat"), 1 }, { QStringLiteral("lon"), 2 } };
        dialog.setInputs(mapped);
        QVERIFY2(dialog.isAcceptable(), qPrintable(dialog.blockers()));
        QCOMPARE(lat->currentText(), QStringLiteral("column 1"));
        const Project project = dialog.project();
        QCOMPARE(project.truth.columnIndices, mapped.truth.columnIndices);
        QVERIFY(project.truth.columns.isEmpty());
    }

    void failedOpenHidesTheProgressBeforeTheMessage()
    {
        QTemporaryDir dir;
        const QString broken = writeTestFile(dir, QStringLiteral("broken_truth.csv"), "foo,bar\n1,2\n");
        const QJsonObject json { { QStringLiteral("skytrace"), 1 },
            { QStringLiteral("truth"), QJsonObject { { QStringLiteral("path"), broken } } } };
        const QString project
            = writeTestFile(dir, QStringLiteral("broken.skytrace.json"), QJsonDocument(json).toJson());

        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        qunsetenv("SKYTRACE_NO_DIALOGS");
        const auto visibleProgress = [&window] {
            for (QProgressDialog *d : window.findChildren<QProgressDialog *>())
                if (d->isVisible())
                    return true;
            return false;
        };
        const auto visibleBox = [&window]() -> QMessageBox * {
            for (QMessageBox *b : window.findChildren<QMessageBox *>())
                if (b->isVisible())
                    return b;
            return nullptr;
        };
        // While the message box is up — and for longer than the progress dialog's 400 ms delay —
        // no progress dialog may be visible.
        bool boxSeen = false;
        bool progressWithBox = false;
        QString boxText;
        QTimer poll;
        poll.setInterval(20);
        QElapsedTimer sinceBox;
        connect(&poll, &QTimer::timeout, &window, [&] {
            QMessageBox *box = visibleBox();
            if (!box)
                return;
            if (!boxSeen) {
                boxSeen = true;
                boxText = box->text();
                sinceBox.start();
            }
            progressWithBox = progressWithBox || visibleProgress();
            if (sinceBox.elapsed() > 700)
                box->accept();
        });
        poll.start();
        dropFiles(&window, { project });
        QTRY_VERIFY_WITH_TIMEOUT(boxSeen && !visibleBox(), 30000);
        poll.stop();
        qputenv("SKYTRACE_NO_DIALOGS", "1");
        QVERIFY(!progressWithBox);
        QVERIFY2(boxText.contains(QStringLiteral("broken_truth.csv")), qPrintable(boxText));
        QVERIFY(!visibleProgress());
    }

    void failedImportReopensTheDialogWithItsPaths()
    {
        QTemporaryDir dir;
        const QString truth = writeTestFile(dir, QStringLiteral("gps.csv"), truthWithOutage());
        // Estimates inside the truth's outage: the spans overlap, but nothing can be paired.
        QByteArray csv = "time,lat,lon\n";
        for (int i = 0; i < 20; ++i)
            csv += QStringLiteral("%1,35.7701,-78.6595\n").arg(1715695240.0 + i, 0, 'f', 1).toUtf8();
        const QString estimates = writeTestFile(dir, QStringLiteral("rf_estimates.csv"), csv);

        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        int dialogs = 0;
        QString reopenedTruth, reopenedEstimates;
        QTimer poll;
        poll.setInterval(20);
        connect(&poll, &QTimer::timeout, &window, [&] {
            auto *dialog = qobject_cast<ImportDialog *>(QApplication::activeModalWidget());
            if (!dialog)
                return;
            ++dialogs;
            if (dialogs == 1) {
                if (dialog->isAcceptable())
                    dialog->accept();
                else
                    dialog->reject();
            } else {
                reopenedTruth = dialog->findChild<QLineEdit *>(QStringLiteral("truthPath"))->text();
                reopenedEstimates = dialog->findChild<QLineEdit *>(QStringLiteral("estimatesPath"))->text();
                dialog->reject();
            }
        });
        poll.start();
        dropFiles(&window, { truth, estimates });
        QTRY_VERIFY_WITH_TIMEOUT(dialogs >= 2 && !QApplication::activeModalWidget(), 30000);
        poll.stop();
        QVERIFY2(
            window.lastError().contains(QStringLiteral("rf_estimates.csv")), qPrintable(window.lastError()));
        QCOMPARE(QFileInfo(reopenedTruth).fileName(), QStringLiteral("gps.csv"));
        QCOMPARE(QFileInfo(reopenedEstimates).fileName(), QStringLiteral("rf_estimates.csv"));
    }
};

QTEST_MAIN(TestAnyFlight)
#include "tst_anyflight.moc"
