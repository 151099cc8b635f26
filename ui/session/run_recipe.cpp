#include "ui/session/run_recipe.h"

#include <QFile>

#include <filesystem>
#include <memory>

#include <exception>
#include <sstream>

#include "model/io/csv_writer.h"
#include "model/util/output_file.h"
#include "model/run/simulation.h"

namespace heavelab::ui {
namespace {

class CsvOut : public SampleSink {
public:
    CsvOut(std::ostream& file, long rows, long doneBefore, long total, const std::string& prefix,
           const std::function<void(long, long)>& progress, const std::atomic<bool>& cancel)
        : file_(file), rows_(rows), done_(doneBefore), total_(total), prefix_(prefix),
          progress_(progress), cancel_(cancel) {}
    void onSample(const Sample& s) override {
        if (n_ >= rows_ || stop_) return;
        buf_ << prefix_;
        writeCsvRow(buf_, s);
        if (++n_ % 8192 == 0) {
            flush();
            if (progress_) progress_(done_ + n_, total_);
            if (cancel_.load()) stop_ = true;
        }
    }
    std::ostringstream& buffer() { return buf_; }
    bool flush() {
        const std::string_view v = buf_.view();
        file_.write(v.data(), static_cast<std::streamsize>(v.size()));
        const bool ok = file_.good();
        buf_.str(std::string());
        if (!ok) stop_ = true;
        return ok;
    }
    long count() const { return n_; }
    bool stopped() const { return stop_; }

private:
    std::ostream& file_;
    long rows_;
    long done_, total_;
    std::string prefix_;
    const std::function<void(long, long)>& progress_;
    const std::atomic<bool>& cancel_;
    std::ostringstream buf_;
    long n_ = 0;
    bool stop_ = false;
};

// Replays one recipe into out; false if it could not be recomputed (err says why).
bool replayInto(const RunRecipe& recipe, long rows, SampleSink& out, const std::function<long()>& count,
                const std::function<bool()>& stopped, QString& err) {
    try {
        Simulation sim(recipe.initial);
        // the run's timed events, known from t = 0: the live run added them quietly
        // (Simulation::addEvent), so this is the same trajectory
        if (!recipe.events.empty()) sim.setEventSchedule(EventSchedule(recipe.events));
        const double dt = recipe.initial[P::dt_out];
        sim.advanceTo(0.0, out);
        for (const RecipeEdit& e : recipe.edits) {
            if (e.k >= rows || stopped()) break;
            // the output does not depend on where advanceTo() chunks end (tests/model)
            while (sim.sampleIndex() < e.k && !stopped())
                sim.advanceTo(static_cast<double>(std::min(e.k, sim.sampleIndex() + 20000)) * dt, out);
            sim.setParams(e.params);
            if (e.reschedule) sim.setEventSchedule(EventSchedule(e.events));
            if (e.snapshot) (void)sim.snapshot();
        }
        const double dtNow = sim.params()[P::dt_out];
        while (count() < rows && !stopped())
            sim.advanceTo(static_cast<double>(std::min(rows - 1, sim.sampleIndex() + 20000)) * dtNow, out);
    } catch (const SimulationError&) {
        // the live run failed at the same point: what was recorded is what we write
    } catch (const std::exception& e) {
        err = QStringLiteral("cannot recompute the run: %1").arg(QString::fromUtf8(e.what()));
        return false;
    }
    return true;
}

bool replay(const RunRecipe& recipe, long rows, CsvOut& out, QString& err) {
    return replayInto(recipe, rows, out, [&] { return out.count(); }, [&] { return out.stopped(); }, err);
}

}  // namespace

QString writeLanesCsv(const std::vector<LaneRecipe>& lanes, long rows, const QString& path,
                      const std::function<void(long, long)>& progress,
                      const std::atomic<bool>& cancel) {
    // the model's one atomic writer: symlinks followed, devices written in place, "-" = stdout
    std::unique_ptr<OutputFile> file;
    try {
        file = std::make_unique<OutputFile>(std::filesystem::path(QFile::encodeName(path).toStdString()));
    } catch (const std::exception& e) {
        return QString::fromUtf8(e.what());
    }
    std::ostream& os = file->stream();
    const QString writeError = QStringLiteral("cannot write %1").arg(path);
    const bool laneColumn = lanes.size() > 1 || (lanes.size() == 1 && !lanes.front().label.isEmpty());
    {
        std::ostringstream header;
        if (laneColumn) header << "lane,";
        writeCsvHeader(header);
        os << header.str();
        if (!os.good()) return writeError;  // ~OutputFile discards the temporary file
    }
    const long total = rows * static_cast<long>(lanes.size());
    long done = 0;
    for (const LaneRecipe& lane : lanes) {
        CsvOut out(os, rows, done, total, laneColumn ? lane.label.toStdString() + "," : std::string(),
                   progress, cancel);
        QString err;
        if (!replay(lane.recipe, rows, out, err)) return err;
        if (cancel.load()) return QStringLiteral("cancelled");
        if (!out.flush() || out.stopped()) return writeError;
        done += out.count();
    }
    try {
        file->commit();
    } catch (const std::exception& e) {
        return QString::fromUtf8(e.what());
    }
    if (progress) progress(done, total);
    return {};
}

QString writeRecipeCsv(const RunRecipe& recipe, long rows, const QString& path,
                       const std::function<void(long, long)>& progress,
                       const std::atomic<bool>& cancel) {
    return writeLanesCsv({{QString(), recipe}}, rows, path, progress, cancel);
}

}  // namespace heavelab::ui

namespace heavelab::ui {

QString replayRecipe(const RunRecipe& recipe, long rows, SampleSink& sink, const std::atomic<bool>& cancel) {
    struct Counted : SampleSink {
        SampleSink& to;
        long rows, n = 0;
        Counted(SampleSink& t, long r) : to(t), rows(r) {}
        void onSample(const Sample& s) override {
            if (n < rows) to.onSample(s);
            ++n;
        }
        void onEvent(const ContactEvent& e) override { to.onEvent(e); }
        void onScheduledEvent(const ScenarioEvent& e, double t) override {
            if (n < rows) to.onScheduledEvent(e, t);
        }
    } counted(sink, rows);
    QString err;
    if (!replayInto(recipe, rows, counted, [&] { return counted.n; }, [&] { return cancel.load(); }, err)) return err;
    if (cancel.load()) return QStringLiteral("cancelled");
    return {};
}

}  // namespace heavelab::ui
