#include "guiapp.h"

#include "headlessrunner.h"
#include "mainwindow.h"
#include "skytrace_version.h"
#include "translations.h"

#include <QApplication>
#include <QTextStream>

#include <cstdio>

namespace skytrace {

void setApplicationNames()
{
    QCoreApplication::setOrganizationName(QStringLiteral("Skytrace"));
    QCoreApplication::setOrganizationDomain(QStringLiteral("skytrace.github.io"));
    QCoreApplication::setApplicationName(QStringLiteral("Skytrace"));
    QCoreApplication::setApplicationVersion(QStringLiteral(SKYTRACE_VERSION));
}

int runGuiApplication(int argc, char *argv[], const CommandLine &cl)
{
    QApplication app(argc, argv);
    setApplicationNames();
    if (cl.headless) {
        QTextStream out(stdout);
        QTextStream err(stderr);
        return runHeadless(cl, out, err);
    }
    QApplication::setDesktopFileName(QStringLiteral("io.github.skytrace.Skytrace"));
    QString language = cl.language;
    if (language.isEmpty())
        language = qEnvironmentVariable("SKYTRACE_LANG");
    installTranslations(&app, language.isEmpty() ? QLocale::system() : QLocale(language));

    MainWindow window;
    window.show();
    if (cl.demo)
        window.openDemo(); // an untitled copy: the shipped project is never saved over
    else if (!cl.project.isEmpty())
        window.openProject(cl.project);
    else
        window.offerRecovery();
    return app.exec();
}

} // namespace skytrace
