#include "ui/session/run_recipe.h"

#include <QSaveFile>

#include <exception>
#include <sstream>

#include "model/csv_writer.h"
#include "model/simulation.h"

namespace heavelab::ui {
namespace {

class CsvOut : public SampleSink {
public:
    CsvOut(QSaveFile& file, long rows, const std::function<void(long, long)>& progress,
           const std::atomic<bool>& cancel)
        : file_(file), rows_(rows), progress_(progress), cancel_(cancel) {
        writeCsvHeader(buf_);
    }
    void onSample(const Sample& s) override {
        if (n_ >= rows_ || stop_) return;
        writeCsvRow(buf_, s);
        if (++n_ % 8192 == 0) {
            flush();
            if (progress_) progress_(n_, rows_);
            if (cancel_.load()) stop_ = true;
        }
    }
    bool flush() {
        const std::string_view v = buf_.view();
        const bool ok = file_.write(v.data(), static_cast<qint64>(v.size())) == static_cast<qint64>(v.size());
        buf_.str(std::string());
        if (!ok) stop_ = true;
        return ok;
    }
    long count() const { return n_; }
    bool stopped() const { return stop_; }

private:
    QSaveFile& file_;
    long rows_;
    const std::function<void(long, long)>& progress_;
    const std::atomic<bool>& cancel_;
    std::ostringstream buf_;
    long n_ = 0;
    bool stop_ = false;
};

}  // namespace

QString writeRecipeCsv(const RunRecipe& recipe, long rows, const QString& path,
                       const std::function<void(long, long)>& progress,
                       const std::atomic<bool>& cancel) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
    CsvOut out(file, rows, progress, cancel);
    try {
        Simulation sim(recipe.initial);
        const double dt = recipe.initial[P::dt_out];
        sim.advanceTo(0.0, out);
        for (const RecipeEdit& e : recipe.edits) {
            if (e.k >= rows || out.stopped()) break;
            // chunked like the live run would be irrelevant: output is chunk-independent
            while (sim.sampleIndex() < e.k && !out.stopped())
                sim.advanceTo(std::min(static_cast<double>(e.k), static_cast<double>(sim.sampleIndex() + 20000)) * dt, out);
            sim.setParams(e.params);
        }
        const double dtNow = sim.params()[P::dt_out];
        while (out.count() < rows && !out.stopped())
            sim.advanceTo(static_cast<double>(std::min(rows - 1, sim.sampleIndex() + 20000)) * dtNow, out);
    } catch (const SimulationError&) {
        // the live run failed at the same point: what was recorded is what we write
    } catch (const std::exception& e) {
        file.cancelWriting();
        return QStringLiteral("cannot recompute the run: %1").arg(QString::fromUtf8(e.what()));
    }
    if (cancel.load()) {
        file.cancelWriting();
        return QStringLiteral("cancelled");
    }
    if (!out.flush() || out.stopped()) {
        file.cancelWriting();
        return QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
    }
    if (!file.commit()) return QStringLiteral("cannot save %1: %2").arg(path, file.errorString());
    if (progress) progress(out.count(), rows);
    return {};
}

}  // namespace heavelab::ui
