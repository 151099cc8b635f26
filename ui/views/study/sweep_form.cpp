#include "ui/views/study/sweep_form.h"

#include <QCheckBox>
#include <QComboBox>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "ui/session/messages.h"

namespace heavelab::ui {
namespace {

double parseNumber(const QLineEdit* e, bool* ok) { return e->text().trimmed().toDouble(ok); }

}  // namespace

SweepAxesForm::SweepAxesForm(QWidget* owner, std::function<Scenario()> baseScenario)
    : QObject(owner), owner_(owner), baseScenario_(std::move(baseScenario)), grid_(new QGridLayout) {
    grid_->addWidget(new QLabel(tr("key"), owner_), 0, 1);
    grid_->addWidget(new QLabel(tr("from"), owner_), 0, 2);
    grid_->addWidget(new QLabel(tr("to"), owner_), 0, 3);
    grid_->addWidget(new QLabel(tr("n"), owner_), 0, 4);
    rows_[0] = makeRow(1, tr("Parameter 1"));
    second_ = new QCheckBox(tr("Parameter 2"), owner_);
    grid_->addWidget(second_, 2, 0);
    rows_[1] = makeRow(2, QString());
    const Row& r = rows_[1];
    for (QWidget* w : {static_cast<QWidget*>(r.key), static_cast<QWidget*>(r.from), static_cast<QWidget*>(r.to),
                       static_cast<QWidget*>(r.n), static_cast<QWidget*>(r.log)}) {
        connect(second_, &QCheckBox::toggled, w, &QWidget::setEnabled);
        w->setEnabled(false);
    }
    rows_[0].key->setCurrentIndex(rows_[0].key->findData(QStringLiteral("k6")));
    rows_[1].key->setCurrentIndex(rows_[1].key->findData(QStringLiteral("k_bs")));
    fillDefaults(rows_[0]);
    fillDefaults(rows_[1]);
}

SweepAxesForm::Row SweepAxesForm::makeRow(int row, const QString& label) {
    Row r;
    if (!label.isEmpty()) grid_->addWidget(new QLabel(label, owner_), row, 0);
    r.key = new QComboBox(owner_);
    for (const ParamSpec& s : paramTable())
        if (s.kind == ParamKind::kReal || s.kind == ParamKind::kInt)
            r.key->addItem(QStringLiteral("%1 [%2]").arg(qstr(s.key), qstr(s.unit)), qstr(s.key));
    r.from = new QLineEdit(owner_);
    r.to = new QLineEdit(owner_);
    r.n = new QSpinBox(owner_);
    r.n->setRange(1, 1000);
    r.n->setValue(5);
    r.log = new QCheckBox(tr("log"), owner_);
    grid_->addWidget(r.key, row, 1);
    grid_->addWidget(r.from, row, 2);
    grid_->addWidget(r.to, row, 3);
    grid_->addWidget(r.n, row, 4);
    grid_->addWidget(r.log, row, 5);
    connect(r.key, &QComboBox::currentIndexChanged, this, [this, key = r.key] {
        for (Row& a : rows_)
            if (a.key == key) fillDefaults(a);
    });
    return r;
}

void SweepAxesForm::fillDefaults(Row& r) {
    const ParamSpec* spec = findParam(r.key->currentData().toString().toStdString());
    if (spec == nullptr) return;
    const Params p = baseScenario_ ? baseScenario_().params : Params();
    double lo = spec->sliderMin, hi = spec->sliderMax;
    if (lo == 0 && hi == 0) {
        const double v = p[spec->id];
        lo = v != 0 ? 0.5 * v : spec->min;
        hi = v != 0 ? 1.5 * v : std::min(spec->max, 1.0);
    }
    r.from->setText(qstr(formatValue(lo)));
    r.to->setText(qstr(formatValue(hi)));
}

void SweepAxesForm::set(const SweepAxisInput& first, const std::optional<SweepAxisInput>& second) {
    auto put = [](Row& r, const SweepAxisInput& in) {
        r.key->setCurrentIndex(r.key->findData(in.key));
        r.from->setText(qstr(formatValue(in.from)));
        r.to->setText(qstr(formatValue(in.to)));
        r.n->setValue(in.n);
        r.log->setChecked(in.log);
    };
    put(rows_[0], first);
    second_->setChecked(second.has_value());
    if (second) put(rows_[1], *second);
}

std::vector<study::SweepAxis> SweepAxesForm::axes() const {
    std::vector<study::SweepAxis> axes;
    for (int k = 0; k < (second_->isChecked() ? 2 : 1); ++k) {
        const Row& r = rows_[k];
        const QString key = r.key->currentData().toString();
        const ParamSpec* spec = findParam(key.toStdString());
        bool ok1 = false, ok2 = false;
        const double a = parseNumber(r.from, &ok1), b = parseNumber(r.to, &ok2);
        if (spec == nullptr) throw std::invalid_argument("sweep: unknown parameter " + key.toStdString());
        if (!ok1 || !ok2) throw std::invalid_argument("sweep " + key.toStdString() + ": from and to must be numbers");
        axes.push_back(study::rangeAxis(*spec, a, b, r.n->value(), r.log->isChecked()));
    }
    return axes;
}

bool SweepAxesForm::firstIsLog() const { return rows_[0].log->isChecked(); }

}  // namespace heavelab::ui
