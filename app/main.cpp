// skytrace: the GUI, or with --headless the batch analysis (DESIGN §9). Kept thin: parsing in
// commandline.cpp, the batch run in headlessrunner.cpp, the window in mainwindow.cpp.

#include "campaignrunner.h"
#include "commandline.h"
#include "headlessrunner.h"
#include "skytrace_version.h"

#ifdef SKYTRACE_WITH_GUI
#include "guiapp.h"
#endif

#include <QCoreApplication>
#include <QHashFunctions>
#include <QTextStream>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <sys/stat.h>
#include <unistd.h>

int main(int argc, char *argv[])
{
    using namespace skytrace;
    // Reproducible outputs: the same inputs give byte-identical figures. QCustomPlot keeps axes in
    // QHashes, whose iteration order follows Qt's per-process random seed, and SVG and PDF files
    // list the elements in that order (two runs of the demo differed in every .svg).
    QHashSeed::setDeterministicGlobalSeed();
    // Decide the platform before any QGuiApplication exists: headless always renders offscreen.
    bool headless = false;
    for (int i = 1; i < argc; ++i)
        headless = headless || std::strcmp(argv[i], "--headless") == 0
            || std::strcmp(argv[i], "--merge-campaign") == 0;
    if (headless && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    // Batch and CI environments often have no XDG_RUNTIME_DIR; Qt then warns on stderr, which would
    // break the "one line on stderr" contract of bad input. Give it the private folder it would pick.
    if (headless && qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR")) {
        const QByteArray dir = QByteArray("/tmp/runtime-") + QByteArray::number(qulonglong(getuid()));
        if (::mkdir(dir.constData(), 0700) == 0 || errno == EEXIST)
            qputenv("XDG_RUNTIME_DIR", dir);
    }

    QStringList arguments;
    for (int i = 0; i < argc; ++i)
        arguments << QString::fromLocal8Bit(argv[i]);
    const CommandLine cl = parseCommandLine(arguments);
    QTextStream out(stdout);
    QTextStream err(stderr);
    if (!cl.error.isEmpty()) {
        err << "skytrace: " << cl.error << "\nTry 'skytrace --help'.\n";
        return ExitUsage;
    }
    if (cl.help) {
        out << cl.helpText;
        return ExitOk;
    }
    if (cl.version) {
        out << "skytrace " << SKYTRACE_VERSION << '\n';
        return ExitOk;
    }
    if (!cl.mergeCampaign.isEmpty()) {
        QCoreApplication app(argc, argv);
        return runMergeCampaign(cl, out, err);
    }
#ifdef SKYTRACE_WITH_GUI
    return runGuiApplication(argc, argv, cl);
#else
    if (!cl.headless) {
        err << "skytrace: this build has no GUI; use --headless\n";
        return ExitUsage;
    }
    QCoreApplication app(argc, argv);
    return runHeadless(cl, out, err);
#endif
}
