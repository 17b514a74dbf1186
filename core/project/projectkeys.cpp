#include "project/projectkeys.h"

#include <cmath>

namespace skytrace::projectfile {

Reader::Reader(QString file)
    : m_file(std::move(file))
{ }

void Reader::fail(const QString &message)
{
    if (!m_error)
        m_error = makeError(message, m_file);
}

double Reader::number(const QJsonObject &o, const QString &key, const QString &path, double fallback)
{
    const QJsonValue v = o.value(key);
    if (v.isUndefined() || v.isNull())
        return fallback;
    if (!v.isDouble()) {
        fail(QStringLiteral("\"%1.%2\" must be a number").arg(path, key));
        return fallback;
    }
    return v.toDouble();
}

double Reader::bounded(const QJsonObject &o, const QString &key, const QString &path, double fallback,
    double lo, double hi, const QString &what)
{
    const double v = number(o, key, path, fallback);
    if (!(v >= lo && v <= hi))
        fail(QStringLiteral("\"%1.%2\" must be %3, got %4").arg(path, key, what, QString::number(v)));
    return v;
}

int Reader::integer(
    const QJsonObject &o, const QString &key, const QString &path, int fallback, int lo, int hi)
{
    const double v = number(o, key, path, fallback);
    if (!(v >= lo && v <= hi && v == std::floor(v))) {
        fail(QStringLiteral("\"%1.%2\" must be a whole number from %3 to %4, got %5")
                 .arg(path, key)
                 .arg(lo)
                 .arg(hi)
                 .arg(QString::number(v)));
        return fallback;
    }
    return int(v);
}

QString Reader::string(const QJsonObject &o, const QString &key, const QString &path, const QString &fallback)
{
    const QJsonValue v = o.value(key);
    if (v.isUndefined() || v.isNull())
        return fallback;
    if (!v.isString()) {
        fail(QStringLiteral("\"%1.%2\" must be a string").arg(path, key));
        return fallback;
    }
    return v.toString();
}

bool Reader::boolean(const QJsonObject &o, const QString &key, const QString &path, bool fallback)
{
    const QJsonValue v = o.value(key);
    if (v.isUndefined() || v.isNull())
        return fallback;
    if (!v.isBool()) {
        fail(QStringLiteral("\"%1.%2\" must be true or false").arg(path, key));
        return fallback;
    }
    return v.toBool();
}

QJsonObject Reader::object(const QJsonObject &o, const QString &key, const QString &path)
{
    const QJsonValue v = o.value(key);
    if (v.isUndefined() || v.isNull())
        return {};
    if (!v.isObject()) {
        fail(QStringLiteral("\"%1%2\" must be an object")
                 .arg(path.isEmpty() ? QString() : path + QLatin1Char('.'), key));
        return {};
    }
    return v.toObject();
}

KeyReader::KeyReader(
    Reader &reader, const QJsonObject &section, QString path, const char *key, const QDir &base)
    : m_reader(reader)
    , m_section(section)
    , m_path(std::move(path))
    , m_key(key ? QLatin1String(key) : QLatin1String())
    , m_base(base)
{ }

QString KeyReader::where() const { return m_path.isEmpty() ? m_key : m_path + QLatin1Char('.') + m_key; }

double KeyReader::number(double fallback) const
{
    return m_reader.number(m_section, m_key, m_path, fallback);
}

double KeyReader::bounded(double fallback, double lo, double hi, const QString &what) const
{
    return m_reader.bounded(m_section, m_key, m_path, fallback, lo, hi, what);
}

int KeyReader::integer(int fallback, int lo, int hi) const
{
    return m_reader.integer(m_section, m_key, m_path, fallback, lo, hi);
}

QString KeyReader::string(const QString &fallback) const
{
    return m_reader.string(m_section, m_key, m_path, fallback);
}

bool KeyReader::boolean(bool fallback) const { return m_reader.boolean(m_section, m_key, m_path, fallback); }

QJsonObject KeyReader::object() const { return m_reader.object(m_section, m_key, m_path); }

} // namespace skytrace::projectfile
