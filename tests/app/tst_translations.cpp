// The user interface in German and Chinese: the compiled translations are in the binary, installing
// one changes the real main window's menus, English (the source language) needs none, and the
// German translation file leaves no string unfinished.

#include "dialogs/exportdialog.h"
#include "mainwindow.h"
#include "panels/parameterspanel.h"
#include "panels/segmentspanel.h"
#include "panels/statisticspanel.h"
#include "tablemodels/segmentsmodel.h"
#include "translations.h"

#include <QComboBox>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QMenuBar>
#include <QStyledItemDelegate>
#include <QTableView>
#include <QXmlStreamReader>
#include <QtTest>

using namespace skytrace;

namespace {

QStringList menuTitles(const MainWindow &window)
{
    QStringList titles;
    for (QAction *action : window.menuBar()->actions())
        titles << action->text();
    return titles;
}

} // namespace

class TestTranslations : public QObject
{
    Q_OBJECT

private slots:
    void compiledIntoTheBinary()
    {
        const QStringList languages = availableTranslations();
        QVERIFY2(languages.contains(QStringLiteral("de")), qPrintable(languages.join(u',')));
        QVERIFY(languages.contains(QStringLiteral("zh_CN")));
    }

    void germanMainWindow()
    {
        QVERIFY(installTranslations(qApp, QLocale(QStringLiteral("de"))));
        MainWindow window;
        const QStringList titles = menuTitles(window);
        QVERIFY2(titles.startsWith({ QStringLiteral("&Datei") }), qPrintable(titles.join(u',')));
        QVERIFY(titles.contains(QStringLiteral("&Bearbeiten")));
        QVERIFY(titles.contains(QStringLiteral("&Ansicht")));
        QStringList docks;
        for (const QDockWidget *dock : window.findChildren<QDockWidget *>())
            docks << dock->windowTitle();
        QVERIFY2(docks.contains(QStringLiteral("Segmente")), qPrintable(docks.join(u',')));
        QVERIFY(docks.contains(QStringLiteral("Ausreißer")));
        // Plural forms: German has two.
        QCOMPARE(QCoreApplication::translate("skytrace::GlitchesPanel",
                     "%n point(s) over the max error, gated or NIS outliers", nullptr, 1),
            QStringLiteral("1 Punkt über dem max. Fehler, verworfen oder NIS-Ausreißer"));
        QCOMPARE(QCoreApplication::translate("skytrace::GlitchesPanel",
                     "%n point(s) over the max error, gated or NIS outliers", nullptr, 23),
            QStringLiteral("23 Punkte über dem max. Fehler, verworfen oder NIS-Ausreißer"));
    }

    // Issue #11 item 14: the values of the pairing and noise settings, the models' "excluded" and the
    // table headers were English in the German UI; the export dialog says the figures stay English.
    void germanValuesAndTableHeaders()
    {
        QVERIFY(installTranslations(qApp, QLocale(QStringLiteral("de"))));
        MainWindow window;
        const auto items = [](const QComboBox *combo) {
            QStringList texts;
            for (int i = 0; i < combo->count(); ++i)
                texts << combo->itemText(i);
            return texts;
        };
        const QStringList pairing
            = items(window.panel<ParametersPanel>()->findChild<QComboBox *>(QStringLiteral("pairing")));
        QCOMPARE(pairing.size(), 3);
        for (const char *english : { "exact", "nearest", "interpolate" })
            QVERIFY2(!pairing.contains(QLatin1String(english)), qPrintable(pairing.join(u',')));
        QVERIFY2(pairing.contains(QStringLiteral("nächster")), qPrintable(pairing.join(u',')));
        const QStringList noise
            = items(window.panel<ParametersPanel>()->findChild<QComboBox *>(QStringLiteral("noise")));
        QVERIFY2(
            noise.contains(QStringLiteral("kontinuierlich")) && noise.contains(QStringLiteral("diskret")),
            qPrintable(noise.join(u',')));

        QTableView *segments = window.panel<SegmentsPanel>()->view();
        QStringList headers;
        for (int c = 0; c < segments->model()->columnCount(); ++c)
            headers << segments->model()->headerData(c, Qt::Horizontal).toString();
        QVERIFY2(headers.contains(QStringLiteral("Modell")) && headers.contains(QStringLiteral("Beginn [s]"))
                && headers.contains(QStringLiteral("Ende [s]")),
            qPrintable(headers.join(u',')));
        QStringList statisticsHeaders;
        QTableView *statistics = window.panel<StatisticsPanel>()->findChild<QTableView *>();
        for (int c = 0; c < statistics->model()->columnCount(); ++c)
            statisticsHeaders << statistics->model()->headerData(c, Qt::Horizontal).toString();
        QVERIFY2(
            statisticsHeaders.contains(QStringLiteral("Modell")), qPrintable(statisticsHeaders.join(u',')));
        QVERIFY(!statisticsHeaders.contains(QStringLiteral("Model")));
        // The model column shows "excluded" in German; the project keeps the key.
        auto *delegate = qobject_cast<QStyledItemDelegate *>(
            segments->itemDelegateForColumn(SegmentsModel::ModelColumn));
        QVERIFY(delegate);
        const QString excluded = delegate->displayText(QStringLiteral("excluded"), QLocale());
        QCOMPARE(excluded, QStringLiteral("ausgeschlossen"));

        ExportDialog dialog(nullptr);
        auto *note = dialog.findChild<QLabel *>(QStringLiteral("englishNote"));
        QVERIFY(note);
        QVERIFY2(note->text().contains(QStringLiteral("Englisch")), qPrintable(note->text()));
    }

    void chineseMenus()
    {
        QVERIFY(installTranslations(qApp, QLocale(QStringLiteral("zh_CN"))));
        MainWindow window;
        QVERIFY(menuTitles(window).startsWith({ QStringLiteral("文件(&F)") }));
    }

    void englishNeedsNoFile()
    {
        // Installing English removes the translators installed before: the source strings show.
        QVERIFY(!installTranslations(qApp, QLocale(QLocale::English, QLocale::UnitedStates)));
        MainWindow window;
        QVERIFY(menuTitles(window).startsWith({ QStringLiteral("&File") }));
    }

    void germanIsComplete()
    {
        QFile ts(QStringLiteral(SKYTRACE_SOURCE_DIR "/translations/skytrace_de.ts"));
        QVERIFY(ts.open(QIODevice::ReadOnly));
        QXmlStreamReader xml(&ts);
        int messages = 0;
        QStringList unfinished;
        QString source;
        while (!xml.atEnd()) {
            xml.readNext();
            if (!xml.isStartElement())
                continue;
            if (xml.name() == u"source")
                source = xml.readElementText();
            else if (xml.name() == u"translation") {
                ++messages;
                if (xml.attributes().value(QStringLiteral("type")) == QLatin1String("unfinished"))
                    unfinished << source;
            }
        }
        QVERIFY(!xml.hasError());
        QVERIFY(messages > 100);
        QVERIFY2(unfinished.isEmpty(),
            qPrintable(QStringLiteral("untranslated (add them to translations/fill_translations.py): ")
                + unfinished.join(QStringLiteral(" | "))));
    }
};

QTEST_MAIN(TestTranslations)
#include "tst_translations.moc"
