#pragma once

// ImportDialog: starts a new project from its input files — the truth (UAV GPS, required), the RF
// estimates (optional: without them the experiment is truth only) and the sensors (optional; the
// frame origin is then the first truth fix). For each file it shows the first rows, the detected
// preset, time format, time zone and delimiter, a column mapping (one combo per role, "auto" =
// detected) that overrides the detection — by position for a file without a header — and the time
// zone of its local times (editable; "auto" = the format's own, America/New_York for the AERPAW
// vehicle log). Before OK it checks the data (checkInputFile): the share of invalid rows against
// that input's max_bad_rows (editable), rows without GPS fix dropped, the resolved start time (UTC)
// and time base/format, the time-span overlap of truth and estimates (clocks that differ by whole
// hours, a zone read wrongly, are named with the zone that fixes it, which one click sets), and an
// estimates file that looks like a GPS track. Problems are shown inline under the preview as
// "file:line: problem" and summed up beside the buttons: OK is disabled while there is one, and
// the summary says what is missing or wrong. The dialog only builds the Project; reading the whole
// files into the document is the caller's job (Document::load).

#include "io/inputquality.h"
#include "io/readoptions.h"
#include "project/project.h"

#include <QDialog>
#include <QHash>

#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QDialogButtonBox;
class QLabel;
class QLineEdit;
class QPushButton;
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
    // The inputs of an earlier attempt (paths, column mapping, max_bad_rows): after a failed import
    // the dialog comes back as the user left it.
    void setInputs(const Project &project);
    // The new project: inputs with the chosen column mapping, default settings, no file name.
    Project project() const;
    // The inline problem shown for a role, empty if none (for tests).
    QString problem(InputRole role) const;
    bool isAcceptable() const;
    // What OK is waiting for ("Truth (UAV GPS): choose a file", ...), empty when it is enabled.
    QString blockers() const;
    // The data-quality line of a role (rows, invalid share, start time, time format, ...).
    QString quality(InputRole role) const;
    // Notes that do not block (an estimates file that looks like a GPS track, a partial overlap).
    QString warnings() const;
    // The zone the clock mismatch of truth and estimates proposes for `role`'s input, empty if none.
    QString proposedZone(InputRole *role = nullptr) const;

private:
    struct RoleUi
    {
        QLineEdit *path = nullptr;
        QTableWidget *preview = nullptr;
        QLabel *detected = nullptr;
        QLabel *problem = nullptr;
        QLabel *quality = nullptr;
        QDoubleSpinBox *maxBadRows = nullptr; // percent
        QComboBox *timezone = nullptr; // editable; none for the sensors (no times)
        QHash<QString, QComboBox *> columns; // role column ("time", "lat", ...) → combo
        bool headerless = false; // the file's last preview had no header: the combos map by position
        bool ok = false;
        std::optional<InputCheck> check; // the last successful data check
    };

    QWidget *createRolePage(InputRole role);
    void refreshPreview(InputRole role);
    void updateButtons();
    void crossCheck();
    void checkWholeFile(InputRole role, const QString &path, const ReadOptions &options);
    ReadOptions readOptions(InputRole role) const;
    static bool isRequired(InputRole role) { return role == InputRole::Truth; }
    static QStringList columnRoles(InputRole role);

    QHash<int, RoleUi> m_ui;
    QTabWidget *m_tabs;
    QLabel *m_summary;
    QDialogButtonBox *m_buttons;
    QString m_crossProblem; // truth and estimates do not overlap in time
    QString m_warnings;
    QPushButton *m_applyZone; // sets the zone that the clock mismatch proposes (hidden without one)
    InputRole m_zoneRole = InputRole::Truth;
    QString m_proposedZone;
};

} // namespace skytrace
