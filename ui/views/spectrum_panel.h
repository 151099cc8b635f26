// SpectrumPanel: the spectrum of a recorded signal beside the time series, one curve per lane
// (A solid, B dashed, C dotted): Welch PSD (model/analysis/psd.h: Hann window, 50 % overlap,
// segments of about a quarter of the record) over the metric window recorded so far (t_win0 to
// the latest sample; the whole record while that holds too few samples), log-log, in display
// units squared per Hz. Below it, each lane's peak statistics of bit load and rope load
// (model/analysis/peak_statistics.h: standard deviation, up-crossing period, largest value and
// the most probable maximum in three hours). Recomputed when shown, when the signal or the lanes
// change and, while shown and the run grows, every two seconds (less often for a record so long
// that copying it would take more than 2 % of the UI thread).
// Thread: UI thread; the records are copied on it, the spectra computed on a thread of their own.
#pragma once

#include <QString>
#include <QWidget>

#include <array>
#include <future>
#include <memory>
#include <vector>

#include "model/physics/params.h"

class QComboBox;
class QLabel;
class QTimer;

namespace heavelab::ui {

class BodeChart;
class RunStore;

class SpectrumPanel : public QWidget {
    Q_OBJECT
public:
    explicit SpectrumPanel(QWidget* parent = nullptr);
    ~SpectrumPanel() override;

    void setStores(const std::vector<const RunStore*>& stores);  // one per lane, A first
    void setParams(int lane, const Params& p);                   // its metric window start
    QComboBox* signalBox() const { return signal_; }
    BodeChart* chart() const { return chart_; }
    QString info() const;   // what is shown and how it was estimated, or why nothing is
    QString peaks() const;  // the lanes' peak statistics
    bool busy() const { return job_.valid(); }
    void refresh();  // copies the records and starts the computation (if none is running)

signals:
    void computed();  // a new spectrum is shown

protected:
    void showEvent(class QShowEvent* e) override;

private:
    struct Result;
    void apply(const std::shared_ptr<Result>& r);
    void rebuildCurves();

    std::vector<const RunStore*> stores_;
    std::array<Params, 3> params_{};
    std::array<long, 3> shownRows_{};  // each lane's rows at the last computation
    QComboBox* signal_ = nullptr;
    QLabel* info_ = nullptr;
    QLabel* peaks_ = nullptr;
    BodeChart* chart_ = nullptr;
    QTimer* timer_ = nullptr;
    std::future<void> job_;
};

}  // namespace heavelab::ui
