#pragma once

// Shared by the libFuzzer harnesses: the checks every reader's result must pass on any input, and
// a device that hands its data out in small pieces. A failed check aborts, which libFuzzer reports
// as a crash with the input that caused it.

#include "util/expected.h"

#include <QIODevice>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>

namespace skytrace::fuzz {

[[noreturn]] inline void fail(const char *what, const QString &detail = {})
{
    std::fprintf(stderr, "fuzz check failed: %s %s\n", what, detail.toUtf8().constData());
    std::abort();
}

inline void check(bool ok, const char *what, const QString &detail = {})
{
    if (!ok)
        fail(what, detail);
}

// DESIGN §9: an error is one line of at most kMaxMessageChars characters, without control
// characters, whatever the input held.
inline void checkError(const Error &e)
{
    const QString line = e.toString();
    check(!line.isEmpty(), "empty error message");
    check(line.size() <= kMaxMessageChars, "error longer than kMaxMessageChars:", line.left(400));
    for (const QChar c : line)
        check(c.unicode() >= 0x20 && c.unicode() != 0x7f && !(c.unicode() >= 0x80 && c.unicode() < 0xa0)
                && c.unicode() != 0x2028 && c.unicode() != 0x2029,
            "control character in an error:", line.left(400));
}

// A sequential device over a byte array that returns at most `chunk` bytes per read once past
// `fullUntil` (before it, whole requests), so that a reader's blocks end at every possible offset.
class ChunkedDevice : public QIODevice
{
public:
    ChunkedDevice(QByteArray data, qint64 fullUntil, qint64 chunk)
        : m_data(std::move(data))
        , m_fullUntil(fullUntil)
        , m_chunk(std::max<qint64>(chunk, 1))
    {
        open(QIODevice::ReadOnly | QIODevice::Unbuffered);
    }
    bool isSequential() const override { return true; }
    qint64 reads() const { return m_reads; }

protected:
    qint64 readData(char *data, qint64 maxSize) override
    {
        ++m_reads;
        const qint64 left = m_data.size() - m_pos;
        qint64 n = std::min(maxSize, left);
        if (m_pos >= m_fullUntil)
            n = std::min(n, m_chunk);
        else
            n = std::min(n, m_fullUntil - m_pos);
        std::memcpy(data, m_data.constData() + m_pos, size_t(n));
        m_pos += n;
        return n;
    }
    qint64 writeData(const char *, qint64) override { return -1; }

private:
    QByteArray m_data;
    qint64 m_pos = 0;
    qint64 m_fullUntil;
    qint64 m_chunk;
    qint64 m_reads = 0;
};

} // namespace skytrace::fuzz
