#pragma once

// The mechanism behind the project file's sections (projectsections.cpp; project.cpp only parses the
// JSON and checks the version). A section is a table of its keys: each row names one key once, with
// how it is read into the section's struct and how it is written from it. The one table drives
// reading (in the table's order: the Reader keeps the first failure, so the order decides which one
// is reported), writing (QJsonObject sorts keys, so the order does not matter there) and the unknown
// keys that are kept (every key of the file's object that the table does not name).
// Defaults are the structs' own: a section is read into a default-constructed struct and a key's
// reader falls back to the member's current value when the key is absent.

#include "util/expected.h"

#include <QDir>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>

#include <optional>
#include <span>
#include <type_traits>

namespace skytrace::projectfile {

// Reading helpers: every failure names the key path so that the user can find it in the file. The
// first failure is kept and reading goes on (with the fallback), so that one pass reads a file.
class Reader
{
public:
    explicit Reader(QString file);
    const std::optional<Error> &error() const { return m_error; }
    void fail(const QString &message);

    double number(const QJsonObject &o, const QString &key, const QString &path, double fallback);
    // A number within [lo, hi] (NaN and ±inf are never within); else a failure naming the key.
    double bounded(const QJsonObject &o, const QString &key, const QString &path, double fallback, double lo,
        double hi, const QString &what);
    // An integer within [lo, hi]: never casts a fraction or a huge value to int (undefined behaviour).
    int integer(const QJsonObject &o, const QString &key, const QString &path, int fallback, int lo, int hi);
    QString string(const QJsonObject &o, const QString &key, const QString &path, const QString &fallback);
    bool boolean(const QJsonObject &o, const QString &key, const QString &path, bool fallback);
    QJsonObject object(const QJsonObject &o, const QString &key, const QString &path);

private:
    QString m_file;
    std::optional<Error> m_error;
};

// One key of a section being read: the Reader's helpers bound to the section's object, the key and
// the section's path ("filter.gating"; empty at the top level), so that a row says only what it reads.
class KeyReader
{
public:
    KeyReader(Reader &reader, const QJsonObject &section, QString path, const char *key, const QDir &base);

    Reader &reader() const { return m_reader; }
    const QJsonObject &section() const { return m_section; }
    const QString &path() const { return m_path; }
    const QString &key() const { return m_key; }
    QString where() const; // "<path>.<key>" (the key alone at the top level): the path of a sub-section
    const QDir &base() const { return m_base; } // the project file's folder
    bool present() const { return m_section.contains(m_key); }
    QJsonValue value() const { return m_section.value(m_key); }
    void fail(const QString &message) const { m_reader.fail(message); }

    double number(double fallback) const;
    double bounded(double fallback, double lo, double hi, const QString &what) const;
    int integer(int fallback, int lo, int hi) const;
    QString string(const QString &fallback) const;
    bool boolean(bool fallback) const;
    QJsonObject object() const;

private:
    Reader &m_reader;
    const QJsonObject &m_section;
    QString m_path;
    QString m_key;
    const QDir &m_base;
};

// One key of a section being written.
class KeyWriter
{
public:
    KeyWriter(QJsonObject &section, const char *key, const QDir &base)
        : m_section(section)
        , m_key(QLatin1String(key))
        , m_base(base)
    { }
    void put(const QJsonValue &value) { m_section.insert(m_key, value); }
    const QDir &base() const { return m_base; }

private:
    QJsonObject &m_section;
    QString m_key;
    const QDir &m_base;
};

// A row of a section's table. A row without a name is a check of the keys above it: it runs in its
// place while reading and writes nothing. `write` may write nothing (a value written only when it is
// not the default).
template<typename S>
struct Key
{
    const char *name;
    void (*read)(const KeyReader &in, S &section);
    void (*write)(KeyWriter &out, const S &section);
};

template<typename S>
using Keys = std::span<const Key<S>>;

template<typename S>
constexpr Key<S> check(void (*run)(const KeyReader &in, S &section))
{
    return { nullptr, run, nullptr };
}

template<typename M>
struct MemberOf;
template<typename S, typename T>
struct MemberOf<T S::*>
{
    using Section = S;
    using Type = T;
};

// The row of a plain key, always written: a number, a flag or a string, read into the member `M`
// with its value as the fallback (`plain<&GatingOptions::probability>("probability")`).
template<auto M>
constexpr Key<typename MemberOf<decltype(M)>::Section> plain(const char *name)
{
    using S = typename MemberOf<decltype(M)>::Section;
    using T = typename MemberOf<decltype(M)>::Type;
    static_assert(std::is_same_v<T, double> || std::is_same_v<T, bool> || std::is_same_v<T, QString>);
    return { name,
        [](const KeyReader &in, S &s) {
            if constexpr (std::is_same_v<T, double>)
                s.*M = in.number(s.*M);
            else if constexpr (std::is_same_v<T, bool>)
                s.*M = in.boolean(s.*M);
            else
                s.*M = in.string(s.*M);
        },
        [](KeyWriter &out, const S &s) { out.put(s.*M); } };
}

// Reads the table's keys from `object` into `section`; returns the keys it does not name.
template<typename S>
QJsonObject readKeys(
    Reader &r, const QJsonObject &object, const QString &path, const QDir &base, Keys<S> keys, S &section)
{
    QJsonObject unknown = object;
    for (const Key<S> &k : keys) {
        k.read(KeyReader(r, object, path, k.name, base), section);
        if (k.name)
            unknown.remove(QLatin1String(k.name));
    }
    return unknown;
}

// The section's object: its unknown keys, and the table's keys written over them.
template<typename S>
QJsonObject writeKeys(Keys<S> keys, const S &section, QJsonObject unknown, const QDir &base)
{
    for (const Key<S> &k : keys) {
        if (!k.write)
            continue;
        KeyWriter out(unknown, k.name, base);
        k.write(out, section);
    }
    return unknown;
}

// A key whose value is an object with a table of its own (a sub-section): its unknown keys returned.
template<typename S>
QJsonObject readObject(const KeyReader &in, Keys<S> keys, S &section)
{
    return readKeys(in.reader(), in.object(), in.where(), in.base(), keys, section);
}

template<typename S>
void writeObject(KeyWriter &out, Keys<S> keys, const S &section, QJsonObject unknown = {})
{
    out.put(writeKeys(keys, section, std::move(unknown), out.base()));
}

} // namespace skytrace::projectfile
