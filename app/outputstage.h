#pragma once

// The outputs of one headless run are written into a hidden staging folder and put in place only
// when all of them were written (DESIGN §9, issue #29): nothing in --out changes before then, and a
// failing or killed run leaves --out as it was.
// - A new --out is the staging folder beside it (".<name>.skytrace-staging-<pid>-XXXXXX") renamed
//   into place: it appears complete or not at all.
// - An existing --out is never replaced, listed-and-swapped or re-created: its owner, group, mode
//   and ACLs, a shell that stands in it and the files other programs write into it meanwhile are not
//   touched. The staging folder is made inside it (".skytrace-staging-<pid>-XXXXXX") and each output
//   renamed over its name (each file atomic; the set in one short loop of renames at the end).
// - Only files this program wrote are removed: the outputs of an earlier run that this run does not
//   write again (a format no longer asked for, pages the segment grid no longer has) are removed when
//   the manifest (".skytrace-outputs.json", written with every run) lists them and they are still the
//   very file it wrote (device, inode, size and modification time). Anything else — files and
//   folders that merely look like outputs, outputs of older versions, files edited since — stays.
// - An output that would replace one of the run's own inputs, or a folder, refuses the run (exit 3):
//   by name before any work (prepare), by inode just before the renames (commit).
// - SIGTERM, SIGINT and SIGHUP remove the staging folder before the process ends; staging folders
//   of runs that were killed otherwise (their process is gone) are removed by the next run into the
//   same --out.

#include "util/expected.h"

#include <QString>
#include <QStringList>

#include <sys/types.h>

#include <vector>

namespace skytrace {

class OutputStage
{
public:
    // An input of the run that an output must never replace.
    struct Input
    {
        QString role; // "project", "truth", … as the message names it
        QString path;
    };

    explicit OutputStage(const QString &outDir);
    ~OutputStage(); // removes the staging folder unless committed
    OutputStage(const OutputStage &) = delete;
    OutputStage &operator=(const OutputStage &) = delete;

    // Before any work, nothing created: resolves --out through symbolic links (a dangling link or a
    // loop is an Error), refuses a --out that is a file and an input that an output could replace.
    // `notes` gets one line when --out is a symbolic link (where the outputs go).
    Status prepare(const std::vector<Input> &inputs, QStringList *notes = nullptr);
    // Creates the staging folder (after removing those of killed runs); an Error (exit 3) names --out.
    Status open(QStringList *notes = nullptr);
    const QString &path() const { return m_stage; }
    const QString &outPath() const { return m_out; }

    // An error about a staged file names the file as it would be in --out.
    Error named(Error e) const;

    // Puts the staged files (names, relative to the staging folder) in place and removes this
    // program's stale outputs (see above). Warnings go to *warnings.
    Status commit(const QStringList &names, QStringList *warnings = nullptr);

    // report.json, points.csv, the tables, the tracks, and <figure>[-<page>].<png|pdf|svg>.
    static bool isRunOutputName(const QString &name);
    static QString manifestName();

    struct Identity
    {
        dev_t dev = 0;
        ino_t ino = 0;
        off_t size = 0;
        qint64 mtimeNs = 0;
        friend bool operator==(const Identity &, const Identity &) = default;
    };

private:
    struct Entry
    {
        QString name;
        Identity id;
    };
    struct InputId
    {
        QString role, path;
        dev_t dev = 0;
        ino_t ino = 0;
    };

    Status commitInto(const QStringList &names, QStringList *warnings);
    Status checkTargets(const QStringList &names) const;
    std::vector<Entry> readManifest() const;
    Status writeManifest(const QString &folder, const std::vector<Entry> &entries) const;
    void removeStaleStagingFolders(QStringList *notes) const;
    void disarm();

    QString m_given; // --out as given
    QString m_out; // absolute, symbolic links resolved
    bool m_fresh = true; // --out did not exist when the staging folder was made
    QString m_stage; // the staging folder, empty before open()
    std::vector<InputId> m_inputs;
};

} // namespace skytrace
