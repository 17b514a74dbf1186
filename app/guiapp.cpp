#include "guiapp.h"

#include "demolocator.h"
#include "headlessrunner.h"
#include "mainwindow.h"
#include "skytrace_version.h"
#include "translations.h"

#include <QApplication>
#include <QMessageBox>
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
    QString project = cl.project;
    if (cl.demo) {
        project = findDemoProject();
        if (project.isEmpty())
            QMessageBox::warning(
                &window, QObject::tr("Demo"), QObject::tr("The demo experiment is not installed."));
    }
    if (!project.isEmpty())
        window.openProject(project);
    else
        window.offerRecovery();
    return app.exec();
}

} // namespace skytrace
