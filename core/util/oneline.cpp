#include "util/oneline.h"

namespace skytrace {

namespace {

bool needsEscape(char32_t c) noexcept
{
    return c < 0x20 || (c >= 0x7f && c < 0xa0) || c == 0x2028 || c == 0x2029;
}

void appendEscaped(QString &out, char32_t c)
{
    switch (c) {
    case '\n':
        out += QLatin1String("\\n");
        return;
    case '\r':
        out += QLatin1String("\\r");
        return;
    case '\t':
        out += QLatin1String("\\t");
        return;
    default:
        break;
    }
    if (c < 0x100)
        out += QStringLiteral("\\x%1").arg(uint(c), 2, 16, QLatin1Char('0'));
    else
        out += QStringLiteral("\\u%1").arg(uint(c), 4, 16, QLatin1Char('0'));
}

// A cut position at most `at` that does not split a surrogate pair.
qsizetype safeCut(QStringView text, qsizetype at)
{
    if (at > 0 && at < text.size() && text[at - 1].isHighSurrogate() && text[at].isLowSurrogate())
        --at;
    return at;
}

} // namespace

QString escapeControlCharacters(QStringView text)
{
    qsizetype i = 0;
    const qsizetype n = text.size();
    // The common case: nothing to escape, no copy of the characters one by one.
    for (; i < n; ++i) {
        const QChar c = text[i];
        if (needsEscape(c.unicode()) || c.isSurrogate())
            break;
    }
    if (i == n)
        return text.toString();
    QString out = text.left(i).toString();
    out.reserve(n + 16);
    for (; i < n; ++i) {
        const QChar c = text[i];
        if (c.isHighSurrogate() && i + 1 < n && text[i + 1].isLowSurrogate()) {
            out += c;
            out += text[++i];
        } else if (c.isSurrogate() || needsEscape(c.unicode())) {
            appendEscaped(out, c.unicode());
        } else {
            out += c;
        }
    }
    return out;
}

QString oneLine(QStringView text, qsizetype maxChars)
{
    // Escaping at most quadruples a character: escape only what can be shown.
    QString out = escapeControlCharacters(text.left(safeCut(text, std::min(text.size(), maxChars + 1))));
    if (out.size() <= maxChars && text.size() <= maxChars)
        return out;
    const qsizetype keep = safeCut(out, std::max<qsizetype>(0, maxChars - 1));
    return out.left(keep) + QChar(0x2026);
}

QString oneLineKeepEnd(QStringView text, qsizetype maxChars)
{
    // Escaping at most quadruples a character: only both ends of a huge text can be shown.
    QString ends;
    if (text.size() > 4 * maxChars) {
        ends = text.left(2 * maxChars).toString();
        ends.append(text.right(2 * maxChars));
    }
    const QString escaped = escapeControlCharacters(ends.isEmpty() ? text : QStringView(ends));
    if (escaped.size() <= maxChars && ends.isEmpty())
        return escaped;
    const qsizetype head = safeCut(escaped, (maxChars - 1) / 3);
    qsizetype tail = escaped.size() - (maxChars - 1 - head);
    if (tail < escaped.size() && escaped[tail].isLowSurrogate())
        ++tail;
    return escaped.left(head) + QChar(0x2026) + escaped.mid(tail);
}

QString excerpt(QStringView text, qsizetype maxChars) { return oneLine(text.trimmed(), maxChars); }

QString excerptList(const QStringList &names, qsizetype maxChars)
{
    QString out;
    for (qsizetype i = 0; i < names.size(); ++i) {
        const QString name = excerpt(names[i]);
        if (i > 0 && out.size() + 2 + name.size() > maxChars)
            return out + QStringLiteral(", … (%1 more)").arg(names.size() - i);
        if (i > 0)
            out += QStringLiteral(", ");
        out += name;
    }
    return out;
}

} // namespace skytrace
