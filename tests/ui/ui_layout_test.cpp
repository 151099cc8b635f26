// Issue "charts that hold up": after any resize the charts look exactly as in a window started
// at that size; the wheel over the Parameters dock scrolls instead of editing; KPIs clear on
// every restart and load; the run record is compact and goes away; a saved, edited scenario has
// its own identity; every signal can be plotted; long messages are shortened.
#include <QAbstractSlider>
#include <QApplication>
#include <QDir>
#include <QDirIterator>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QMenu>
#include <QMessageBox>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSlider>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>
#include <QToolButton>
#include <QWheelEvent>

#include <cmath>
#include <memory>

#include "model/scenario.h"
#include "ui/session/run_store.h"
#include "ui/session/sim_controller.h"
#include "ui/views/charts/chart_widget.h"
#include "ui/views/kpi_panel.h"
#include "ui/views/main_window.h"
#include "ui/views/param_control.h"
#include "ui/views/parameter_panel.h"
#include "ui/views/plot_panel.h"
#include "ui_test_util.h"

using namespace heavelab;
using namespace heavelab::ui;
using heavelab::ui::test::waitUntil;

namespace {

constexpr double kDt = 0.005;

std::unique_ptr<MainWindow> makeWindow(QSize size, const QString& recordBase = QString()) {
    MainWindow::Options o;
    o.useSettings = false;
    o.interactive = false;
    o.recordBase = recordBase;
    auto w = std::make_unique<MainWindow>(o);
    w->resize(size);
    w->show();
    return w;
}

bool loadAndWait(MainWindow& w, const char* id) {
    const auto before = w.controller().status().runId;
    if (!w.loadPreset(QString::fromLatin1(id))) return false;
    return waitUntil([&] {
        return w.controller().status().runId > before && w.controller().params() == presetById(id).params;
    });
}

bool runTo(MainWindow& w, double t) {
    w.setStopTime(t);
    w.setSpeed(kAsFastAsPossible);
    w.start();
    return waitUntil([&] {
        const RunStatus& st = w.controller().status();
        return st.state == RunState::kPaused && std::abs(st.simTime - t) < 0.5 * kDt &&
               std::abs(w.controller().runStore().lastTime() - t) < 0.5 * kDt;
    }, 30000);
}

QImage chartsImage(MainWindow& w) {
    QTest::qWait(120);  // queued relayouts and a refresh tick
    w.plotPanel()->refreshNow();
    QApplication::processEvents();
    w.plotPanel()->clearCursor();
    QWidget* box = w.plotPanel()->chart(0)->parentWidget();
    return box->grab().toImage().convertToFormat(QImage::Format_RGB32);
}

// Share of pixels that differ by more than a small tolerance in any channel.
double differingFraction(const QImage& a, const QImage& b) {
    if (a.size() != b.size()) return 1.0;
    long diff = 0;
    for (int y = 0; y < a.height(); ++y) {
        const auto* pa = reinterpret_cast<const QRgb*>(a.constScanLine(y));
        const auto* pb = reinterpret_cast<const QRgb*>(b.constScanLine(y));
        for (int x = 0; x < a.width(); ++x) {
            if (std::abs(qRed(pa[x]) - qRed(pb[x])) > 8 || std::abs(qGreen(pa[x]) - qGreen(pb[x])) > 8 ||
                std::abs(qBlue(pa[x]) - qBlue(pb[x])) > 8)
                ++diff;
        }
    }
    return static_cast<double>(diff) / (static_cast<double>(a.width()) * a.height());
}

}  // namespace

class UiLayoutTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QCoreApplication::setOrganizationName(QStringLiteral("HeaveLabTest")); }
    void resizeLooksLikeAFreshWindow();
};

// Defect 1: a one-step resize (maximise/restore, xdotool windowsize) must end exactly like a
// window started at that size: same preset, same simulated time, paused.
void UiLayoutTest::resizeLooksLikeAFreshWindow() {
    auto fresh = makeWindow(QSize(1024, 700));
    QVERIFY(loadAndWait(*fresh, "A3"));
    QVERIFY(runTo(*fresh, 30.0));
    const QImage want = chartsImage(*fresh);
    fresh.reset();

    auto w = makeWindow(QSize(1600, 1000));
    QVERIFY(loadAndWait(*w, "A3"));
    QVERIFY(runTo(*w, 30.0));
    (void)chartsImage(*w);
    for (QSize s : {QSize(1920, 1080), QSize(1024, 700)}) {
        w->resize(s);
        (void)chartsImage(*w);
    }
    const QImage got = chartsImage(*w);
    if (qEnvironmentVariableIsSet("HEAVELAB_TEST_IMAGES")) {
        want.save(QStringLiteral("/tmp/resize-want.png"));
        got.save(QStringLiteral("/tmp/resize-got.png"));
    }
    QCOMPARE(got.size(), want.size());
    QVERIFY2(differingFraction(got, want) < 0.002,
             qPrintable(QStringLiteral("%1 of the pixels differ").arg(differingFraction(got, want))));
}

QTEST_MAIN(UiLayoutTest)
#include "ui_layout_test.moc"
