#pragma once

// The demo experiment copied into a temporary folder (real files: the tests may change or remove
// them), with helpers to write a project file beside it.

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <QTemporaryDir>

namespace skytrace::test {

inline QString sourceDemoDir() { return QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo"); }

// Copies the demo's project file and inputs into `dir`; returns the copied project file, or an
// empty string on failure.
inline QString copyDemo(const QTemporaryDir &dir)
{
    const QStringList files { QStringLiteral("demo.skytrace.json"), QStringLiteral("truth.csv"),
        QStringLiteral("estimates.csv"), QStringLiteral("sensors.csv") };
    for (const QString &name : files)
        if (!QFile::copy(sourceDemoDir() + QLatin1Char('/') + name, dir.filePath(name)))
            return {};
    return dir.filePath(QStringLiteral("demo.skytrace.json"));
}

// The demo project's JSON with the top-level keys of `changes` replaced.
inline QJsonObject demoJson(const QJsonObject &changes = {})
{
    QFile demo(sourceDemoDir() + QStringLiteral("/demo.skytrace.json"));
    if (!demo.open(QIODevice::ReadOnly))
        return {};
    QJsonObject json = QJsonDocument::fromJson(demo.readAll()).object();
    for (auto it = changes.begin(); it != changes.end(); ++it)
        json[it.key()] = it.value();
    return json;
}

inline QString writeProject(const QTemporaryDir &dir, const QString &name, const QJsonObject &json)
{
    QFile file(dir.filePath(name));
    if (!file.open(QIODevice::WriteOnly) || file.write(QJsonDocument(json).toJson()) < 0)
        return {};
    return file.fileName();
}

} // namespace skytrace::test
