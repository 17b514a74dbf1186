#include "io/rowproblem.h"

#include "util/oneline.h"

#include <algorithm>

namespace skytrace {

namespace {

QString detail(RowProblem problem, const RowFacts &f)
{
    switch (problem) {
    case RowProblem::RaggedRow:
        return QStringLiteral("%1 fields, the header has %2").arg(f.count).arg(f.expected);
    case RowProblem::MissingValue:
        return QStringLiteral("%1 is empty").arg(f.field);
    case RowProblem::BadNumber:
        return QStringLiteral("%1 \"%2\" is not a number").arg(f.field, excerpt(f.value));
    case RowProblem::BadCoordinates:
        return QStringLiteral("coordinates \"%1\" are not %2").arg(excerpt(f.value.simplified()), f.field);
    case RowProblem::CoordinatesNotNumbers:
        return QStringLiteral("coordinates are not numbers");
    case RowProblem::BadGeometry:
        return f.value;
    case RowProblem::LatitudeOutOfRange:
        return QStringLiteral("%1 is not in [-90, 90]").arg(f.number);
    case RowProblem::LongitudeOutOfRange:
        return QStringLiteral("%1 is not in [-180, 180]").arg(f.number);
    case RowProblem::BadTime:
        return QStringLiteral("%1 \"%2\" does not parse as a time (format %3)")
            .arg(f.field, excerpt(f.value), f.format);
    case RowProblem::TimeInDstGap:
        return QStringLiteral("%1 \"%2\" does not exist in %3 (the clocks skip it)")
            .arg(f.field, excerpt(f.value), oneLine(f.zone, 60));
    case RowProblem::TimeOutOfRange:
        return QStringLiteral("the time is not between 1900-01-01 and 2099-12-31 UTC");
    case RowProblem::BadUncertainty:
        return QStringLiteral("the uncertainty %1 m is not a length ≥ 0").arg(f.number);
    case RowProblem::BadSensorCount:
        return QStringLiteral("%1 %2 is not a number of sensors").arg(f.field).arg(f.number);
    }
    return {};
}

} // namespace

QString RowPlace::name() const
{
    return featureNumber > 0 ? QStringLiteral("feature %1").arg(featureNumber)
                             : QStringLiteral("line %1").arg(line);
}

QString RowFacts::cellText(std::string_view cell)
{
    return QString::fromUtf8(cell.data(), qsizetype(std::min<size_t>(cell.size(), 400)));
}

QString rowProblemReason(RowProblem problem)
{
    switch (problem) {
    case RowProblem::RaggedRow:
        return QStringLiteral("ragged row");
    case RowProblem::MissingValue:
        return QStringLiteral("missing value");
    case RowProblem::BadNumber:
    case RowProblem::BadCoordinates:
    case RowProblem::CoordinatesNotNumbers:
        return QStringLiteral("bad number");
    case RowProblem::BadGeometry:
        return QStringLiteral("bad geometry");
    case RowProblem::LatitudeOutOfRange:
        return QStringLiteral("latitude out of range");
    case RowProblem::LongitudeOutOfRange:
        return QStringLiteral("longitude out of range");
    case RowProblem::BadTime:
        return QStringLiteral("bad time");
    case RowProblem::TimeInDstGap:
        return QStringLiteral("local time in a daylight-saving gap");
    case RowProblem::TimeOutOfRange:
        return QStringLiteral("time out of range");
    case RowProblem::BadUncertainty:
        return QStringLiteral("bad uncertainty");
    case RowProblem::BadSensorCount:
        return QStringLiteral("bad sensor count");
    }
    return {};
}

QString rowProblemText(RowProblem problem, const RowPlace &place, const RowFacts &facts)
{
    const QString where
        = place.featureNumber > 0 ? QStringLiteral("feature %1: ").arg(place.featureNumber) : QString();
    return rowProblemReason(problem) + QStringLiteral(": ") + where + detail(problem, facts);
}

} // namespace skytrace
