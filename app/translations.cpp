#include "translations.h"

#include <QCoreApplication>
#include <QDir>
#include <QLibraryInfo>
#include <QPointer>
#include <QTranslator>

namespace skytrace {

namespace {

const QString kResourceDir = QStringLiteral(":/i18n");

QList<QPointer<QTranslator>> &installed()
{
    static QList<QPointer<QTranslator>> translators;
    return translators;
}

} // namespace

QStringList availableTranslations()
{
    QStringList names;
    const QStringList files = QDir(kResourceDir).entryList({ QStringLiteral("skytrace_*.qm") }, QDir::Files);
    for (const QString &file : files)
        names << file.mid(9, file.size() - 9 - 3); // "skytrace_" … ".qm"
    return names;
}

bool installTranslations(QCoreApplication *app, const QLocale &locale)
{
    for (const QPointer<QTranslator> &t : std::as_const(installed()))
        if (t) {
            QCoreApplication::removeTranslator(t);
            delete t;
        }
    installed().clear();

    auto *own = new QTranslator(app);
    const bool found = own->load(locale, QStringLiteral("skytrace"), QStringLiteral("_"), kResourceDir);
    if (found) {
        QCoreApplication::installTranslator(own);
        installed() << own;
    } else {
        delete own;
    }
    // Qt's own strings (file dialogs, message box buttons, the undo stack's "Undo %1").
    auto *qt = new QTranslator(app);
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
            QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        QCoreApplication::installTranslator(qt);
        installed() << qt;
    } else {
        delete qt;
    }
    return found;
}

} // namespace skytrace
