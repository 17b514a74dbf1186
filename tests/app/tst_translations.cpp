// The user interface in German and Chinese: the compiled translations are in the binary, installing
// one changes the real main window's menus, English (the source language) needs none, and the
// German translation file leaves no string unfinished.

#include "mainwindow.h"
#include "translations.h"

#include <QDockWidget>
#include <QFile>
#include <QMenuBar>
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
        QCOMPARE(QCoreApplication::translate(
                     "skytrace::GlitchesPanel", "%n point(s) over the threshold or gated", nullptr, 1),
            QStringLiteral("1 Punkt über der Schwelle oder verworfen"));
        QCOMPARE(QCoreApplication::translate(
                     "skytrace::GlitchesPanel", "%n point(s) over the threshold or gated", nullptr, 23),
            QStringLiteral("23 Punkte über der Schwelle oder verworfen"));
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
