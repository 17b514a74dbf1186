#pragma once

// The command line of DESIGN §9: parsed into a plain struct, errors as text (exit code 1).
//   skytrace [--demo | --project FILE | FILE] [--lang de]         GUI
//   skytrace --headless (--project FILE | --demo) --out DIR [--formats png,pdf,svg] [--size WxH] [--dpi N]
//            [--timings] [--strategies]
//   skytrace --headless --campaign FILE|DIR --out DIR [--jobs N] [--formats …] [--size …] [--dpi N]
//            [--strategies] [--shard i/N]                      many flights (campaignrunner.h)
//   skytrace --merge-campaign D1 D2 … --out DIR                the tables of a campaign's shards

#include <QSize>
#include <QString>
#include <QStringList>

#include <optional>

namespace skytrace {

enum ExitCode
{
    ExitOk = 0,
    ExitUsage = 1,
    ExitBadInput = 2,
    ExitCannotWrite = 3,
    ExitSomeFlightsFailed = 4 // a campaign: some flights failed (their rows say why), the rest written
};

struct CommandLine
{
    bool headless = false;
    bool demo = false;
    QString language; // --lang; empty: $SKYTRACE_LANG, else the system locale
    bool help = false;
    bool version = false;
    QString project;
    QString outDir;
    QStringList formats { QStringLiteral("png"), QStringLiteral("pdf"), QStringLiteral("svg") };
    QSizeF sizeInches { 7.16, 4.0 }; // IEEE double column
    int dpi = 300;
    bool timings = false; // --timings: stage times on stdout and in report.json ("timings")
    bool strategies = false; // --strategies: strategies.csv/.md/.tex (analysis/strategies.h)
    QString campaign; // --campaign: a *.skytrace-campaign.json or a folder of flights
    int jobs = 0; // --jobs: flights analysed at a time (0: not given, one per processor core)
    int shardIndex = 0, shardCount = 0; // --shard i/N (1 ≤ i ≤ N); 0/0: the whole campaign
    QStringList mergeCampaign; // --merge-campaign D1 D2 …: shard output folders (or their shard files)
    QString helpText;
    QString error; // set when the arguments are wrong
};

CommandLine parseCommandLine(const QStringList &arguments);

} // namespace skytrace
