#pragma once

// ImportDialog: starts a new project from three input files (truth, estimates, sensors). For each
// file it shows the first rows, the detected preset, time format and delimiter, and a column mapping
// (one combo per role, "auto" = detected) that overrides the detection. Problems — a missing file, a
// file the reader rejects, a column detection could not resolve — are shown inline under the preview
// as "file:line: problem"; OK stays disabled until all three files preview cleanly. The dialog only
// builds the Project; reading the whole files is the caller's job (Document::load).

#include "io/readoptions.h"
#include "project/project.h"

#include <QDialog>
#include <QHash>

class QComboBox;
class QDialogButtonBox;
class QLabel;
class QLineEdit;
class QTableWidget;
class QTabWidget;

namespace skytrace {

class ImportDialog : public QDialog
{
    Q_OBJECT

public:
    explicit ImportDialog(QWidget *parent = nullptr);

    // Puts files into the rows, guessing the role from the name (gps/truth, rf/estimate, sensor).
    void setFiles(const QStringList &files);
    void setFile(InputRole role, const QString &path);
    // The new project: inputs with the chosen column mapping, default settings, no file name.
    Project project() const;
    // The inline problem shown for a role, empty if none (for tests).
    QString problem(InputRole role) const;
    bool isAcceptable() const;

private:
    struct RoleUi
    {
        QLineEdit *path = nullptr;
        QTableWidget *preview = nullptr;
        QLabel *detected = nullptr;
        QLabel *problem = nullptr;
        QHash<QString, QComboBox *> columns; // role column ("time", "lat", ...) → combo
        bool ok = false;
    };

    QWidget *createRolePage(InputRole role);
    void refreshPreview(InputRole role);
    void updateButtons();
    static QStringList columnRoles(InputRole role);

    QHash<int, RoleUi> m_ui;
    QTabWidget *m_tabs;
    QDialogButtonBox *m_buttons;
};

} // namespace skytrace
