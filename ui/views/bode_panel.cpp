#include "ui/views/bode_panel.h"

#include <QComboBox>
#include <QElapsedTimer>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <exception>

#include "model/analysis/frequency_response.h"
#include "model/physics/heave.h"
#include "model/analysis/modal.h"
#include "ui/session/messages.h"
#include "ui/session/session_types.h"
#include "ui/views/charts/bode_chart.h"
#include "ui/views/message_label.h"
#include "ui/views/trace_catalog.h"

namespace heavelab::ui {
namespace {

struct Shown {
    const char* output;  // linear-model output name
    Sig sig;             // its trace-catalog entry (colour, label)
    int axis;            // 0 forces, 1 the stroke
};
constexpr Shown kShown[] = {
    {"bit_load", Sig::bit_load, 0}, {"rope_load", Sig::rope_load, 0}, {"stroke", Sig::stroke, 1}};

double dB(double mag) { return 20.0 * std::log10(std::max(mag, 1e-300)); }

}  // namespace

BodePanel::BodePanel(QWidget* parent) : QWidget(parent) {
    auto* col = new QVBoxLayout(this);
    col->setContentsMargins(4, 4, 4, 4);
    col->setSpacing(2);
    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("From"), this));
    input_ = new QComboBox(this);
    input_->addItem(tr("vessel heave x1"), QStringLiteral("heave"));
    input_->addItem(tr("seal force on the compensator"), QStringLiteral("seal_force"));
    input_->setToolTip(tr("Heave: how the waves reach the string. Seal force: how the friction "
                          "spikes at each stroke reversal reach it."));
    row->addWidget(input_, 1);
    col->addLayout(row);
    info_ = makeInfoLabel(this);
    col->addWidget(info_);
    mag_ = new BodeChart(this);
    phase_ = new BodeChart(this);
    rebuildCurves();
    col->addWidget(mag_, 3);
    col->addWidget(phase_, 2);
    connect(input_, &QComboBox::currentIndexChanged, this, [this] { recompute(); });
    recompute();
}

QString BodePanel::message() const { return info_->property("error").toString(); }

void BodePanel::rebuildCurves() {
    static const Qt::PenStyle kLaneStyle[] = {Qt::SolidLine, Qt::DashLine, Qt::DotLine};
    std::vector<BodeChart::Curve> curves;
    for (const Shown& s : kShown) {
        const TraceInfo& t = traceInfo(s.sig);
        const QString name = t.label.section(QStringLiteral(" ("), 0, 0);
        for (int l = 0; l < lanes_; ++l)
            curves.push_back({lanes_ > 1 ? QStringLiteral("%1 \u00b7 %2").arg(name, QChar(u'A' + l)) : name,
                              t.color, s.axis, kLaneStyle[l]});
    }
    mag_->setCurves(curves);
    for (auto& c : curves) c.axis = 0;
    phase_->setCurves(curves);
}

void BodePanel::setLaneCount(int n) {
    if (n == lanes_) return;
    lanes_ = std::clamp(n, 1, 3);
    rebuildCurves();
    recompute();
}

void BodePanel::setParams(int lane, const Params& p) {
    if (lane < 0 || lane >= 3) return;
    params_[static_cast<std::size_t>(lane)] = p;
    if (lane < lanes_) recompute();
}

void BodePanel::recompute() {
    QElapsedTimer clock;
    clock.start();
    const QString input = input_->currentData().toString();
    const std::vector<double> grid = logFrequencyGrid(kDefaultFreqMinHz, kDefaultFreqMaxHz, kDefaultFreqCount);
    std::vector<FrequencyResponse> frs(static_cast<std::size_t>(lanes_));
    std::vector<ModalResult> modes(static_cast<std::size_t>(lanes_));
    QString why;
    for (int l = 0; l < lanes_; ++l) {
        try {
            frs[static_cast<std::size_t>(l)] =
                frequencyResponse(buildLinearModel(params_[static_cast<std::size_t>(l)]), input.toStdString(), grid);
            modes[static_cast<std::size_t>(l)] = calcModes(params_[static_cast<std::size_t>(l)]);
        } catch (const std::exception& e) {
            why += (why.isEmpty() ? QString() : QStringLiteral("; ")) +
                   (lanes_ > 1 ? QStringLiteral("lane %1: ").arg(laneName(l)) : QString()) + shortMessage(e.what());
        }
    }
    info_->setProperty("error", why);
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (int j = 0; j < 3 * lanes_; ++j) {
        const int i = j / lanes_;
        const FrequencyResponse& fr = frs[static_cast<std::size_t>(j % lanes_)];
        const OutputResponse* o = fr.find(kShown[i].output);
        QList<QPointF> m, ph;
        if (o != nullptr) {
            m.reserve(static_cast<qsizetype>(grid.size()));
            ph.reserve(static_cast<qsizetype>(grid.size()));
            for (std::size_t k = 0; k < grid.size(); ++k) {
                const double v = dB(o->mag[k]);
                m.append(QPointF(grid[k], v));
                ph.append(QPointF(grid[k], o->phaseDeg[k]));
                const int a = kShown[i].axis;
                lo[a] = std::min(lo[a], v);
                hi[a] = std::max(hi[a], v);
            }
        }
        mag_->setCurvePoints(j, m);
        phase_->setCurvePoints(j, ph);
    }
    if (lo[0] > hi[0]) {
        lo[0] = -100;
        hi[0] = 100;
    }
    if (lo[1] > hi[1]) {
        lo[1] = -10;
        hi[1] = 10;
    }
    const QString per = input == QLatin1String("heave") ? QStringLiteral("m") : QStringLiteral("N");
    mag_->setYAxis(0, lo[0], hi[0], tr("|H| [dB re 1 N/%1]").arg(per));
    mag_->setYAxis(1, lo[1], hi[1], tr("Stroke [dB re 1 m/%1]").arg(per));
    phase_->setYAxis(0, -180, 180, tr("Phase [\u00b0]"), 90.0);

    // every lane's natural frequencies, in its dash; labelled on the magnitude chart only, where
    // the curves leave room at the top (the phase curves run along +-180 degrees there)
    for (int l = 0; l < 3; ++l) {
        std::vector<std::pair<double, QString>> marks, lines;
        if (l < lanes_)
            for (const Mode& md : modes[static_cast<std::size_t>(l)].modes)
                if (md.freqHz > 0) {
                    const QString f = QStringLiteral("%1 Hz").arg(md.freqHz, 0, 'f', 2);
                    marks.emplace_back(md.freqHz, lanes_ > 1 ? QStringLiteral("%1 %2").arg(laneName(l), f) : f);
                    lines.emplace_back(md.freqHz, QString());
                }
        mag_->setMarkers(marks, l);
        phase_->setMarkers(lines, l);
    }
    double b0 = 0, b1 = 0;
    QString band;
    const Params& pa = params_[0];
    if (pa.heaveType() == HeaveType::kRegular) {
        const double fw = 1.0 / pa[P::heave_T];
        b0 = fw * 0.97;
        b1 = fw * 1.03;
        band = tr("wave %1 Hz").arg(fw, 0, 'f', 3);
    } else {
        // where S(omega) >= 5 % of its peak
        double peak = 0;
        std::vector<double> s(grid.size());
        for (std::size_t k = 0; k < grid.size(); ++k) {
            s[k] = jonswapSpectrum(2 * M_PI * grid[k], pa[P::Hs], pa[P::Tp], pa[P::gamma]);
            peak = std::max(peak, s[k]);
        }
        for (std::size_t k = 0; k < grid.size(); ++k)
            if (s[k] >= 0.05 * peak) {
                if (b0 == 0) b0 = grid[k];
                b1 = grid[k];
            }
        band = tr("JONSWAP sea");
    }
    mag_->setBand(b0, b1, band);
    phase_->setBand(b0, b1, QString());
    computeMs_ = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
    if (!why.isEmpty()) {
        info_->setText(tr("No frequency response for %1").arg(why));
        return;
    }
    info_->setText(tr("Small-signal model about the balanced equilibrium (contact closed; seal and "
                      "dolly friction as describing-function dampers at the heave amplitude). "
                      "Vertical lines: natural frequencies (each lane in its dash). Shaded: the waves."));
}

}  // namespace heavelab::ui
