#include "ui/views/param_control.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

#include "ui/views/unit_choice.h"

#include <algorithm>
#include <cmath>

#include "ui/views/message_label.h"

namespace heavelab::ui {
namespace {

QString number(double v) { return QString::number(v, 'g', 6); }

// Spin boxes take any typed number: a value outside the allowed range is refused by the control
// (its old value stays), where Qt's own range would drop the keys that leave it ("99999" -> 999).
constexpr double kTypedLimit = 1e15;

}  // namespace

ParamControl::ParamControl(P id, QWidget* parent)
    : QWidget(parent), id_(id), unit_(displayUnit(id)) {
    const ParamSpec& s = spec();
    const bool custom = s.sliderMin != 0 || s.sliderMax != 0;
    min_ = custom ? s.sliderMin : s.min;
    max_ = custom ? s.sliderMax : s.max;
    log_ = s.scale == SliderScale::kLog && min_ > 0;
    value_ = s.def;

    auto* col = new QVBoxLayout(this);
    col->setContentsMargins(0, 0, 0, 0);
    col->setSpacing(2);
    auto* row = new QHBoxLayout;
    row->setSpacing(6);
    col->addLayout(row);
    refused_ = new QLabel(this);
    refused_->setObjectName(QStringLiteral("refusedValue"));
    makeMessageLabel(*refused_);
    refused_->setStyleSheet(QStringLiteral("color: #b03a2e;"));
    refused_->hide();
    col->addWidget(refused_);
    const QString tip = toolTipText();
    setToolTip(tip);

    switch (s.kind) {
        case ParamKind::kBool:
            check_ = new QCheckBox(qstr(s.label), this);
            check_->setToolTip(tip);
            row->addWidget(check_);
            connect(check_, &QCheckBox::toggled, this, [this](bool on) { userChanged(on ? 1.0 : 0.0); });
            break;
        case ParamKind::kChoice: {
            combo_ = new QComboBox(this);
            combo_->setToolTip(tip);
            for (std::string_view c : paramChoices(id)) {
                QString text = qstr(c);
                if (c == "regular") text = tr("Regular (one sinusoid)");
                if (c == "jonswap") text = tr("Irregular sea (JONSWAP)");
                if (c == "single") text = tr("Single frequency");
                if (c == "spectrum") text = tr("Over the sea spectrum");
                if (c == "none") text = tr("None (the wave is the heave)");
                if (c == "semisub") text = tr("Semisubmersible (built-in RAO)");
                if (c == "drillship") text = tr("Drillship (built-in RAO)");
                if (c == "file") text = id == P::heave_type ? tr("Measured (heave_file)") : tr("RAO table (vessel_rao)");
                combo_->addItem(text);
            }
            row->addWidget(combo_, 1);
            connect(combo_, &QComboBox::currentIndexChanged, this,
                    [this](int i) { userChanged(static_cast<double>(i)); });
            break;
        }
        case ParamKind::kInt:
            intBox_ = new QSpinBox(this);
            intBox_->setToolTip(tip);
            intBox_->setKeyboardTracking(false);
            if (!unit_.unit.isEmpty()) intBox_->setSuffix(QLatin1Char(' ') + unit_.unit);
            // as wide as the slider range needs, then open to any typed number
            intBox_->setRange(static_cast<int>(std::max(min_, -2.0e9)), static_cast<int>(std::min(max_, 2.0e9)));
            intBox_->setMinimumWidth(intBox_->sizeHint().width());
            intBox_->setMaximumWidth(intBox_->sizeHint().width());
            intBox_->setRange(-2000000000, 2000000000);
            row->addWidget(intBox_, 1);
            connect(intBox_, &QSpinBox::valueChanged, this,
                    [this](int v) { typed(static_cast<double>(v)); });
            break;
        case ParamKind::kReal: {
            slider_ = new QSlider(Qt::Horizontal, this);
            slider_->setRange(0, kSliderSteps);
            slider_->setToolTip(tip);
            slider_->setMinimumWidth(60);
            spin_ = new QDoubleSpinBox(this);
            spin_->setToolTip(tip);
            spin_->setKeyboardTracking(false);
            spin_->setAccelerated(true);
            configureSpin();
            row->addWidget(slider_, 1);
            row->addWidget(spin_, 0);
            connect(slider_, &QSlider::valueChanged, this, [this](int pos) {
                const double si = fromSlider(pos);
                const QSignalBlocker block(spin_);
                spin_->setValue(unit_.toShown(si));
                userChanged(si);
            });
            connect(spin_, &QDoubleSpinBox::valueChanged, this,
                    [this](double shown) { typed(unit_.toSi(shown)); });
            break;
        }
    }
    setValue(s.derivable ? 0.0 : s.def);
    connect(&UnitChoice::instance(), &UnitChoice::changed, this, &ParamControl::applyUnits);
}

void ParamControl::configureSpin() {
    const double dlo = unit_.toShown(min_), dhi = unit_.toShown(max_);
    const double span = std::abs(dhi - dlo);
    int dec = unit_.decimals;
    if (dec < 0) dec = std::clamp(3 - static_cast<int>(std::floor(std::log10(std::max(span, 1e-12)))), 0, 6);
    spin_->setDecimals(dec);
    spin_->setRange(std::min(dlo, dhi), std::max(dlo, dhi));
    spin_->setSingleStep(
        std::max(std::pow(10.0, std::floor(std::log10(std::max(span, 1e-12))) - 1), std::pow(10.0, -dec)));
    spin_->setSuffix(unit_.unit.isEmpty() ? QString() : QLatin1Char(' ') + unit_.unit);
    // as wide as the slider range needs, then open to any typed number (typed() refuses or takes it)
    spin_->setFixedWidth(std::max(96, spin_->sizeHint().width()));
    spin_->setRange(-kTypedLimit, kTypedLimit);
}

void ParamControl::applyUnits() {
    unit_ = displayUnit(id_);
    const QString tip = toolTipText();
    setToolTip(tip);
    for (QWidget* w : std::initializer_list<QWidget*>{slider_, spin_, intBox_, check_, combo_})
        if (w != nullptr) w->setToolTip(tip);
    if (intBox_ != nullptr) intBox_->setSuffix(unit_.unit.isEmpty() ? QString() : QLatin1Char(' ') + unit_.unit);
    if (spin_ != nullptr) {
        const QSignalBlocker block(spin_);
        configureSpin();
    }
    // the stored SI value stays as it is: only its picture changes
    showValue(value_);
}

QString ParamControl::labelText() const {
    const QString label = qstr(spec().label);
    if (unit_.unit.isEmpty() || spec().kind == ParamKind::kBool || spec().kind == ParamKind::kChoice)
        return label;
    return QStringLiteral("%1 [%2]").arg(label, unit_.unit);
}

QString ParamControl::toolTipText() const {
    const ParamSpec& s = spec();
    QString range;
    if (s.kind == ParamKind::kBool) range = tr("on / off");
    else if (s.kind == ParamKind::kChoice) {
        QStringList names;
        for (std::string_view c : paramChoices(id_)) names << qstr(c);
        range = names.join(tr(" or "));
    }
    else
        range = tr("%1 to %2 %3").arg(number(unit_.toShown(min_)), number(unit_.toShown(max_)), unit_.unit);
    QString doc = qstr(s.doc).toHtmlEscaped();
    if (doc.isEmpty()) doc = qstr(s.label).toHtmlEscaped();
    return QStringLiteral("<b>%1</b> <tt>%2</tt><br>%3<br><i>Range here: %4</i>")
        .arg(qstr(s.label).toHtmlEscaped(), qstr(s.key), doc, range.trimmed());
}

QString ParamControl::allowedText() const {
    const ParamSpec& s = spec();
    const double a = unit_.toShown(s.min), b = unit_.toShown(s.max);
    const double lo = std::min(a, b), hi = std::max(a, b);
    return tr("%1 to %2 %3").arg(number(lo), number(hi), unit_.unit).trimmed();
}

bool ParamControl::allowed(double si) const {
    const ParamSpec& s = spec();
    return si >= std::min(s.min, s.max) && si <= std::max(s.min, s.max);
}

void ParamControl::typed(double si) {
    if (!allowed(si)) {
        refused_->setText(tr("%1 refused: allowed %2")
                              .arg((number(unit_.toShown(si)) + QLatin1Char(' ') + unit_.unit).trimmed(), allowedText()));
        refused_->show();
        showValue(value_);  // the old value stays, nothing is sent
        return;
    }
    refused_->hide();
    if (slider_ != nullptr) {
        const QSignalBlocker block(slider_);
        slider_->setValue(toSlider(si));
    }
    userChanged(si);
}

QString ParamControl::refusedText() const { return refused_->isHidden() ? QString() : refused_->text(); }

int ParamControl::toSlider(double si) const {
    double f = 0;
    if (log_) f = std::log(std::max(si, min_) / min_) / std::log(max_ / min_);
    else f = (si - min_) / (max_ - min_);
    return static_cast<int>(std::lround(std::clamp(f, 0.0, 1.0) * kSliderSteps));
}

double ParamControl::fromSlider(int pos) const {
    const double f = static_cast<double>(pos) / kSliderSteps;
    double si = log_ ? min_ * std::pow(max_ / min_, f) : min_ + f * (max_ - min_);
    // round to what the spin box can show, so slider and spin box agree exactly
    if (spin_ != nullptr) {
        const double q = std::pow(10.0, spin_->decimals());
        si = unit_.toSi(std::round(unit_.toShown(si) * q) / q);
    }
    return std::clamp(si, std::min(min_, max_), std::max(min_, max_));
}

void ParamControl::showValue(double si) {
    if (check_ != nullptr) {
        const QSignalBlocker b(check_);
        check_->setChecked(si != 0.0);
    } else if (combo_ != nullptr) {
        const QSignalBlocker b(combo_);
        combo_->setCurrentIndex(static_cast<int>(si));
    } else if (intBox_ != nullptr) {
        const QSignalBlocker b(intBox_);
        intBox_->setValue(static_cast<int>(std::clamp(si, -2.0e9, 2.0e9)));
    } else if (spin_ != nullptr) {
        const QSignalBlocker b1(spin_);
        const QSignalBlocker b2(slider_);
        spin_->setValue(unit_.toShown(si));
        slider_->setValue(toSlider(si));
    }
}

void ParamControl::setValue(double si) {
    value_ = si;
    refused_->hide();
    showValue(si);
}

void ParamControl::edit(double si) {
    setValue(si);
    emit edited(id_, si);
}

void ParamControl::userChanged(double si) {
    if (si == value_) return;
    value_ = si;
    emit edited(id_, si);
}

}  // namespace heavelab::ui
