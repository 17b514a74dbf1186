#include "io/mappedfile.h"

#include "io/inputfile.h"

namespace skytrace {

Status MappedFile::open(const QString &path)
{
    if (Status s = checkInputFile(path); !s)
        return s;
    m_file.setFileName(path);
    if (!m_file.open(QIODevice::ReadOnly))
        return makeError(QStringLiteral("cannot open: %1").arg(m_file.errorString()), path);
    if (m_file.size() == 0)
        return makeError(QStringLiteral("the file is empty"), path);
    if (uchar *map = m_file.map(0, m_file.size())) {
        m_bytes = { map, std::size_t(m_file.size()) };
        return Ok {};
    }
    m_copy = m_file.readAll();
    m_bytes = { reinterpret_cast<const std::uint8_t *>(m_copy.constData()), std::size_t(m_copy.size()) };
    return Ok {};
}

} // namespace skytrace
