#pragma once

// LoadProgress: the progress dialog of the document's background loads (DESIGN §10). For every
// load it shows a window-modal QProgressDialog over `parent` — "Loading <file>…", the stage
// ("Reading truth.csv") and a Cancel button that cancels the load — after 400 ms, so short loads
// never flash it. The dialog is made when a load starts and is gone (deleted, not merely hidden)
// when its outcome is emitted, before any handler of the outcome can open a message box; the
// outcome itself (an error message, recent files) is the caller's business.

#include <QObject>
#include <QPointer>
#include <QProgressDialog>
#include <QString>

class QProgressBar;
class QWidget;

namespace skytrace {

class Document;

class LoadProgress : public QObject
{
    Q_OBJECT

public:
    static constexpr int kShowAfterMs = 400;
    static constexpr int kSteps = 1000;

    LoadProgress(Document *document, QWidget *parent);
    ~LoadProgress() override;

    // The dialog of the running load; null when none runs (it may not be visible yet).
    QProgressDialog *dialog() const { return m_dialog; }

private:
    void started(const QString &name);
    void progressed(double fraction, const QString &stage);
    void ended();
    QString labelText(const QString &stage) const;

    Document *m_document;
    QWidget *m_parent;
    QPointer<QProgressDialog> m_dialog;
    QProgressBar *m_bar = nullptr; // m_dialog's
    QString m_name;
    QString m_stage;
    bool m_inCancel = false; // inside the dialog's canceled() signal
};

} // namespace skytrace
