#pragma once

// Why a reader skips a row (DESIGN §2): one enumerator per kind of problem, and the one place
// where its text is made — the reason it is counted under (ReadReport::skippedByReason, "bad time")
// and the detail the message adds ("time \"x\" does not parse as a time (format iso)"). Several
// problems may share a reason (a bad cell, a bad coordinate tuple and coordinates that are not
// numbers are all "bad number"). The readers say what they found in a RowFacts; where the row is
// (a line, or a feature number for formats without lines) is a RowPlace.

#include <QString>

#include <string_view>

namespace skytrace {

enum class RowProblem
{
    RaggedRow, // count fields, the header has expected
    MissingValue, // field is empty
    BadNumber, // field "value" is not a number
    BadCoordinates, // coordinates "value" are not `field` (the expected form, "lon lat [alt]")
    CoordinatesNotNumbers, // a geometry's coordinates are NaN or infinite
    BadGeometry, // value says what (no geometry, not a point, cannot be transformed)
    LatitudeOutOfRange, // number
    LongitudeOutOfRange, // number
    BadTime, // field "value" in format
    TimeInDstGap, // field "value" in zone
    TimeOutOfRange, // outside 1900–2099 (int64 ns would overflow beyond)
    BadUncertainty, // number (metres)
    BadSensorCount, // field number
};

// Where a row is: a line of a text file, or the 1-based feature number of a format without lines
// (OGR), which the detail then starts with ("feature 12: ") while the message has no line.
struct RowPlace
{
    RowPlace() = default;
    RowPlace(qint64 sourceLine) // implicit: a line is a place
        : line(sourceLine)
    { }
    static RowPlace feature(qint64 number)
    {
        RowPlace p;
        p.featureNumber = number;
        return p;
    }
    qint64 line = 0; // 0 when the row has none
    qint64 featureNumber = 0; // 0 = not a feature
    qint64 sourceLine() const noexcept { return featureNumber > 0 ? featureNumber : line; }
    QString name() const; // "line 3", "feature 12" (the day-rollover note)
};

// What a problem's text quotes; which members a problem uses is said at its enumerator.
struct RowFacts
{
    QString field {}; // a column, a field, "<when>"; for BadCoordinates the expected form
    QString value {}; // the text of the cell as read (quoted as an excerpt)
    QString format {}; // BadTime: the time format
    QString zone {}; // TimeInDstGap
    double number = 0; // the value of range problems
    qint64 count = 0; // RaggedRow: the fields of the row …
    qint64 expected = 0; // … and of the header

    // A cell as value: only the start of a huge cell is decoded (the message quotes 40 characters).
    static QString cellText(std::string_view cell);
};

// The reason a problem is counted under: "bad time", "latitude out of range", …
QString rowProblemReason(RowProblem problem);
// "reason: detail" for a problem at a place (the detail prefixed by "feature N: " for features).
QString rowProblemText(RowProblem problem, const RowPlace &place, const RowFacts &facts);

} // namespace skytrace
