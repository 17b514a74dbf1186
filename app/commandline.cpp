#include "commandline.h"

#include "export/figurelimits.h"

#include <QCommandLineParser>
#include <QRegularExpression>

#include <cmath>

namespace skytrace {

CommandLine parseCommandLine(const QStringList &arguments)
{
    CommandLine cl;
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Skytrace — workbench for passive-RF UAV localization experiments.\n"
        "Without --headless, opens the GUI. Exit codes: 0 ok, 1 usage, 2 bad input, 3 cannot write output, "
        "4 some flights of a campaign failed."));
    const QCommandLineOption helpOption(
        { QStringLiteral("h"), QStringLiteral("help") }, QStringLiteral("Show this help and exit."));
    const QCommandLineOption versionOption(
        { QStringLiteral("v"), QStringLiteral("version") }, QStringLiteral("Show the version and exit."));
    const QCommandLineOption headless(QStringLiteral("headless"),
        QStringLiteral("Run the analysis without a window and write the report."));
    const QCommandLineOption demo(QStringLiteral("demo"), QStringLiteral("Use the shipped demo experiment."));
    const QCommandLineOption project({ QStringLiteral("p"), QStringLiteral("project") },
        QStringLiteral("The project file (*.skytrace.json)."), QStringLiteral("FILE"));
    const QCommandLineOption out({ QStringLiteral("o"), QStringLiteral("out") },
        QStringLiteral("Output folder of the headless run."), QStringLiteral("DIR"));
    const QCommandLineOption formats(QStringLiteral("formats"),
        QStringLiteral(
            "Figure formats, comma separated: png,pdf,svg (default all); 'none' writes no figures."),
        QStringLiteral("LIST"));
    const QCommandLineOption size(QStringLiteral("size"),
        QStringLiteral("Figure size WxH in inches (default 7.16x4, IEEE double column); "
                       "or the presets 'single' (3.5 in) and 'double' (7.16 in)."),
        QStringLiteral("WxH"));
    const QCommandLineOption dpi(
        QStringLiteral("dpi"), QStringLiteral("PNG resolution (default 300)."), QStringLiteral("N"));
    const QCommandLineOption timings(QStringLiteral("timings"),
        QStringLiteral("Print how long each stage of the headless run took (read, prepare, analyze, tables, "
                       "tracks, each figure) and add the times to report.json as \"timings\"."));
    const QCommandLineOption strategiesOption(QStringLiteral("strategies"),
        QStringLiteral("Also compare the localisation strategies (the paper's, gating, IMM, automatic "
                       "segments from the truth or the RF estimates, smoother, tuned) over the same points: "
                       "strategies.csv, strategies.md, strategies.tex."));
    const QCommandLineOption campaign(QStringLiteral("campaign"),
        QStringLiteral(
            "With --headless: analyse every flight of a campaign (a *.skytrace-campaign.json, or a "
            "folder of flight folders) into DIR/<flight>/ and write campaign.csv, .md, .tex and "
            ".json into DIR (docs/campaigns.md)."),
        QStringLiteral("FILE|DIR"));
    const QCommandLineOption jobs(QStringLiteral("jobs"),
        QStringLiteral("Flights of a campaign analysed at a time (default: one per processor core)."),
        QStringLiteral("N"));
    const QCommandLineOption shard(QStringLiteral("shard"),
        QStringLiteral("With --campaign: analyse only every N-th flight from the i-th (i from 1 to N) and "
                       "write DIR/campaign-shard.json for --merge-campaign."),
        QStringLiteral("i/N"));
    const QCommandLineOption merge(QStringLiteral("merge-campaign"),
        QStringLiteral("Merge the output folders of all the --shard runs of one campaign (given after it) "
                       "into the campaign's tables in --out DIR: those one run would have written."),
        QStringLiteral("DIR"));
    const QCommandLineOption language(QStringLiteral("lang"),
        QStringLiteral("User interface language (de, zh_CN, en; default: the system's or $SKYTRACE_LANG)."),
        QStringLiteral("LANG"));
    parser.addOptions({ helpOption, versionOption, headless, demo, project, out, formats, size, dpi, timings,
        strategiesOption, campaign, jobs, shard, merge, language });
    parser.addPositionalArgument(QStringLiteral("file"), QStringLiteral("A project file to open in the GUI."),
        QStringLiteral("[file]"));
    // No QCoreApplication exists yet, so Qt cannot know the program's name and writes
    // "<executable_name>" in the usage line.
    cl.helpText = parser.helpText().replace(QStringLiteral("<executable_name>"), QStringLiteral("skytrace"));

    if (!parser.parse(arguments)) {
        cl.error = parser.errorText();
        return cl;
    }
    cl.help = parser.isSet(helpOption);
    cl.version = parser.isSet(versionOption);
    cl.headless = parser.isSet(headless);
    cl.demo = parser.isSet(demo);
    cl.language = parser.value(language);
    cl.project = parser.value(project);
    cl.outDir = parser.value(out);
    cl.timings = parser.isSet(timings);
    cl.strategies = parser.isSet(strategiesOption);
    cl.campaign = parser.value(campaign);
    const QStringList positional = parser.positionalArguments();
    if (parser.isSet(merge)) {
        // skytrace --merge-campaign D1 D2 … --out D: the folders after the first are positional.
        cl.mergeCampaign = parser.values(merge) + positional;
        if (cl.help || cl.version)
            return cl;
        if (cl.demo || !cl.project.isEmpty() || parser.isSet(campaign) || parser.isSet(shard)
            || parser.isSet(jobs) || cl.timings || cl.strategies) {
            cl.error = QStringLiteral("--merge-campaign takes shard folders and --out only");
            return cl;
        }
        if (cl.outDir.isEmpty()) {
            cl.error = QStringLiteral("--merge-campaign needs --out DIR");
            return cl;
        }
        cl.headless = true;
        return cl;
    }
    if (positional.size() > 1) {
        cl.error = QStringLiteral("only one project file can be given");
        return cl;
    }
    if (!positional.isEmpty()) {
        if (!cl.project.isEmpty()) {
            cl.error = QStringLiteral("give the project either with --project or as an argument, not both");
            return cl;
        }
        cl.project = positional.front();
    }
    if (cl.help || cl.version)
        return cl;
    if (cl.demo && !cl.project.isEmpty()) {
        cl.error = QStringLiteral("--demo and --project exclude each other");
        return cl;
    }
    if (parser.isSet(campaign)) {
        if (cl.demo || !cl.project.isEmpty()) {
            cl.error = QStringLiteral("--campaign excludes --project and --demo");
            return cl;
        }
        if (!cl.headless) {
            cl.error = QStringLiteral("--campaign needs --headless (the GUI opens one flight at a time)");
            return cl;
        }
        if (cl.campaign.isEmpty()) {
            cl.error = QStringLiteral("--campaign needs a campaign file or a folder of flights");
            return cl;
        }
        if (cl.timings) {
            cl.error = QStringLiteral("--timings is for a single run, not a campaign");
            return cl;
        }
    }
    if (parser.isSet(shard)) {
        if (!parser.isSet(campaign)) {
            cl.error = QStringLiteral("--shard is for --campaign");
            return cl;
        }
        static const QRegularExpression re(QStringLiteral("^\\s*([0-9]{1,6})\\s*/\\s*([0-9]{1,6})\\s*$"));
        const auto m = re.match(parser.value(shard));
        const int i = m.hasMatch() ? m.captured(1).toInt() : 0;
        const int n = m.hasMatch() ? m.captured(2).toInt() : 0;
        if (!m.hasMatch() || n < 1 || i < 1 || i > n) {
            cl.error = QStringLiteral("--shard must be i/N with 1 ≤ i ≤ N, e.g. 2/8, got \"%1\"")
                           .arg(parser.value(shard));
            return cl;
        }
        cl.shardIndex = i;
        cl.shardCount = n;
    }
    if (parser.isSet(jobs)) {
        if (!parser.isSet(campaign)) {
            cl.error = QStringLiteral("--jobs is for --campaign");
            return cl;
        }
        bool ok = false;
        cl.jobs = parser.value(jobs).toInt(&ok);
        if (!ok || cl.jobs < 1 || cl.jobs > 256) {
            cl.error = QStringLiteral("--jobs must be an integer between 1 and 256");
            return cl;
        }
    }
    if (parser.isSet(formats)) {
        cl.formats.clear();
        const QString list = parser.value(formats).trimmed().toLower();
        for (const QString &f : list.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
            const QString format = f.trimmed();
            if (format == QLatin1String("none") && list == QLatin1String("none"))
                break;
            if (format != QLatin1String("png") && format != QLatin1String("pdf")
                && format != QLatin1String("svg")) {
                cl.error
                    = QStringLiteral("unknown figure format \"%1\" (png, pdf, svg, or none alone)").arg(f);
                return cl;
            }
            if (!cl.formats.contains(format))
                cl.formats << format;
        }
    }
    if (parser.isSet(size)) {
        const QString v = parser.value(size).trimmed().toLower();
        if (v == QLatin1String("single")) {
            cl.sizeInches = { 3.5, 2.6 };
        } else if (v == QLatin1String("double")) {
            cl.sizeInches = { 7.16, 4.0 };
        } else {
            static const QRegularExpression re(QStringLiteral("^([0-9]*\\.?[0-9]+)x([0-9]*\\.?[0-9]+)$"));
            const auto m = re.match(v);
            const double w = m.hasMatch() ? m.captured(1).toDouble() : 0;
            const double h = m.hasMatch() ? m.captured(2).toDouble() : 0;
            if (!m.hasMatch() || w < 1 || h < 1 || w > 40 || h > 40) {
                cl.error = QStringLiteral(
                    "--size must be WxH in inches between 1 and 40, e.g. 7.16x4, or single/double");
                return cl;
            }
            cl.sizeInches = { w, h };
        }
    }
    if (parser.isSet(dpi)) {
        bool ok = false;
        cl.dpi = parser.value(dpi).toInt(&ok);
        if (!ok || cl.dpi < 50 || cl.dpi > 2400) {
            cl.error = QStringLiteral("--dpi must be an integer between 50 and 2400");
            return cl;
        }
    }
    // A PNG page too large to paint is refused here, before the analysis runs.
    if (cl.headless && cl.formats.contains(QLatin1String("png"))) {
        const long long w = std::llround(cl.sizeInches.width() * cl.dpi);
        const long long h = std::llround(cl.sizeInches.height() * cl.dpi);
        if (w * h > kMaxFigurePixels) {
            cl.error
                = QStringLiteral("--size %1x%2 at --dpi %3 would make %4 × %5 pixel PNG pages (at most %6 "
                                 "million pixels): lower --dpi or --size")
                      .arg(cl.sizeInches.width())
                      .arg(cl.sizeInches.height())
                      .arg(cl.dpi)
                      .arg(w)
                      .arg(h)
                      .arg(kMaxFigurePixels / 1'000'000);
            return cl;
        }
    }
    if (cl.headless) {
        if (!cl.demo && cl.project.isEmpty() && cl.campaign.isEmpty()) {
            cl.error = QStringLiteral("--headless needs --project FILE, --demo or --campaign FILE|DIR");
            return cl;
        }
        if (cl.outDir.isEmpty()) {
            cl.error = QStringLiteral("--headless needs --out DIR");
            return cl;
        }
    }
    return cl;
}

} // namespace skytrace
