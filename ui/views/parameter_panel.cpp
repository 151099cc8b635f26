#include "ui/views/parameter_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <exception>

#include "model/physics/feedforward.h"
#include "ui/views/param_control.h"
#include "ui/views/unit_choice.h"

namespace heavelab::ui {
namespace {

QGroupBox* group(const QString& title, QFormLayout*& form, QWidget* parent) {
    auto* box = new QGroupBox(title, parent);
    form = new QFormLayout(box);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    // a narrow dock puts long labels above their control instead of widening the dock
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    form->setLabelAlignment(Qt::AlignLeft | Qt::AlignVCenter);
    form->setContentsMargins(8, 6, 8, 6);
    form->setVerticalSpacing(4);
    return box;
}

}  // namespace

ParameterPanel::ParameterPanel(std::function<Params(int)> modelParams, QWidget* parent)
    : QWidget(parent), model_(std::move(modelParams)) {
    auto* col = new QVBoxLayout(this);
    col->setContentsMargins(4, 4, 4, 4);
    col->setSpacing(6);
    QFormLayout* f = nullptr;

    // ---- lane (shown only with comparison lanes)
    laneRow_ = new QWidget(this);
    {
        auto* h = new QHBoxLayout(laneRow_);
        h->setContentsMargins(0, 0, 0, 0);
        h->addWidget(new QLabel(tr("Edit lane"), laneRow_));
        laneBox_ = new QComboBox(laneRow_);
        laneBox_->setObjectName(QStringLiteral("laneBox"));
        laneBox_->setToolTip(tr("The lane whose parameters these controls show and change. The sea "
                                "(heave keys except the vessel), t_end, the metric window and dt_out "
                                "are lane A's for every lane; each lane has its own vessel."));
        h->addWidget(laneBox_, 1);
        connect(laneBox_, &QComboBox::currentIndexChanged, this, [this](int i) {
            if (i < 0) return;
            setParams(model_(i));
            emit laneChanged(i);
        });
    }
    col->addWidget(laneRow_);
    setLaneCount(1);

    // ---- well and formation
    col->addWidget(group(tr("Well and formation"), f, this));
    add(f, P::D_sea);
    add(f, P::D_drill);
    add(f, P::k6);
    {
        auto* row = new QWidget(this);
        auto* h = new QHBoxLayout(row);
        h->setContentsMargins(0, 0, 0, 0);
        h->setSpacing(4);
        const char* names[3] = {QT_TR_NOOP("Soft"), QT_TR_NOOP("Medium-hard"), QT_TR_NOOP("Very hard")};
        const double values[3] = {kSoftK6, kMediumHardK6, kVeryHardK6};
        for (int i = 0; i < 3; ++i) {
            auto* b = new QPushButton(tr(names[i]), row);
            b->setCheckable(true);
            const double k6 = values[i];
            const auto tip = [b, k6] {
                const UnitScale u = displayUnit(P::k6);
                b->setToolTip(tr("Formation stiffness k6 = %1 %2 (paper Sec. 4)").arg(u.toShown(k6), 0, 'g', 4).arg(u.unit));
            };
            tip();
            connect(&UnitChoice::instance(), &UnitChoice::changed, b, tip);
            connect(b, &QPushButton::clicked, this, [this, k6] { control(P::k6)->edit(k6); });
            formation_[static_cast<std::size_t>(i)] = b;
            h->addWidget(b);
        }
        f->addRow(tr("Hardness"), row);
    }
    add(f, P::W_bit);

    // ---- compensation
    col->addWidget(group(tr("Heave compensation"), f, this));
    add(f, P::active_on);
    add(f, P::linear_seal);
    {
        delayOn_ = new QCheckBox(tr("Transport delay [ms]"), this);
        delayOn_->setToolTip(tr("Hydraulic transport delay tau_d between swash plate and pump "
                                "(2nd-order Pade approximant). Off = 0 s; on = 10-150 ms."));
        auto* delay = new ParamControl(P::tau_d, this);
        controls_[P::tau_d] = delay;
        connect(delay, &ParamControl::edited, this, &ParameterPanel::onEdited);
        f->addRow(delayOn_, delay);
        connect(delayOn_, &QCheckBox::toggled, this, [this](bool on) {
            ParamControl* c = control(P::tau_d);
            const double v = on ? (c->value() >= 0.01 ? c->value() : kDefaultDelay) : 0.0;
            if (on) c->setValue(v);
            onEdited(P::tau_d, v);
        });
        retune_ = new QPushButton(tr("Retune feed-forward"), this);
        retune_->setToolTip(tr("Set ks2 and ks3 from the feed-forward design rule for the current "
                               "delay, heave period and amplitude (the chain x1 -> x5 becomes "
                               "exactly -1 at the wave frequency)."));
        gains_ = new QLabel(this);
        gains_->setTextInteractionFlags(Qt::TextSelectableByMouse);
        connect(retune_, &QPushButton::clicked, this, &ParameterPanel::retuneFeedForward);
        f->addRow(retune_, gains_);
        add(f, P::ff_design);  // what Retune designs for: the wave frequency, or the sea spectrum
    }

    // ---- impedance sub
    col->addWidget(group(tr("Impedance sub"), f, this));
    add(f, P::sub_on);
    add(f, P::k_bs);
    add(f, P::F_pre);
    add(f, P::F_bs);
    add(f, P::m_bs);

    // ---- heave
    col->addWidget(group(tr("Vessel heave"), f, this));
    add(f, P::heave_type);
    add(f, P::vessel);
    add(f, P::heave_amp);
    add(f, P::heave_T);
    add(f, P::Hs);
    add(f, P::Tp);
    add(f, P::gamma);
    add(f, P::seed);

    // ---- advanced
    col->addWidget(group(tr("Advanced"), f, this));
    add(f, P::ks2);
    add(f, P::ks3);
    add(f, P::F1);
    add(f, P::c1);
    add(f, P::kh);
    add(f, P::V0);
    add(f, P::c6);
    add(f, P::y_ref_offset);
    col->addStretch(1);

    setParams(model_(0));
}

int ParameterPanel::lane() const { return std::max(0, laneBox_->currentIndex()); }

void ParameterPanel::setLaneCount(int n) {
    const QSignalBlocker b(laneBox_);
    const int keep = std::min(lane(), n - 1);
    laneBox_->clear();
    for (int i = 0; i < n; ++i) laneBox_->addItem(tr("Lane %1").arg(QChar(u'A' + i)));
    laneBox_->setCurrentIndex(keep);
    laneRow_->setVisible(n > 1);
    if (keep != lane()) setParams(model_(keep));
}

ParamControl* ParameterPanel::add(QFormLayout* form, P id) {
    auto* c = new ParamControl(id, this);
    controls_[id] = c;
    connect(c, &ParamControl::edited, this, &ParameterPanel::onEdited);
    const ParamKind kind = paramSpec(id).kind;
    if (kind == ParamKind::kBool) {
        form->addRow(c);
    } else {
        auto* label = new QLabel(c->labelText(), this);
        label->setToolTip(c->toolTipText());
        label->setBuddy(c);
        connect(&UnitChoice::instance(), &UnitChoice::changed, label, [label, c] {
            label->setText(c->labelText());
            label->setToolTip(c->toolTipText());
        });
        form->addRow(label, c);
    }
    return c;
}

ParamControl* ParameterPanel::control(P id) const {
    const auto it = controls_.find(id);
    return it == controls_.end() ? nullptr : it->second;
}

double ParameterPanel::shownValue(P id) const {
    const ParamControl* c = control(id);
    return c != nullptr ? c->value() : model_(lane())[id];
}

void ParameterPanel::setParams(const Params& p) {
    for (auto& [id, c] : controls_) {
        if (id == P::tau_d && p[id] == 0.0) continue;  // keep the last delay for "on" again
        c->setValue(p[id]);
    }
    {
        const QSignalBlocker b(delayOn_);
        delayOn_->setChecked(p[P::tau_d] > 0.0);
    }
    updateEnabled();
}

void ParameterPanel::onEdited(P id, double si) {
    if (id == P::tau_d && !delayOn_->isChecked() && si != 0.0) {
        // moving the delay slider while off switches it on
        const QSignalBlocker b(delayOn_);
        delayOn_->setChecked(true);
    }
    try {
        checkParamValue(paramSpec(id), si);
    } catch (const std::exception& e) {
        emit message(shortMessage(e.what()));
        if (ParamControl* c = control(id)) c->setValue(model_(lane())[id]);
        return;
    }
    updateEnabled();
    emit editRequested(lane(), id, si);
}

void ParameterPanel::retuneFeedForward() {
    FeedForwardGains g;
    Params p = model_(lane());
    try {
        for (const auto& [id, c] : controls_) p.set(id, c->value());
        if (!delayOn_->isChecked()) p.set(P::tau_d, 0.0);
        g = designFeedForward(p);
    } catch (const std::exception& e) {
        emit message(tr("Feed-forward retune failed: %1").arg(shortMessage(e.what())));
        return;
    }
    control(P::ks2)->edit(g.ks2);
    control(P::ks3)->edit(g.ks3);
    emit message(tr("Feed-forward retuned for tau_d = %1 ms: ks2 = %2, ks3 = %3 s")
                     .arg(p[P::tau_d] * 1e3, 0, 'f', 0)
                     .arg(g.ks2, 0, 'f', 6)
                     .arg(g.ks3, 0, 'f', 6));
}

void ParameterPanel::updateEnabled() {
    const bool sub = shownValue(P::sub_on) != 0.0;
    for (P id : {P::k_bs, P::F_pre, P::F_bs, P::m_bs}) control(id)->setEnabled(sub);
    const int heave = static_cast<int>(shownValue(P::heave_type));
    const bool jonswap = heave == static_cast<int>(HeaveType::kJonswap);
    const bool regular = heave == static_cast<int>(HeaveType::kRegular);
    for (P id : {P::heave_amp, P::heave_T}) control(id)->setEnabled(regular);
    for (P id : {P::Hs, P::Tp, P::gamma, P::seed}) control(id)->setEnabled(jonswap);
    control(P::vessel)->setEnabled(heave != static_cast<int>(HeaveType::kFile));  // measured: no RAO
    const bool active = shownValue(P::active_on) != 0.0;
    delayOn_->setEnabled(active);
    retune_->setEnabled(active);
    control(P::tau_d)->setEnabled(active && delayOn_->isChecked());
    gains_->setText(tr("ks2 = %1, ks3 = %2 s")
                        .arg(shownValue(P::ks2), 0, 'f', 4)
                        .arg(shownValue(P::ks3), 0, 'f', 4));
    updateFormationButtons();
}

void ParameterPanel::updateFormationButtons() {
    const double k6 = shownValue(P::k6);
    const double values[3] = {kSoftK6, kMediumHardK6, kVeryHardK6};
    for (std::size_t i = 0; i < 3; ++i)
        formation_[i]->setChecked(std::abs(k6 - values[i]) < 1e-6 * values[i]);
}

}  // namespace heavelab::ui
