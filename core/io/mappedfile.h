#pragma once

// The bytes of a binary input file (the flight-log readers: ulogreader, dataflashreader,
// tlogreader), mapped, or read whole when the file cannot be mapped, for as long as it lives.
// open() checks the file as every reader does (io/inputfile.h) and refuses an empty one; its
// Errors name the file.

#include "util/expected.h"

#include <QByteArray>
#include <QFile>
#include <QString>

#include <cstdint>
#include <span>

namespace skytrace {

class MappedFile
{
public:
    Status open(const QString &path);
    std::span<const std::uint8_t> bytes() const noexcept { return m_bytes; }

private:
    QFile m_file;
    QByteArray m_copy;
    std::span<const std::uint8_t> m_bytes;
};

} // namespace skytrace
