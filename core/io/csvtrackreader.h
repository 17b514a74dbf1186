#pragma once

// CsvTrackReader reads truth / estimate tracks and sensor lists from CSV/TSV (DESIGN §2) with
// the streaming CsvReader: the header is matched by ColumnMatcher (presets, explicit mapping),
// the time column by TimeParser (format detected from the first values or given), every row goes
// through the TrackAssembler's row policy (skip + count bad rows, reject the file when too many
// are bad).
// With a delimiter other than ',' a ',' inside a number is its decimal separator ("47,5").
// ReadOptions::progress hears the bytes consumed per 4 MiB block and can stop the read there.
// Stateless: each call opens, reads and closes the file. Errors name file, line and problem.

#include "data/track.h"
#include "io/readoptions.h"
#include "util/expected.h"

#include <QHash>
#include <QIODevice>
#include <QList>
#include <QString>
#include <QStringList>

#include <vector>

namespace skytrace {

// The first rows of a CSV as text, for the import dialog.
struct CsvPreview
{
    QChar delimiter;
    QStringList header;
    QList<QStringList> rows;
    QList<qint64> lines; // source line of each row
    QString preset; // detected preset, empty when the header matches none
    bool headerless = false; // the first row is data; `header` then holds ColumnMatcher::indexName(i)
    QHash<QString, QString> columns; // role → header column, as detected
    QString timeFormat; // detected time format name, empty when unknown
    // The zone its times without one are read in (ReadOptions::timezone, or the format's own for
    // "auto"); empty when its times are absolute (epoch, with a zone, DJI's UTC) or unknown.
    QString timezone;
    QString problem; // why detection failed (a missing column, ...), else empty
};

class CsvTrackReader
{
public:
    static Expected<Track> readTrack(
        const QString &path, InputRole role, const ReadOptions &options, ReadReport *report = nullptr);
    static Expected<std::vector<Sensor>> readSensors(
        const QString &path, const ReadOptions &options, ReadReport *report = nullptr);
    static Expected<CsvPreview> preview(const QString &path, int maxRows = 20,
        InputRole role = InputRole::Truth, const ReadOptions &options = {});

    // The same on an open device; `path` is only used in messages.
    static Expected<Track> readTrack(QIODevice *device, const QString &path, InputRole role,
        const ReadOptions &options, ReadReport *report = nullptr);
    static Expected<std::vector<Sensor>> readSensors(
        QIODevice *device, const QString &path, const ReadOptions &options, ReadReport *report = nullptr);
};

} // namespace skytrace
