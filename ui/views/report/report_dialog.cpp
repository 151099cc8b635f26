#include "ui/views/report/report_dialog.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>

namespace heavelab::ui {

ReportOptionsDialog::ReportOptionsDialog(QWidget* parent, double recordedEnd, std::pair<double, double> range,
                                         const QString& notes)
    : QDialog(parent), from_(new QDoubleSpinBox(this)), to_(new QDoubleSpinBox(this)), notes_(new QPlainTextEdit(this)) {
    setWindowTitle(tr("Report"));
    auto* col = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    const double end = std::max(recordedEnd, 0.0);
    for (QDoubleSpinBox* b : {from_, to_}) {
        b->setRange(0.0, end);
        b->setDecimals(1);
        b->setSuffix(tr(" s"));
        b->setKeyboardTracking(false);
    }
    from_->setValue(range.first);
    to_->setValue(range.second);
    auto* span = new QHBoxLayout;
    span->addWidget(from_);
    span->addWidget(new QLabel(tr("to"), this));
    span->addWidget(to_);
    auto* whole = new QPushButton(tr("Whole run"), this);
    whole->setToolTip(tr("Charts from 0 to the last recorded time, %1 s").arg(end, 0, 'f', 1));
    connect(whole, &QPushButton::clicked, this, [this, end] {
        from_->setValue(0.0);
        to_->setValue(end);
    });
    span->addWidget(whole);
    span->addStretch(1);
    form->addRow(tr("Charts from"), span);
    auto* hint = new QLabel(tr("Default: the metric window, the time the KPIs cover (recorded: 0 \u2013 %1 s).")
                                .arg(end, 0, 'f', 1),
                            this);
    hint->setWordWrap(true);
    form->addRow(QString(), hint);
    col->addLayout(form);
    col->addWidget(new QLabel(tr("Notes (printed in the report; blank lines separate paragraphs):"), this));
    notes_->setPlainText(notes);
    notes_->setTabChangesFocus(true);
    col->addWidget(notes_, 1);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Write report"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    col->addWidget(buttons);
    // the end never before the start: moving one pushes the other
    connect(from_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (to_->value() < v) to_->setValue(v);
    });
    connect(to_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (from_->value() > v) from_->setValue(v);
    });
    resize(480, 320);
}

ReportOptions ReportOptionsDialog::options() const {
    ReportOptions o;
    o.chartFrom = from_->value();
    o.chartTo = to_->value();
    o.notes = notes_->toPlainText();
    return o;
}

}  // namespace heavelab::ui
