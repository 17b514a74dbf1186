#include "helpdialogs.h"

#include "skytrace_version.h"

#include <QAction>
#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QKeySequence>
#include <QMessageBox>
#include <QTextBrowser>
#include <QVBoxLayout>
#include <QWidget>

#include <algorithm>

namespace skytrace {

namespace {

class HelpDialogs
{
    Q_DECLARE_TR_FUNCTIONS(HelpDialogs)
};

QString row(const QString &keys, const QString &what)
{
    return QStringLiteral("<tr><td style='padding-right:16px'><b>%1</b></td><td>%2</td></tr>")
        .arg(keys.toHtmlEscaped(), what.toHtmlEscaped());
}

} // namespace

QString keyboardShortcutsText(const QWidget *window)
{
    QStringList rows;
    QList<QAction *> actions = window->findChildren<QAction *>();
    std::stable_sort(actions.begin(), actions.end(),
        [](const QAction *a, const QAction *b) { return a->text() < b->text(); });
    QStringList seen;
    for (const QAction *action : actions) {
        if (action->shortcut().isEmpty())
            continue;
        const QString keys = action->shortcut().toString(QKeySequence::NativeText);
        const QString text = action->text().remove(QLatin1Char('&')).remove(QStringLiteral("…"));
        if (seen.contains(keys + text))
            continue;
        seen << keys + text;
        rows << row(keys, text);
    }
    QString html = HelpDialogs::tr("<h3>Application</h3>") + QStringLiteral("<table>") + rows.join(QString())
        + QStringLiteral("</table>");
    html += HelpDialogs::tr("<h3>Timeline</h3>") + QStringLiteral("<table>")
        + row(HelpDialogs::tr("Click"), HelpDialogs::tr("Select the segment and the nearest point"))
        + row(HelpDialogs::tr("Double-click, S"), HelpDialogs::tr("Split the segment at the pointer"))
        + row(HelpDialogs::tr("Drag a boundary"), HelpDialogs::tr("Move it"))
        + row(HelpDialogs::tr("Drag"), HelpDialogs::tr("Select a time span"))
        + row(
            HelpDialogs::tr("Right-click"), HelpDialogs::tr("Model, exclude, split, merge, delete, renumber"))
        + QStringLiteral("</table>");
    html += HelpDialogs::tr("<h3>Plots (trajectory, timeline, CDF)</h3>") + QStringLiteral("<table>")
        + row(HelpDialogs::tr("Wheel"),
            HelpDialogs::tr("Zoom (the timeline along time, the CDF along the error)"))
        + row(HelpDialogs::tr("Ctrl+drag"), HelpDialogs::tr("Zoom to a box"))
        + row(HelpDialogs::tr("Drag, Shift+drag on the timeline"), HelpDialogs::tr("Pan"))
        + row(HelpDialogs::tr("Home, double-click on empty space"), HelpDialogs::tr("Show everything"))
        + QStringLiteral("</table>");
    html += HelpDialogs::tr("<h3>Fields and tables</h3>") + QStringLiteral("<table>")
        + row(HelpDialogs::tr("Enter, Tab"), HelpDialogs::tr("Commit the field (one undo step)"))
        + row(HelpDialogs::tr("Escape"), HelpDialogs::tr("Discard the typing and leave the field"))
        + row(HelpDialogs::tr("F2, double-click"), HelpDialogs::tr("Edit a segment's cell"))
        + row(HelpDialogs::tr("Delete"), HelpDialogs::tr("Delete the selected segment"))
        + row(HelpDialogs::tr("Escape (Segments table)"), HelpDialogs::tr("Clear the selection"))
        + QStringLiteral("</table>");
    return html;
}

void showKeyboardShortcuts(QWidget *window)
{
    QDialog dialog(window);
    dialog.setWindowTitle(HelpDialogs::tr("Keyboard Shortcuts"));
    auto *text = new QTextBrowser(&dialog);
    text->setHtml(keyboardShortcutsText(window));
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, &dialog);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    auto *layout = new QVBoxLayout(&dialog);
    layout->addWidget(text);
    layout->addWidget(buttons);
    dialog.resize(560, 620);
    dialog.exec();
}

void showAbout(QWidget *window)
{
    QMessageBox::about(window, HelpDialogs::tr("About Skytrace"),
        HelpDialogs::tr(
            "<h3>Skytrace %1</h3><p>A workbench for passive-RF UAV localization experiments: truth "
            "against RF estimates in a local metric frame, cleaning, a per-segment EKF and the figures "
            "and tables of a paper.</p><p>If it helps your research, cite U. Bhattacherjee et al., "
            "<i>Experimental Study of Outdoor UAV Localization and Tracking using Passive RF Sensing</i>, "
            "and \"Skytrace: a workbench for passive-RF UAV localization experiments, version %1\".</p>")
            .arg(QStringLiteral(SKYTRACE_VERSION)));
}

} // namespace skytrace
