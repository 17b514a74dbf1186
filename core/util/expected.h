#pragma once

// Error values for everything that reads user input. Errors are values, never exceptions across Qt
// boundaries (docs/CONVENTIONS.md): a function that can fail on input returns Expected<T>, and the Error
// names the file, the line (1-based, 0 = the file as a whole) and what is wrong.

#include "util/oneline.h"

#include <QString>

#include <cassert>
#include <optional>
#include <utility>
#include <variant>

namespace skytrace {

struct Error
{
    QString file; // path as the user gave it; empty when not about a file
    qint64 line = 0; // 1-based line number, 0 = not about one line
    QString message; // what is wrong, in words a user understands
    bool cancelled = false; // the user stopped the work (message "cancelled"): not a problem to show

    // "file:line: message" (parts omitted when unknown): the one line the headless run prints.
    // Always one line of at most kMaxMessageChars characters: control characters escaped, a long
    // path shortened in the middle, a long message cut (util/oneline.h), whatever the file held.
    QString toString() const
    {
        QString out;
        if (!file.isEmpty()) {
            out += oneLineKeepEnd(file, kMaxMessageChars / 2);
            if (line > 0)
                out += QLatin1Char(':') + QString::number(line);
            out += QStringLiteral(": ");
        }
        return out + oneLine(message, kMaxMessageChars - out.size());
    }
};

inline Error makeError(QString message, QString file = {}, qint64 line = 0)
{
    return Error { std::move(file), line, std::move(message) };
}

// What a read stopped through ProgressReporter::cancel() returns.
inline Error cancelledError(QString file = {})
{
    Error e { std::move(file), 0, QStringLiteral("cancelled") };
    e.cancelled = true;
    return e;
}

inline bool isCancelled(const Error &error) noexcept { return error.cancelled; }

// A value or an Error. Minimal on purpose: C++20 has no std::expected and clang 14 (fuzzers) cannot
// compile libstdc++'s C++23 one.
template<typename T>
class Expected
{
public:
    Expected(const T &value)
        : m_state(value)
    { }
    Expected(T &&value)
        : m_state(std::move(value))
    { }
    Expected(const Error &error)
        : m_state(error)
    { }
    Expected(Error &&error)
        : m_state(std::move(error))
    { }

    bool hasValue() const noexcept { return m_state.index() == 0; }
    explicit operator bool() const noexcept { return hasValue(); }

    T &value() &
    {
        assert(hasValue());
        return std::get<0>(m_state);
    }
    const T &value() const &
    {
        assert(hasValue());
        return std::get<0>(m_state);
    }
    T &&value() &&
    {
        assert(hasValue());
        return std::get<0>(std::move(m_state));
    }
    T *operator->() { return &value(); }
    const T *operator->() const { return &value(); }
    T &operator*() { return value(); }
    const T &operator*() const { return value(); }

    const Error &error() const
    {
        assert(!hasValue());
        return std::get<1>(m_state);
    }

private:
    std::variant<T, Error> m_state;
};

// For functions that return nothing on success.
struct Ok
{ };
using Status = Expected<Ok>;

} // namespace skytrace
