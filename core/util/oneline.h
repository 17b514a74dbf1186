#pragma once

// Text from files and project values on its way into a one-line message (Error::toString(), the
// headless run's stderr, the GUI's message boxes): control characters are escaped so that a quoted
// newline, NUL or escape sequence can never split the line or reach the terminal, and the length is
// bounded so that a 100 MB header is not echoed back.

#include <QString>
#include <QStringList>
#include <QStringView>

namespace skytrace {

// The longest line an Error prints (a file name and a message; DESIGN §9's "one line").
inline constexpr qsizetype kMaxMessageChars = 300;

// \n, \r, \t as those two-character escapes, other control characters (C0, DEL, C1, U+2028/2029)
// as \xNN or \uNNNN; lone surrogates as \uNNNN. Nothing else changes.
QString escapeControlCharacters(QStringView text);

// Escaped, then cut to at most maxChars characters, the cut marked with "…" (never inside a
// surrogate pair).
QString oneLine(QStringView text, qsizetype maxChars = kMaxMessageChars);

// The same for the middle of a long text: keeps its start and end ("/very/long/…/file.csv").
QString oneLineKeepEnd(QStringView text, qsizetype maxChars);

// A short excerpt of file content for a message: trimmed, escaped, at most maxChars characters.
QString excerpt(QStringView text, qsizetype maxChars = 40);

// Names joined with ", " as excerpts, stopping before maxChars with "… (N more)": the header of a
// file with 10⁶ columns is not echoed in full.
QString excerptList(const QStringList &names, qsizetype maxChars = 160);

} // namespace skytrace
