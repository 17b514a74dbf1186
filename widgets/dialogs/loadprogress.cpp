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
    connect(dialog, &QProgressDialog::canceled, m_document, &Document::cancelLoad);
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
    dialog->deleteLater(); // may be inside its own canceled() signal
}

QString LoadProgress::labelText(const QString &stage) const
{
    const QString title = tr("Loading %1…").arg(m_name);
    return stage.isEmpty() ? title : title + QLatin1Char('\n') + stage;
}

} // namespace skytrace
