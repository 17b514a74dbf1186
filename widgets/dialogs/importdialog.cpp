#include "dialogs/importdialog.h"

#include "analysis/plausibility.h"
#include "io/readerregistry.h"
#include "io/trackreader.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

namespace skytrace {

namespace {

constexpr int kPreviewRows = 12;
const InputRole kRoles[] = { InputRole::Truth, InputRole::Estimates, InputRole::Sensors };

QString roleTitle(InputRole role)
{
    switch (role) {
    case InputRole::Truth:
        return QObject::tr("Truth (UAV GPS)");
    case InputRole::Estimates:
        return QObject::tr("RF estimates");
    case InputRole::Sensors:
        return QObject::tr("Sensors");
    }
    return {};
}

// The tab title says whether the input is needed.
QString tabTitle(InputRole role)
{
    return role == InputRole::Truth ? QObject::tr("%1 — required").arg(roleTitle(role))
                                    : QObject::tr("%1 — optional").arg(roleTitle(role));
}

// A format whose first rows the dialog can show as a table (CSV), by the reader registry.
bool hasTextPreview(const QString &path)
{
    const ReaderInfo *reader = readerForPath(path);
    return reader && reader->textPreview;
}

// "Tracks (*.csv *.tsv … *.shp);;CSV / TSV text (*.csv *.tsv *.txt);;…;;All files (*)", from the
// reader registry.
QString inputFileFilter()
{
    QStringList filters { QObject::tr("Tracks (%1)").arg(readerFilePatterns()) };
    for (const ReaderInfo &reader : readerRegistry()) {
        QStringList patterns;
        for (const char *ext : reader.extensions)
            patterns << QStringLiteral("*.") + QLatin1String(ext);
        filters << QStringLiteral("%1 (%2)").arg(
            QCoreApplication::translate("Readers", reader.title), patterns.join(QLatin1Char(' ')));
    }
    filters << QObject::tr("All files (*)");
    return filters.join(QStringLiteral(";;"));
}

} // namespace

ImportDialog::ImportDialog(QWidget *parent)
    : QDialog(parent)
    , m_tabs(new QTabWidget(this))
    , m_summary(new QLabel(this))
    , m_buttons(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this))
    , m_applyZone(new QPushButton(this))
{
    setWindowTitle(tr("Import Experiment"));
    for (InputRole role : kRoles)
        m_tabs->addTab(createRolePage(role), tabTitle(role));
    m_summary->setObjectName(QStringLiteral("importSummary"));
    m_summary->setWordWrap(true);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_tabs);
    m_applyZone->setObjectName(QStringLiteral("applyProposedZone"));
    m_applyZone->hide();
    connect(m_applyZone, &QPushButton::clicked, this, [this] {
        if (m_proposedZone.isEmpty())
            return;
        if (QComboBox *zone = m_ui[int(m_zoneRole)].timezone) {
            zone->setCurrentText(m_proposedZone);
            refreshPreview(m_zoneRole);
        }
    });
    auto *bottom = new QHBoxLayout;
    bottom->addWidget(m_summary, 1);
    bottom->addWidget(m_applyZone);
    bottom->addWidget(m_buttons);
    layout->addLayout(bottom);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    resize(900, 560);
    for (InputRole role : kRoles)
        refreshPreview(role); // empty: "choose a file" for the truth, fine for the optional ones
}

QStringList ImportDialog::columnRoles(InputRole role)
{
    switch (role) {
    case InputRole::Truth:
        return { QStringLiteral("time"), QStringLiteral("lat"), QStringLiteral("lon"),
            QStringLiteral("alt") };
    case InputRole::Estimates:
        return { QStringLiteral("time"), QStringLiteral("lat"), QStringLiteral("lon"),
            QStringLiteral("sigma") };
    case InputRole::Sensors:
        return { QStringLiteral("name"), QStringLiteral("lat"), QStringLiteral("lon"),
            QStringLiteral("alt") };
    }
    return {};
}

QWidget *ImportDialog::createRolePage(InputRole role)
{
    auto *page = new QWidget(this);
    RoleUi ui;
    ui.path = new QLineEdit(page);
    ui.path->setObjectName(inputRoleName(role) + QStringLiteral("Path"));
    auto *browse = new QPushButton(tr("Browse…"), page);
    ui.preview = new QTableWidget(page);
    ui.preview->setEditTriggers(QAbstractItemView::NoEditTriggers);
    ui.preview->verticalHeader()->setDefaultSectionSize(ui.preview->fontMetrics().height() + 4);
    ui.detected = new QLabel(page);
    ui.problem = new QLabel(page);
    ui.problem->setObjectName(inputRoleName(role) + QStringLiteral("Problem"));
    ui.problem->setStyleSheet(QStringLiteral("color: #b00020;"));
    ui.problem->setWordWrap(true);
    ui.problem->setTextInteractionFlags(Qt::TextSelectableByMouse);
    ui.quality = new QLabel(page);
    ui.quality->setObjectName(inputRoleName(role) + QStringLiteral("Quality"));
    ui.quality->setWordWrap(true);
    ui.quality->setTextInteractionFlags(Qt::TextSelectableByMouse);
    ui.maxBadRows = new QDoubleSpinBox(page);
    ui.maxBadRows->setObjectName(inputRoleName(role) + QStringLiteral("MaxBadRows"));
    ui.maxBadRows->setRange(0.0, 100.0);
    ui.maxBadRows->setDecimals(1);
    ui.maxBadRows->setSuffix(QStringLiteral(" %"));
    ui.maxBadRows->setValue(100.0 * InputSpec().maxBadRows);
    ui.maxBadRows->setToolTip(tr("max_bad_rows: the share of invalid rows that makes the file unusable"));
    if (role != InputRole::Sensors) {
        ui.timezone = new QComboBox(page);
        ui.timezone->setObjectName(inputRoleName(role) + QStringLiteral("TimeZone"));
        ui.timezone->setEditable(true);
        ui.timezone->setInsertPolicy(QComboBox::NoInsert);
        ui.timezone->addItems({ QStringLiteral("auto"), QStringLiteral("UTC"),
            QStringLiteral("America/New_York"), QStringLiteral("America/Chicago"),
            QStringLiteral("America/Denver"), QStringLiteral("America/Los_Angeles"),
            QStringLiteral("Europe/London"), QStringLiteral("Europe/Berlin") });
        ui.timezone->setToolTip(tr("timezone: the zone of local times without one of their own (UTC, an "
                                   "offset like -04:00 or a name like America/New_York); auto = the "
                                   "format's own (America/New_York for the AERPAW vehicle log), else UTC"));
    }
    ui.path->setPlaceholderText(isRequired(role)
            ? tr("required")
            : tr("optional — leave empty for an experiment without %1").arg(roleTitle(role).toLower()));

    auto *fileRow = new QHBoxLayout;
    fileRow->addWidget(ui.path, 1);
    fileRow->addWidget(browse);
    fileRow->addWidget(new QLabel(tr("Max. invalid rows:"), page));
    fileRow->addWidget(ui.maxBadRows);
    if (ui.timezone) {
        fileRow->addWidget(new QLabel(tr("Time zone:"), page));
        fileRow->addWidget(ui.timezone);
        connect(ui.timezone, &QComboBox::activated, this, [this, role] { refreshPreview(role); });
        connect(ui.timezone->lineEdit(), &QLineEdit::editingFinished, this,
            [this, role] { refreshPreview(role); });
    }
    auto *mapping = new QHBoxLayout;
    mapping->addWidget(new QLabel(tr("Columns:"), page));
    for (const QString &column : columnRoles(role)) {
        auto *combo = new QComboBox(page);
        combo->setObjectName(inputRoleName(role) + QLatin1Char('_') + column);
        combo->setMinimumContentsLength(10);
        mapping->addWidget(new QLabel(column, page));
        mapping->addWidget(combo);
        ui.columns.insert(column, combo);
        connect(combo, &QComboBox::activated, this, [this, role] { refreshPreview(role); });
    }
    mapping->addStretch(1);

    auto *layout = new QVBoxLayout(page);
    layout->addLayout(fileRow);
    layout->addLayout(mapping);
    layout->addWidget(ui.detected);
    layout->addWidget(ui.preview, 1);
    layout->addWidget(ui.quality);
    layout->addWidget(ui.problem);

    connect(browse, &QPushButton::clicked, this, [this, role] {
        const QString path = QFileDialog::getOpenFileName(
            this, roleTitle(role), m_ui[int(role)].path->text(), inputFileFilter());
        if (!path.isEmpty())
            setFile(role, path);
    });
    connect(ui.path, &QLineEdit::editingFinished, this, [this, role] { refreshPreview(role); });
    connect(ui.maxBadRows, &QDoubleSpinBox::valueChanged, this, [this, role] { refreshPreview(role); });
    m_ui.insert(int(role), ui);
    return page;
}

void ImportDialog::setFiles(const QStringList &files)
{
    QStringList rest;
    for (const QString &file : files) {
        const QString name = QFileInfo(file).fileName().toLower();
        if (name.contains(QStringLiteral("sensor")))
            setFile(InputRole::Sensors, file);
        else if (name.contains(QStringLiteral("truth")) || name.contains(QStringLiteral("gps"))
            || name.contains(QStringLiteral("airdata")))
            setFile(InputRole::Truth, file);
        else if (name.contains(QStringLiteral("estim")) || name.contains(QStringLiteral("rf")))
            setFile(InputRole::Estimates, file);
        else
            rest << file;
    }
    // Unrecognised names fill the empty rows in order.
    for (InputRole role : kRoles)
        if (!rest.isEmpty() && m_ui[int(role)].path->text().isEmpty())
            setFile(role, rest.takeFirst());
}

void ImportDialog::setFile(InputRole role, const QString &path)
{
    RoleUi &ui = m_ui[int(role)];
    ui.path->setText(path);
    for (QComboBox *combo : std::as_const(ui.columns))
        combo->clear();
    refreshPreview(role);
}

void ImportDialog::setInputs(const Project &project)
{
    const InputSpec *specs[] = { &project.truth, &project.estimates, &project.sensorsFile };
    int i = 0;
    for (InputRole role : kRoles) {
        const InputSpec &spec = *specs[i++];
        RoleUi &ui = m_ui[int(role)];
        {
            const QSignalBlocker blocker(ui.maxBadRows);
            ui.maxBadRows->setValue(100.0 * spec.maxBadRows);
        }
        if (ui.timezone)
            ui.timezone->setCurrentText(spec.timezone);
        setFile(role, spec.path);
        // The mapping the user chose: the combos hold the header after the first preview (entry 0 is
        // "auto", entry i + 1 column i).
        bool mapped = false;
        for (auto it = spec.columns.cbegin(); it != spec.columns.cend(); ++it) {
            if (QComboBox *combo = ui.columns.value(it.key())) {
                const int index = combo->findText(it.value());
                if (index > 0) {
                    combo->setCurrentIndex(index);
                    mapped = true;
                }
            }
        }
        for (auto it = spec.columnIndices.cbegin(); it != spec.columnIndices.cend(); ++it) {
            if (QComboBox *combo = ui.columns.value(it.key()); combo && it.value() + 1 < combo->count()) {
                combo->setCurrentIndex(it.value() + 1);
                mapped = true;
            }
        }
        if (mapped)
            refreshPreview(role);
    }
}

ReadOptions ImportDialog::readOptions(InputRole role) const
{
    const RoleUi ui = m_ui.value(int(role));
    ReadOptions options;
    for (auto it = ui.columns.cbegin(); it != ui.columns.cend(); ++it) {
        if (it.value()->currentIndex() <= 0)
            continue;
        if (ui.headerless) // no names: by position
            options.columnIndices.insert(it.key(), it.value()->currentIndex() - 1);
        else
            options.columns.insert(it.key(), it.value()->currentText());
    }
    options.maxBadRowFraction = ui.maxBadRows->value() / 100.0;
    if (ui.timezone && !ui.timezone->currentText().trimmed().isEmpty())
        options.timezone = ui.timezone->currentText().trimmed();
    return options;
}

void ImportDialog::refreshPreview(InputRole role)
{
    RoleUi &ui = m_ui[int(role)];
    const QString path = ui.path->text().trimmed();
    ui.preview->clear();
    ui.preview->setRowCount(0);
    ui.preview->setColumnCount(0);
    ui.detected->clear();
    ui.problem->clear();
    ui.quality->clear();
    ui.check.reset();
    ui.ok = false;
    if (path.isEmpty()) {
        ui.ok = !isRequired(role);
        if (ui.ok)
            ui.quality->setText(role == InputRole::Estimates
                    ? tr("No file: a truth-only experiment (simulate or add RF estimates later).")
                    : tr("No file: the frame origin is the first truth fix."));
        else
            ui.problem->setText(tr("Choose a file."));
        updateButtons();
        return;
    }
    if (!QFileInfo::exists(path)) {
        ui.problem->setText(tr("%1: no such file").arg(path));
        updateButtons();
        return;
    }
    if (!hasTextPreview(path)) {
        // GPX, KML, GeoJSON, ...: no text preview; the reader checks the file on import.
        Expected<QString> format = resolveInputFormat(path, QStringLiteral("auto"));
        if (!format)
            ui.problem->setText(format.error().toString());
        else
            ui.detected->setText(tr("Format: %1 (read on import)").arg(*format));
        ui.ok = format.hasValue();
        if (ui.ok)
            checkWholeFile(role, path, readOptions(role));
        updateButtons();
        return;
    }
    const ReadOptions options = readOptions(role);
    Expected<CsvPreview> preview = previewCsv(path, kPreviewRows, role, options);
    if (!preview) {
        ui.problem->setText(preview.error().toString());
        updateButtons();
        return;
    }
    if (preview->headerless != ui.headerless) {
        // The file's kind changed under the combos: they mapped names, now positions (or back).
        ui.headerless = preview->headerless;
        for (QComboBox *combo : std::as_const(ui.columns))
            combo->clear();
    }
    ui.preview->setColumnCount(int(preview->header.size()));
    ui.preview->setHorizontalHeaderLabels(preview->header);
    ui.preview->setRowCount(int(preview->rows.size()));
    QStringList lineLabels;
    for (int r = 0; r < preview->rows.size(); ++r) {
        lineLabels << QString::number(r < preview->lines.size() ? preview->lines[r] : r + 2);
        for (int c = 0; c < preview->rows[r].size(); ++c)
            ui.preview->setItem(r, c, new QTableWidgetItem(preview->rows[r][c]));
    }
    ui.preview->setVerticalHeaderLabels(lineLabels);
    ui.preview->resizeColumnsToContents();
    const QString delimiter
        = preview->delimiter == QLatin1Char('\t') ? QStringLiteral("TAB") : QString(preview->delimiter);
    QString detected
        = tr("Detected preset: %1 · time format: %2 · delimiter: %3")
              .arg(preview->preset.isEmpty() ? tr("none") : preview->preset,
                  preview->timeFormat.isEmpty() ? tr("unknown") : preview->timeFormat, delimiter);
    if (!preview->timezone.isEmpty())
        detected += tr(" · local times in %1").arg(preview->timezone);
    if (preview->headerless)
        detected += tr(" · no header: columns by position (0 = the first)");
    ui.detected->setText(detected);
    for (auto it = ui.columns.begin(); it != ui.columns.end(); ++it) {
        QComboBox *combo = it.value();
        const QString chosen = combo->currentIndex() > 0 ? combo->currentText() : QString();
        const QSignalBlocker blocker(combo);
        combo->clear();
        combo->addItem(tr("auto: %1").arg(preview->columns.value(it.key(), tr("none"))));
        combo->addItems(preview->header);
        if (!chosen.isEmpty())
            combo->setCurrentIndex(std::max(0, combo->findText(chosen)));
    }
    if (!preview->problem.isEmpty())
        ui.problem->setText(QStringLiteral("%1: %2").arg(path, preview->problem));
    ui.ok = preview->problem.isEmpty();
    if (ui.ok)
        checkWholeFile(role, path, options);
    updateButtons();
}

void ImportDialog::checkWholeFile(InputRole role, const QString &path, const ReadOptions &options)
{
    // The whole file, with the mapping: what the import will keep and drop.
    RoleUi &ui = m_ui[int(role)];
    Expected<InputCheck> check = checkInputFile(path, role, options);
    if (!check) {
        ui.problem->setText(check.error().toString());
        ui.ok = false;
        return;
    }
    ui.check = *check;
    ui.quality->setText(check->summary());
    if (check->tooManyBad) {
        ui.problem->setText(QStringLiteral("%1: %2").arg(path, check->badRowsProblem()));
        ui.ok = false;
    }
}

void ImportDialog::crossCheck()
{
    m_crossProblem.clear();
    m_proposedZone.clear();
    QStringList notes;
    const RoleUi truth = m_ui.value(int(InputRole::Truth));
    const RoleUi estimates = m_ui.value(int(InputRole::Estimates));
    if (estimates.check) {
        // The run's rules (analysis/plausibility.h): the same file (path or link) is refused, a
        // GPS-like track (estimates.check->gpsLike, looksLikeGpsTrack) warned about.
        if (truth.path && estimates.path
            && isSameFile(truth.path->text().trimmed(), estimates.path->text().trimmed()))
            m_crossProblem = tr("the estimates are the truth file itself");
        else if (truth.check) {
            m_crossProblem = timeSpanProblem(*truth.check, *estimates.check).value_or(QString());
            if (const std::optional<ClockMismatch> m = clockMismatch(*truth.check, *estimates.check);
                m && !m->zone.isEmpty()) {
                m_zoneRole = m->truthShifted ? InputRole::Truth : InputRole::Estimates;
                m_proposedZone = m->zone;
            }
        }
        if (estimates.check->gpsLike)
            notes << tr("The RF estimates look like a GPS track (%1 Hz, sub-metre smooth): is this the "
                        "flight log? RF estimates come at ~1 Hz with errors of metres.")
                         .arg(1.0 / estimates.check->medianIntervalS, 0, 'g', 3);
    }
    m_warnings = notes.join(QLatin1Char('\n'));
    m_applyZone->setVisible(!m_proposedZone.isEmpty());
    if (!m_proposedZone.isEmpty())
        m_applyZone->setText(m_zoneRole == InputRole::Truth
                ? tr("Set the truth's time zone to %1").arg(m_proposedZone)
                : tr("Set the estimates' time zone to %1").arg(m_proposedZone));
}

QString ImportDialog::proposedZone(InputRole *role) const
{
    if (role)
        *role = m_zoneRole;
    return m_proposedZone;
}

void ImportDialog::updateButtons()
{
    crossCheck();
    const QString missing = blockers();
    QPushButton *ok = m_buttons->button(QDialogButtonBox::Ok);
    ok->setEnabled(missing.isEmpty());
    ok->setToolTip(missing);
    if (!missing.isEmpty()) {
        m_summary->setStyleSheet(QStringLiteral("color: #b00020;"));
        m_summary->setText(tr("Cannot import yet — %1").arg(missing));
    } else if (!m_warnings.isEmpty()) {
        m_summary->setStyleSheet(QStringLiteral("color: #a05a00;"));
        m_summary->setText(m_warnings);
    } else {
        m_summary->setStyleSheet(QString());
        const bool truthOnly = m_ui.value(int(InputRole::Estimates)).path->text().trimmed().isEmpty();
        m_summary->setText(truthOnly ? tr("Ready: a truth-only experiment.") : tr("Ready to import."));
    }
}

QString ImportDialog::blockers() const
{
    QStringList list;
    for (InputRole role : kRoles) {
        const RoleUi ui = m_ui.value(int(role));
        if (ui.ok)
            continue;
        const QString text = ui.problem ? ui.problem->text() : QString();
        list << QStringLiteral("%1: %2").arg(roleTitle(role), text.isEmpty() ? tr("not readable") : text);
    }
    if (!m_crossProblem.isEmpty())
        list << QStringLiteral("%1: %2").arg(roleTitle(InputRole::Estimates), m_crossProblem);
    return list.join(QStringLiteral("; "));
}

bool ImportDialog::isAcceptable() const { return blockers().isEmpty(); }

QString ImportDialog::quality(InputRole role) const
{
    const RoleUi ui = m_ui.value(int(role));
    return ui.quality ? ui.quality->text() : QString();
}

QString ImportDialog::warnings() const { return m_warnings; }

QString ImportDialog::problem(InputRole role) const
{
    const RoleUi ui = m_ui.value(int(role));
    return ui.problem ? ui.problem->text() : QString();
}

Project ImportDialog::project() const
{
    Project project;
    InputSpec *specs[] = { &project.truth, &project.estimates, &project.sensorsFile };
    int i = 0;
    for (InputRole role : kRoles) {
        const RoleUi ui = m_ui.value(int(role));
        InputSpec &spec = *specs[i++];
        const QString path = ui.path->text().trimmed();
        spec.path = path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
        spec.maxBadRows = ui.maxBadRows->value() / 100.0;
        const ReadOptions options = readOptions(role);
        spec.columns = options.columns;
        spec.columnIndices = options.columnIndices;
        if (ui.timezone)
            spec.timezone = options.timezone;
    }
    return project;
}

} // namespace skytrace
