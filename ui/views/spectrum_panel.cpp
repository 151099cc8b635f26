#include "ui/views/spectrum_panel.h"

#include <QComboBox>
#include <QElapsedTimer>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QShowEvent>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <exception>
#include <optional>

#include "model/analysis/peak_statistics.h"
#include "model/analysis/psd.h"
#include "ui/session/messages.h"
#include "ui/session/run_store.h"
#include "ui/views/charts/bode_chart.h"
#include "ui/views/message_label.h"
#include "ui/views/trace_catalog.h"
#include "ui/views/unit_choice.h"

namespace heavelab::ui {
namespace {

constexpr std::size_t kMinSamples = 64;   // fewer in the metric window: the whole record
constexpr double kMpmDuration = 10800.0;  // s: the sea state's three hours
constexpr double kFreqMaxHz = 20.0;       // the right edge, as the frequency response
constexpr double kDecadesShown = 8.0;     // the density's range below its peak
constexpr Sig kPeakSignals[] = {Sig::bit_load, Sig::rope_load};
constexpr int kRefreshMs = 2000;  // live refresh while shown and the run grows

// One lane's copied record of the signal shown and of the two loads.
struct LaneInput {
    std::vector<float> shown, bit, rope;  // as recorded (float32)
    double dt = 0, t0 = 0, t1 = 0;
};

// The three columns in one pass over the rows (one record look-up per row): this copy is the
// only part on the UI thread.
void copyColumns(const RunStore& s, Sig sig, long k0, long k1, LaneInput& in) {
    const auto n = static_cast<std::size_t>(k1 - k0);
    in.shown.reserve(n);
    in.bit.reserve(n);
    in.rope.reserve(n);
    for (long k = k0; k < k1; ++k) {
        const float* row = s.row(k);
        if (row == nullptr) continue;  // unreadable (the record was replaced): skipped
        in.shown.push_back(row[static_cast<std::size_t>(sig)]);
        in.bit.push_back(row[static_cast<std::size_t>(Sig::bit_load)]);
        in.rope.push_back(row[static_cast<std::size_t>(Sig::rope_load)]);
    }
}

std::vector<double> toDouble(const std::vector<float>& v) { return {v.begin(), v.end()}; }

QString g4(double v) {
    return QString::number(v, 'g', 4);
}

}  // namespace

struct SpectrumPanel::Result {
    Sig sig = Sig::bit_load;
    std::vector<LaneInput> lanes;
    std::vector<std::optional<Psd>> psd;
    std::vector<std::array<std::optional<PeakStatistics>, 2>> peaks;
    QString error;
};

SpectrumPanel::SpectrumPanel(QWidget* parent) : QWidget(parent) {
    auto* col = new QVBoxLayout(this);
    col->setContentsMargins(4, 4, 4, 4);
    col->setSpacing(2);
    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("Signal"), this));
    signal_ = new QComboBox(this);
    for (const TraceInfo& t : traceCatalog()) signal_->addItem(t.label, static_cast<int>(t.sig));
    signal_->setCurrentIndex(static_cast<int>(Sig::bit_load));
    signal_->setToolTip(tr("The recorded signal whose power spectral density is shown, per lane"));
    row->addWidget(signal_, 1);
    auto* update = new QPushButton(tr("Update"), this);
    update->setToolTip(tr("Recompute from the samples recorded so far"));
    row->addWidget(update);
    col->addLayout(row);
    info_ = makeInfoLabel(this);
    col->addWidget(info_);
    chart_ = new BodeChart(this);
    col->addWidget(chart_, 1);
    peaks_ = makeInfoLabel(this);
    peaks_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    col->addWidget(peaks_);
    rebuildCurves();
    chart_->setLogYAxis(1e-6, 1, tr("PSD"));
    timer_ = new QTimer(this);
    timer_->setInterval(kRefreshMs);
    connect(timer_, &QTimer::timeout, this, [this] {
        if (!isVisible()) return;
        for (std::size_t l = 0; l < stores_.size(); ++l)
            if (stores_[l]->rows() != shownRows_[l]) return refresh();
    });
    timer_->start();
    connect(update, &QPushButton::clicked, this, &SpectrumPanel::refresh);
    // the density and the peak statistics are drawn in the window's units (a paused run too)
    connect(&UnitChoice::instance(), &UnitChoice::changed, this, &SpectrumPanel::refresh);
    connect(signal_, &QComboBox::currentIndexChanged, this, [this] {
        rebuildCurves();
        refresh();
    });
}

SpectrumPanel::~SpectrumPanel() {
    if (job_.valid()) job_.wait();  // its result is posted to this panel
}

void SpectrumPanel::setStores(const std::vector<const RunStore*>& stores) {
    stores_.assign(stores.begin(),
                   stores.begin() + static_cast<long>(std::min<std::size_t>(stores.size(), 3)));
    shownRows_.fill(-1);
    rebuildCurves();
    if (isVisible()) refresh();
}

void SpectrumPanel::setParams(int lane, const Params& p) {
    if (lane >= 0 && lane < 3) params_[static_cast<std::size_t>(lane)] = p;
}

QString SpectrumPanel::info() const {
    return info_->text();
}
QString SpectrumPanel::peaks() const {
    return peaks_->text();
}

void SpectrumPanel::showEvent(QShowEvent* e) {
    QWidget::showEvent(e);
    refresh();
}

void SpectrumPanel::rebuildCurves() {
    static const Qt::PenStyle kLaneStyle[] = {Qt::SolidLine, Qt::DashLine, Qt::DotLine};
    const TraceInfo& t = traceInfo(static_cast<Sig>(signal_->currentData().toInt()));
    const QString name = t.label.section(QStringLiteral(" ("), 0, 0);
    std::vector<BodeChart::Curve> curves;
    const int lanes = std::max<int>(1, static_cast<int>(stores_.size()));
    for (int l = 0; l < lanes; ++l)
        curves.push_back(
            {lanes > 1 ? QStringLiteral("%1 \u00b7 %2").arg(name, QChar(u'A' + l)) : name, t.color,
             0, kLaneStyle[l]});
    chart_->setCurves(curves);
}

void SpectrumPanel::refresh() {
    if (job_.valid() || stores_.empty()) return;
    QElapsedTimer copyClock;
    copyClock.start();
    auto r = std::make_shared<Result>();
    r->sig = static_cast<Sig>(signal_->currentData().toInt());
    for (std::size_t l = 0; l < stores_.size(); ++l) {
        const RunStore& s = *stores_[l];
        shownRows_[l] = s.rows();
        LaneInput in;
        in.dt = s.dt();
        long k0 = s.lowerBound(params_[l][P::t_win0]);
        if (s.rows() - k0 < static_cast<long>(kMinSamples)) k0 = s.firstRow();
        const long k1 = s.rows();
        in.t0 = s.time(k0);
        in.t1 = s.time(std::max(k0, k1 - 1));
        if (k1 > k0) copyColumns(s, r->sig, k0, k1, in);
        r->lanes.push_back(std::move(in));
    }
    // a long record refreshes less often live: the copy takes at most 2 % of the UI thread
    timer_->setInterval(static_cast<int>(std::max<qint64>(kRefreshMs, 50 * copyClock.elapsed())));
    job_ = std::async(std::launch::async, [this, r] {
        for (const LaneInput& in : r->lanes) {
            std::optional<Psd> psd;
            std::array<std::optional<PeakStatistics>, 2> pk;
            try {
                if (in.shown.size() >= kMinSamples) psd = welchPsd(toDouble(in.shown), in.dt);
                if (in.bit.size() >= 2) pk[0] = peakStatistics(toDouble(in.bit), in.dt);
                if (in.rope.size() >= 2) pk[1] = peakStatistics(toDouble(in.rope), in.dt);
            } catch (const std::exception& e) {
                r->error = shortMessage(e.what());
            }
            r->psd.push_back(std::move(psd));
            r->peaks.push_back(pk);
        }
        // the destructor waits for this thread, so the panel outlives the post
        QMetaObject::invokeMethod(
            this, [this, r] { apply(r); }, Qt::QueuedConnection);
    });
}

void SpectrumPanel::apply(const std::shared_ptr<Result>& r) {
    job_.get();
    const TraceInfo& t = traceInfo(r->sig);
    const DisplayScale ds = displayScale(t.quantity, false);
    const double f2 = ds.factor * ds.factor;
    double hi = 0, fLo = 0, fHi = 0;
    for (std::size_t l = 0; l < r->psd.size(); ++l) {
        QList<QPointF> pts;
        if (const auto& p = r->psd[l]) {
            fLo = fLo == 0 ? p->resolution : std::min(fLo, p->resolution);
            for (std::size_t k = 1; k < p->f.size() && p->f[k] <= kFreqMaxHz; ++k) {
                const double v = p->density[k] * f2;
                if (!(v > 0)) continue;  // a log axis has no place for zero
                pts.append(QPointF(p->f[k], v));
                hi = std::max(hi, v);
                fHi = std::max(fHi, p->f[k]);
            }
        }
        chart_->setCurvePoints(static_cast<int>(l), pts);
    }
    const QString unit = ds.unit.isEmpty() ? QStringLiteral("1") : ds.unit;
    chart_->setLogYAxis(hi > 0 ? hi * std::pow(10.0, -kDecadesShown) : 1e-6, hi > 0 ? hi : 1,
                        tr("PSD [%1/Hz]").arg(unit + QChar(0x00b2)));  // "%1²" would read as %12
    if (fHi > fLo && fLo > 0) chart_->setFrequencyRange(fLo, fHi);

    const LaneInput& a = r->lanes.front();
    if (!r->error.isEmpty()) {
        info_->setText(tr("No spectrum: %1").arg(r->error));
    } else if (!r->psd.front()) {
        info_->setText(tr("No spectrum yet: lane A has recorded %1 samples; a spectrum needs %2.")
                           .arg(a.shown.size())
                           .arg(kMinSamples));
    } else {
        const QString desc = QString::fromStdString(describePsd(*r->psd.front()));
        QString label = t.label;
        label[0] = label[0].toUpper();
        info_->setText(tr("%1, t = %2 \u2013 %3 s%4: %5.")
                           .arg(label, QString::number(a.t0, 'f', 1), QString::number(a.t1, 'f', 1),
                                r->lanes.size() > 1 ? tr(" of lane A") : QString(), desc));
    }
    const DisplayScale fs = displayScale(Quantity::kForce, false);
    QStringList lines;
    for (std::size_t l = 0; l < r->peaks.size(); ++l) {
        QStringList parts;
        for (std::size_t i = 0; i < 2; ++i) {
            const auto& s = r->peaks[l][i];
            if (!s) continue;
            const double mpm = mostProbableMaximum(*s, kMpmDuration);
            const auto kn = [&fs](double v) {
                return QString::number(v * fs.factor, 'f', fs.decimals);
            };
            parts
                << tr("%1: \u03c3 %2 %3, T_z %4 s, largest %5 %3, most probable maximum in 3 h %6")
                       .arg(traceInfo(kPeakSignals[i]).label.section(QStringLiteral(" ("), 0, 0),
                            kn(s->std), fs.unit, g4(s->upcrossingPeriod), kn(s->observedMax),
                            std::isfinite(mpm) ? kn(mpm) + QLatin1Char(' ') + fs.unit
                                               : tr("\u2014"));
        }
        if (!parts.isEmpty())
            lines << (r->peaks.size() > 1
                          ? tr("Lane %1 \u2014 ").arg(QChar(u'A' + static_cast<int>(l)))
                          : QString()) +
                         parts.join(QStringLiteral("; "));
    }
    peaks_->setText(
        lines.isEmpty()
            ? QString()
            : lines.join(QLatin1Char('\n')) +
                  tr("\n(Rayleigh crests of a narrow-band Gaussian record; see the model "
                     "documentation for when this fails.)"));
    emit computed();
}

}  // namespace heavelab::ui
