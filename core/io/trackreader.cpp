#include "io/trackreader.h"

#include "io/inputfile.h"
#include "io/readerregistry.h"

#include <QFileInfo>

namespace skytrace {

QString inputRoleName(InputRole role)
{
    switch (role) {
    case InputRole::Truth:
        return QStringLiteral("truth");
    case InputRole::Estimates:
        return QStringLiteral("estimates");
    case InputRole::Sensors:
        return QStringLiteral("sensors");
    }
    return {};
}

Expected<QString> resolveInputFormat(const QString &path, const QString &format)
{
    const QString f = format.trimmed().toLower();
    if (!f.isEmpty() && f != QLatin1String("auto")) {
        if (const ReaderInfo *reader = readerForFormat(f))
            return QString::fromLatin1(reader->format);
        return makeError(
            QStringLiteral("unknown format \"%1\" (use auto, %2)").arg(format, readerFormatNames()), path);
    }
    if (const ReaderInfo *reader = readerForPath(path))
        return QString::fromLatin1(reader->format);
    return makeError(
        QStringLiteral("cannot tell the format from the extension \".%1\"; set format to one of: %2")
            .arg(QFileInfo(path).suffix().toLower(), readerFormatNames()),
        path);
}

namespace {

// The checked file and its reader, with ReadOptions::format set to the reader's own name.
struct ResolvedInput
{
    const ReaderInfo *reader = nullptr;
    ReadOptions options;
};

Expected<ResolvedInput> resolveInput(const QString &path, const ReadOptions &options)
{
    if (Status s = checkInputFile(path); !s)
        return s.error();
    const auto format = resolveInputFormat(path, options.format);
    if (!format)
        return format.error();
    ResolvedInput in { readerForFormat(*format), options };
    in.options.format = *format;
    return in;
}

} // namespace

Expected<Track> readTrack(const QString &path, InputRole role, const ReadOptions &options, ReadReport *report)
{
    const auto in = resolveInput(path, options);
    if (!in)
        return in.error();
    return in->reader->readTrack(path, role, in->options, report);
}

Expected<std::vector<Sensor>> readSensors(const QString &path, const ReadOptions &options, ReadReport *report)
{
    const auto in = resolveInput(path, options);
    if (!in)
        return in.error();
    return in->reader->readSensors(path, in->options, report);
}

Expected<CsvPreview> previewCsv(const QString &path, int maxRows, InputRole role, const ReadOptions &options)
{
    return CsvTrackReader::preview(path, maxRows, role, options);
}

} // namespace skytrace
