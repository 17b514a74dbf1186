#pragma once

// The outputs of one headless run are written into a hidden staging folder beside --out
// (".<name>.skytrace-staging-XXXXXX") and put in place only when all of them were written, so a
// full disk, a crash or a kill -9 never leaves a partial or mixed set (issue #14 item 7):
// - a new --out is the staging folder renamed: it appears complete or not at all;
// - an existing --out is swapped with the staging folder in one atomic renameat2(RENAME_EXCHANGE).
//   Before the swap the user's own files in --out (anything that is not a Skytrace output name,
//   isRunOutputName) are hard-linked into the staging folder and their own sub-folders are moved
//   back after it, so only Skytrace's outputs change; outputs of the previous run that this run
//   does not write again (a figure format no longer asked for, a page the segment grid no longer
//   has) are dropped rather than left beside the new ones. A kill between the swap and the
//   move-back leaves those sub-folders in the old folder, which then keeps the staging name.
// Where the swap cannot be made (a file system without RENAME_EXCHANGE, a --out that is a mount
// point or a symbolic link or holds the current folder, a parent folder that is not writable) the
// staging folder is made inside --out and the files are renamed one by one: each file is atomic,
// the set is not (documented in DESIGN §9).
// On failure the staging folder is removed and --out is untouched.

#include "util/expected.h"

#include <QString>
#include <QStringList>
#include <QTemporaryDir>

#include <optional>

namespace skytrace {

class OutputStage
{
public:
    explicit OutputStage(const QString &outDir);

    // Creates the staging folder; an Error (exit 3) names --out.
    Status open();
    QString path() const { return m_stage->path(); }
    const QString &outPath() const { return m_out; }
    // True when commit() will replace an existing --out in one step (not file by file).
    bool atomicSet() const { return m_fresh || !m_inside; }

    // An error about a staged file names the file as it would be in --out.
    Error named(Error e) const;

    // Puts the staged files (names, relative to the staging folder) in place (see above). Warnings
    // (a user sub-folder that could not be moved back, with where it is) go to *warnings.
    Status commit(const QStringList &names, QStringList *warnings = nullptr);

    // report.json, points.csv, the tables, the tracks, and <figure>[-<page>].<png|pdf|svg>.
    static bool isRunOutputName(const QString &name);

private:
    Status commitBySwap(const QStringList &names, QStringList *warnings);
    Status commitFileByFile(const QStringList &names);

    QString m_out;
    bool m_fresh = true; // --out did not exist
    bool m_inside = false; // the staging folder is inside --out (the file-by-file fallback)
    std::optional<QTemporaryDir> m_stage;
};

} // namespace skytrace
