#include "dialogs/loadprogress.h"

#include "document/document.h"

#include <QProgressBar>

#include <algorithm>
#include <cmath>

namespace skytrace {

LoadProgress::LoadProgress(Document *document, QWidget *parent)
    : QObject(parent)
    , m_document(document)
    , m_parent(parent)
{
    connect(document, &Document::loadStarted, this, &LoadProgress::started);
    connect(document, &Document::loadProgress, this, &LoadProgress::progressed);
    connect(document, &Document::loadSucceeded, this, &LoadProgress::ended);
    connect(document, &Document::loadFailed, this, &LoadProgress::ended);
    connect(document, &Document::loadCancelled, this, &LoadProgress::ended);
}

LoadProgress::~LoadProgress() { delete m_dialog; }

void LoadProgress::started(const QString &name)
{
    ended();
    m_name = name;
    m_stage.clear();
    // A new dialog per load: QProgressDialog shows itself minimumDuration after it is made (or
    // reset), even without progress (GDAL's own parse of a big file reports none).
    auto *dialog = new QProgressDialog(m_parent);
    dialog->setObjectName(QStringLiteral("loadProgressDialog"));
    dialog->setWindowTitle(tr("Loading"));
    dialog->setWindowModality(Qt::WindowModal);
    dialog->setLabelText(labelText(m_stage));
    // Our own bar, set directly: QProgressDialog::setValue() of a shown modal dialog spins the event
    // loop, which could deliver the end of the load (and delete things) in the middle of it.
    m_bar = new QProgressBar(dialog);
    dialog->setBar(m_bar);
    dialog->setRange(0, kSteps);
    dialog->setAutoClose(false);
    dialog->setAutoReset(false);
    dialog->setMinimumDuration(kShowAfterMs);
    // Setting the minimum (re)starts the show timer with the duration, without spinning the event
    // loop; otherwise the timer of the constructor (4 s) would stay.
    dialog->setValue(0);
    // Cancel, Escape or closing the dialog: the dialog hides itself and emits canceled().
    connect(dialog, &QProgressDialog::canceled, this, [this] {
        m_inCancel = true;
        m_document->cancelLoad();
        m_inCancel = false;
    });
    m_dialog = dialog;
}

void LoadProgress::progressed(double fraction, const QString &stage)
{
    if (!m_dialog)
        return;
    if (stage != m_stage) {
        m_stage = stage;
        m_dialog->setLabelText(labelText(stage));
    }
    m_bar->setValue(int(std::lround(std::clamp(fraction, 0.0, 1.0) * kSteps)));
}

void LoadProgress::ended()
{
    if (!m_dialog)
        return;
    QProgressDialog *dialog = m_dialog;
    m_dialog = nullptr;
    m_bar = nullptr;
    dialog->disconnect(this);
    dialog->disconnect(m_document);
    dialog->hide();
    if (m_inCancel) {
        // Inside its own canceled() signal: cancel() has set the flag that keeps it from showing.
        dialog->deleteLater();
    } else {
        // Gone now, not later: the caller may open a message box at once, and a dialog that was
        // only hidden would still show itself from that box's event loop when its 400 ms are up
        // (deleteLater() does not run in a nested loop).
        delete dialog;
    }
}

QString LoadProgress::labelText(const QString &stage) const
{
    const QString title = tr("Loading %1…").arg(m_name);
    return stage.isEmpty() ? title : title + QLatin1Char('\n') + stage;
}

} // namespace skytrace
