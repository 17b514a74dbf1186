#pragma once

// The user interface in the user's language: Skytrace's own strings (translations/skytrace_<lang>.ts,
// compiled into the binary under :/i18n) and Qt's (standard dialogs, "Undo %1"), from the system
// locale or an explicit choice (--lang, SKYTRACE_LANG). English is the source language and needs no
// file.

#include <QLocale>
#include <QStringList>

class QCoreApplication;

namespace skytrace {

// Languages with a compiled translation, as locale names ("de", "zh_CN").
QStringList availableTranslations();

// Installs the translators for `locale` on the application (they are parented to it); replaces any
// installed earlier by this function. Returns true if Skytrace's own translation was found (English
// and unknown languages return false and leave the source strings).
bool installTranslations(QCoreApplication *app, const QLocale &locale);

} // namespace skytrace
