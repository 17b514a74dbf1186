#include "dialogs/importdialog.h"

#include "io/trackreader.h"

#include <QComboBox>
#include <QDialogButtonBox>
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

bool isCsvLike(const QString &path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    return suffix == QStringLiteral("csv") || suffix == QStringLiteral("tsv")
        || suffix == QStringLiteral("txt");
}

} // namespace

ImportDialog::ImportDialog(QWidget *parent)
    : QDialog(parent)
    , m_tabs(new QTabWidget(this))
    , m_buttons(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this))
{
    setWindowTitle(tr("Import Experiment"));
    for (InputRole role : kRoles)
        m_tabs->addTab(createRolePage(role), roleTitle(role));
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_tabs);
    layout->addWidget(m_buttons);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    resize(900, 560);
    updateButtons();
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

    auto *fileRow = new QHBoxLayout;
    fileRow->addWidget(ui.path, 1);
    fileRow->addWidget(browse);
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
    layout->addWidget(ui.problem);

    connect(browse, &QPushButton::clicked, this, [this, role] {
        const QString path = QFileDialog::getOpenFileName(this, roleTitle(role), m_ui[int(role)].path->text(),
            tr("Tracks (*.csv *.tsv *.txt *.gpx *.kml *.geojson *.json *.gpkg *.shp);;All files (*)"));
        if (!path.isEmpty())
            setFile(role, path);
    });
    connect(ui.path, &QLineEdit::editingFinished, this, [this, role] { refreshPreview(role); });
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

void ImportDialog::refreshPreview(InputRole role)
{
    RoleUi &ui = m_ui[int(role)];
    const QString path = ui.path->text().trimmed();
    ui.preview->clear();
    ui.preview->setRowCount(0);
    ui.preview->setColumnCount(0);
    ui.detected->clear();
    ui.problem->clear();
    ui.ok = false;
    if (path.isEmpty()) {
        ui.problem->setText(tr("Choose a file."));
        updateButtons();
        return;
    }
    if (!QFileInfo::exists(path)) {
        ui.problem->setText(tr("%1: no such file").arg(path));
        updateButtons();
        return;
    }
    if (!isCsvLike(path)) {
        // GPX, KML, GeoJSON, ...: no text preview; the reader checks the file on import.
        Expected<QString> format = resolveInputFormat(path, QStringLiteral("auto"));
        if (!format)
            ui.problem->setText(format.error().toString());
        else
            ui.detected->setText(tr("Format: %1 (read on import)").arg(*format));
        ui.ok = format.hasValue();
        updateButtons();
        return;
    }
    ReadOptions options;
    for (auto it = ui.columns.cbegin(); it != ui.columns.cend(); ++it)
        if (it.value()->currentIndex() > 0)
            options.columns.insert(it.key(), it.value()->currentText());
    Expected<CsvPreview> preview = previewCsv(path, kPreviewRows, role, options);
    if (!preview) {
        ui.problem->setText(preview.error().toString());
        updateButtons();
        return;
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
    ui.detected->setText(
        tr("Detected preset: %1 · time format: %2 · delimiter: %3")
            .arg(preview->preset.isEmpty() ? tr("none") : preview->preset,
                preview->timeFormat.isEmpty() ? tr("unknown") : preview->timeFormat, delimiter));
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
    updateButtons();
}

void ImportDialog::updateButtons() { m_buttons->button(QDialogButtonBox::Ok)->setEnabled(isAcceptable()); }

bool ImportDialog::isAcceptable() const
{
    for (InputRole role : kRoles)
        if (!m_ui.value(int(role)).ok)
            return false;
    return true;
}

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
        spec.path = QFileInfo(ui.path->text().trimmed()).absoluteFilePath();
        for (auto it = ui.columns.cbegin(); it != ui.columns.cend(); ++it)
            if (it.value()->currentIndex() > 0)
                spec.columns.insert(it.key(), it.value()->currentText());
    }
    return project;
}

} // namespace skytrace
