// heavelab: the desktop application (Qt Widgets + Qt Charts) over the heavelab model.
//   heavelab [--preset ID | --scenario FILE] [--compare ID|FILE]... [--speed 0.1|1|10|max]
//            [--run-for S [--quit]] [--start]
//   heavelab --preset A3 --run-for 60 --screenshot shot.png [--size 1600x1000]   (headless)
//   heavelab --preset A3 [--compare I1] --run-for 300 --report report.pdf          (headless)
//   heavelab --session run.hlsession --debrief debrief.pdf                           (headless)
//   heavelab --console [--session run.hlsession]   the driller's console window (and a replay)
//   heavelab --units si|metric|oilfield ...         the units shown (remembered; files stay SI)
// The window opens paused (press Start, F5); --start runs at once. --run-for S --quit runs the
// real window to S at --speed and exits 0 (for timing the live speed from outside).
// --help and --version work without a display. Without a display, a screenshot run switches
// to the offscreen platform by itself; an interactive start explains what to do instead.
#include <QApplication>
#include <QSocketNotifier>

#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QIcon>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QScreen>
#include <QTimer>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/util/output_file.h"
#include "ui/views/headless_run.h"
#include "ui/views/main_window.h"
#include "ui/views/unit_choice.h"
#include "ui/views/window/build_version.h"
#include "ui/session/session_types.h"

namespace {

void setAppInfo() {
    QCoreApplication::setOrganizationName(QStringLiteral("HeaveLab"));
    QCoreApplication::setApplicationName(QStringLiteral("heavelab"));
    QCoreApplication::setApplicationVersion(heavelab::ui::buildVersion());  // CMake's, as heavelab-cli
}

// the desktop entry's id (window managers match windows to it) and the icon it names
void setDesktopIdentity() {
    QGuiApplication::setDesktopFileName(QStringLiteral("org.heavelab.heavelab"));
    QGuiApplication::setWindowIcon(QIcon(QStringLiteral(":/heavelab/icon.svg")));
}

struct Cli {
    QCommandLineOption preset{QStringLiteral("preset"),
                              QStringLiteral("Load preset ID (P0, A1..A6, I1, I2, L1, K0, J1)."),
                              QStringLiteral("ID")};
    QCommandLineOption scenario{QStringLiteral("scenario"), QStringLiteral("Open a scenario JSON file."),
                                QStringLiteral("FILE")};
    QCommandLineOption speed{QStringLiteral("speed"),
                             QStringLiteral("Run speed: 0.1, 1 (real time), 10 or max (default 1)."),
                             QStringLiteral("SPEED"), QStringLiteral("1")};
    QCommandLineOption runFor{QStringLiteral("run-for"),
                              QStringLiteral("Pause (or, with --screenshot, exit) at this simulated time."),
                              QStringLiteral("SECONDS")};
    QCommandLineOption screenshot{QStringLiteral("screenshot"),
                                  QStringLiteral("Run as fast as possible to --run-for (default 60 s), "
                                                 "save the whole window as PNG and exit."),
                                  QStringLiteral("FILE")};
    QCommandLineOption size{QStringLiteral("size"), QStringLiteral("Window size (default 1600x1000)."),
                            QStringLiteral("WxH"), QStringLiteral("1600x1000")};
    QCommandLineOption paused{QStringLiteral("paused"),
                              QStringLiteral("Open paused (the default; kept for old scripts).")};
    QCommandLineOption compare{QStringLiteral("compare"),
                               QStringLiteral("Add a comparison lane (B, then C) on lane A's sea: a preset "
                                              "ID or a scenario FILE. Repeatable (twice at most)."),
                               QStringLiteral("ID|FILE")};
    QCommandLineOption startNow{QStringLiteral("start"), QStringLiteral("Start running at launch.")};
    QCommandLineOption session{QStringLiteral("session"),
                               QStringLiteral("Open a saved training session in replay mode."), QStringLiteral("FILE")};
    QCommandLineOption debrief{QStringLiteral("debrief"),
                               QStringLiteral("With --session: write the debrief PDF and exit (headless)."),
                               QStringLiteral("OUT.pdf")};
    QCommandLineOption console{QStringLiteral("console"), QStringLiteral("Open the driller's console window.")};
    QCommandLineOption report{QStringLiteral("report"),
                              QStringLiteral("Run as fast as possible to --run-for (default: the scenario's "
                                             "t_end), write the PDF report and exit."),
                              QStringLiteral("FILE")};
    QCommandLineOption units{QStringLiteral("units"),
                             QStringLiteral("Units shown: si (kN, m, MPa), metric (t, m, bar) or oilfield "
                                            "(klbf, ft, psi); remembered. Files and heavelab-cli stay SI."),
                             QStringLiteral("SYSTEM")};
    QCommandLineOption quit{QStringLiteral("quit"),
                            QStringLiteral("With --run-for: run to that time at --speed, print the "
                                           "wall time and exit.")};

    void addTo(QCommandLineParser& p) {
        p.setApplicationDescription(QStringLiteral(
            "HeaveLab: offshore drilling with active heave compensation and impedance sub, "
            "simulated live (Hatleskog & Dunnigan model)."));
        p.addHelpOption();
        p.addVersionOption();
        p.addOptions({preset, scenario, compare, speed, runFor, screenshot, report, size, paused, startNow, quit,
                      session, debrief, console, units});
    }
};

// SIGINT/SIGTERM close the window as the Quit action does (the worker stops, the run record is
// removed): the handler only writes a byte to a socket pair; a QSocketNotifier on the UI thread
// reads it and quits the event loop (Qt's documented way to handle Unix signals).
int gSignalFd[2] = {-1, -1};

void onSignal(int) {
    const char c = 1;
    [[maybe_unused]] const ssize_t n = ::write(gSignalFd[0], &c, 1);
}

void quitOnSignals(QObject* parent) {
    if (::socketpair(AF_UNIX, SOCK_STREAM, 0, gSignalFd) != 0) return;
    auto* notifier = new QSocketNotifier(gSignalFd[1], QSocketNotifier::Read, parent);
    QObject::connect(notifier, &QSocketNotifier::activated, parent, [] {
        char c = 0;
        [[maybe_unused]] const ssize_t n = ::read(gSignalFd[1], &c, 1);
        QCoreApplication::exit(128 + 15);
    });
    struct sigaction sa {};
    sa.sa_handler = onSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    ::sigaction(SIGINT, &sa, nullptr);
    ::sigaction(SIGTERM, &sa, nullptr);
}

// "--name" or "--name=VALUE"
bool argPresent(int argc, char** argv, std::initializer_list<const char*> names) {
    for (int i = 1; i < argc; ++i)
        for (const char* n : names) {
            const std::size_t len = std::strlen(n);
            if (std::strncmp(argv[i], n, len) == 0 && (argv[i][len] == '\0' || argv[i][len] == '='))
                return true;
        }
    return false;
}

// QApplication takes "-session ID" and "--session ID" for X11 session management before our
// parser sees them; "--session=FILE" reaches us, so the spaced form is joined into it.
std::vector<std::string> joinSessionArgument(int argc, char** argv) {
    std::vector<std::string> args;
    for (int i = 0; i < argc; ++i) {
        if (i > 0 && i + 1 < argc && std::strcmp(argv[i], "--session") == 0) {
            args.push_back(std::string("--session=") + argv[++i]);
            continue;
        }
        args.emplace_back(argv[i]);
    }
    return args;
}

// --run-for and --size: what the window can run and draw (t_end's range; a screen of 8K).
constexpr double kMaxRunForSeconds = 1e6;
constexpr int kMaxWidth = 7680;
constexpr int kMaxHeight = 4320;

// An output (screenshot, report, debrief) must not replace an input or another output.
QString sameFileError(const QList<QPair<QString, QString>>& outputs, const QList<QPair<QString, QString>>& inputs) {
    const auto fsPath = [](const QString& p) { return std::filesystem::path(QFile::encodeName(p).toStdString()); };
    for (int i = 0; i < outputs.size(); ++i) {
        if (outputs[i].second.isEmpty()) continue;
        QList<QPair<QString, QString>> others = inputs;
        for (int j = 0; j < i; ++j) others << outputs[j];
        for (const auto& [option, path] : others) {
            if (path.isEmpty()) continue;
            bool same = false;
            try {
                same = heavelab::sameFile(fsPath(outputs[i].second), fsPath(path));
            } catch (const std::exception&) {
                continue;  // e.g. a symlink loop: writing the output reports it
            }
            if (same)
                return QStringLiteral("%1 '%2' names the same file as %3 '%4'; give the output its own file")
                    .arg(outputs[i].first, outputs[i].second, option, path);
        }
    }
    return {};
}

bool hasDisplay() {
    return !qEnvironmentVariableIsEmpty("DISPLAY") || !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") ||
           !qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM");
}

int fail(const QString& text) {
    std::fprintf(stderr, "heavelab: %s\n", qPrintable(text));
    return 2;
}

// A refusal the window reported: a window without message boxes has printed it already.
int windowFailed(const heavelab::ui::MainWindow& window, bool interactive) {
    return interactive ? fail(window.lastError()) : 2;
}

}  // namespace

int main(int argc, char** argv) {
    // --help / --version need no display: answer them before any GUI platform is loaded
    if (argPresent(argc, argv, {"-h", "--help", "-?", "--help-all", "-v", "--version"})) {
        QCoreApplication app(argc, argv);
        setAppInfo();
        QCommandLineParser parser;
        Cli cli;
        cli.addTo(parser);
        parser.process(app);  // prints and exits 0
        return 0;
    }
    const bool wantsScreenshot = argPresent(argc, argv, {"--screenshot", "--report", "--debrief"});
    if (!hasDisplay() && !argPresent(argc, argv, {"-platform"})) {
        if (wantsScreenshot) {
            qputenv("QT_QPA_PLATFORM", "offscreen");
        } else {
            return fail(QStringLiteral(
                "no display (DISPLAY / WAYLAND_DISPLAY are not set).\n"
                "  Headless: heavelab --preset A3 --run-for 60 --screenshot shot.png\n"
                "  (or QT_QPA_PLATFORM=offscreen), xvfb-run -a heavelab, or heavelab-cli for "
                "CSV output."));
        }
    }

    std::vector<std::string> args = joinSessionArgument(argc, argv);
    std::vector<char*> argvJoined;
    for (auto& a : args) argvJoined.push_back(a.data());
    argvJoined.push_back(nullptr);
    int argcJoined = static_cast<int>(args.size());
    QApplication app(argcJoined, argvJoined.data());
    setAppInfo();
    setDesktopIdentity();
    quitOnSignals(&app);
    QCommandLineParser parser;
    Cli cli;
    cli.addTo(parser);
    parser.process(app);

    using heavelab::ui::kAsFastAsPossible;
    double speed = 1.0;
    const QString speedText = parser.value(cli.speed).toLower();
    if (speedText == QLatin1String("max")) speed = kAsFastAsPossible;
    else {
        bool ok = false;
        speed = speedText.toDouble(&ok);
        if (!ok || !(speed == 0.1 || speed == 1.0 || speed == 10.0))
            return fail(QStringLiteral("--speed must be 0.1, 1, 10 or max"));
    }
    std::optional<heavelab::ui::UnitSystem> units;
    if (parser.isSet(cli.units)) {
        units = heavelab::ui::parseUnitSystem(parser.value(cli.units));
        if (!units) return fail(QStringLiteral("--units must be si, metric or oilfield"));
    }
    // after the window restored the remembered choice: the command line wins
    const auto applyUnits = [&units] {
        if (units) heavelab::ui::UnitChoice::instance().set(*units);
    };
    double runFor = heavelab::ui::kNoStopTime;
    if (parser.isSet(cli.runFor)) {
        bool ok = false;
        runFor = parser.value(cli.runFor).toDouble(&ok);
        if (!ok || !(runFor > 0 && runFor <= kMaxRunForSeconds))
            return fail(QStringLiteral("--run-for '%1': must be a number of seconds in (0, %2] (the range of t_end)")
                            .arg(parser.value(cli.runFor).left(40))
                            .arg(kMaxRunForSeconds));
    } else if (parser.isSet(cli.screenshot)) {
        runFor = 60.0;
    }
    const auto sizeMatch = QRegularExpression(QStringLiteral("^(\\d+)x(\\d+)$")).match(parser.value(cli.size));
    const QSize size(sizeMatch.hasMatch() ? sizeMatch.captured(1).toInt() : 0,
                     sizeMatch.hasMatch() ? sizeMatch.captured(2).toInt() : 0);
    if (!sizeMatch.hasMatch() || size.width() < 1 || size.width() > kMaxWidth || size.height() < 1 ||
        size.height() > kMaxHeight)
        return fail(QStringLiteral("--size '%1': must look like 1600x1000, width in [1, %2], height in [1, %3] pixels")
                        .arg(parser.value(cli.size).left(40))
                        .arg(kMaxWidth)
                        .arg(kMaxHeight));
    // the window cannot be smaller than its contents: say so instead of drawing another size
    const auto checkSize = [&](const QWidget& window) -> QString {
        if (!parser.isSet(cli.size) || window.size() == size) return {};
        return QStringLiteral("--size %1x%2: the window cannot be smaller than %3x%4")
            .arg(size.width())
            .arg(size.height())
            .arg(window.width())
            .arg(window.height());
    };
    QList<QPair<QString, QString>> inputs{{QStringLiteral("--scenario"), parser.value(cli.scenario)},
                                          {QStringLiteral("--session"), parser.value(cli.session)}};
    for (const QString& lane : parser.values(cli.compare))
        if (QFileInfo(lane).isFile()) inputs.append({QStringLiteral("--compare"), lane});
    if (const QString err = sameFileError({{QStringLiteral("--screenshot"), parser.value(cli.screenshot)},
                                           {QStringLiteral("--report"), parser.value(cli.report)},
                                           {QStringLiteral("--debrief"), parser.value(cli.debrief)}},
                                          inputs);
        !err.isEmpty())
        return fail(err);

    if (parser.isSet(cli.debrief)) {
        // headless debrief of a saved session: no run, no remembered layout, no message boxes
        if (!parser.isSet(cli.session)) return fail(QStringLiteral("--debrief needs --session FILE"));
        heavelab::ui::MainWindow::Options o;
        o.useSettings = false;
        o.interactive = false;
        heavelab::ui::MainWindow window(o);
        applyUnits();
        window.resize(size);
        if (const QString err = checkSize(window); !err.isEmpty()) return fail(err);
        if (!window.openSession(parser.value(cli.session))) return windowFailed(window, o.interactive);
        if (!window.writeDebrief(parser.value(cli.debrief))) return windowFailed(window, o.interactive);
        std::printf("debrief written to %s\n", qPrintable(parser.value(cli.debrief)));
        return 0;
    }
    const bool headless = parser.isSet(cli.screenshot) || parser.isSet(cli.report);
    const bool quitAtStop = parser.isSet(cli.quit);
    if (quitAtStop && !parser.isSet(cli.runFor)) return fail(QStringLiteral("--quit needs --run-for SECONDS"));
    heavelab::ui::MainWindow::Options options;
    options.useSettings = !headless;  // screenshots are reproducible: no remembered layout
    options.interactive = !headless;
    heavelab::ui::MainWindow window(options);
    applyUnits();
    if (headless || parser.isSet(cli.size)) window.resize(size);

    if (parser.isSet(cli.preset) && !window.loadPreset(parser.value(cli.preset)))
        return windowFailed(window, options.interactive);
    if (parser.isSet(cli.scenario) && !window.openScenario(parser.value(cli.scenario))) {
        if (headless) return windowFailed(window, options.interactive);
    }
    const QStringList lanes = parser.values(cli.compare);
    if (lanes.size() > 2) return fail(QStringLiteral("--compare: at most two comparison lanes (B and C)"));
    for (const QString& lane : lanes)
        if (!window.addLane(lane)) return windowFailed(window, options.interactive);
    window.show();
    if (const QString err = checkSize(window); !err.isEmpty()) return fail(err);

    if (parser.isSet(cli.report) && !parser.isSet(cli.runFor))
        runFor = window.laneScenario(0).params[heavelab::P::t_end];
    if (headless || quitAtStop) {
        heavelab::ui::HeadlessRun run(window, runFor, parser.value(cli.screenshot),
                                      headless && !parser.isSet(cli.speed) ? kAsFastAsPossible : speed);
        run.setReportPath(parser.value(cli.report));
        QObject::connect(&run, &heavelab::ui::HeadlessRun::finished, &app,
                         [](int code) { QCoreApplication::exit(code); });
        QTimer::singleShot(0, &run, &heavelab::ui::HeadlessRun::begin);
        return app.exec();
    }
    if (parser.isSet(cli.session) && !window.openSession(parser.value(cli.session)))
        return windowFailed(window, options.interactive);
    if (parser.isSet(cli.console)) window.showConsole();
    window.setSpeed(speed);
    if (!std::isinf(runFor)) window.setStopTime(runFor);
    if (parser.isSet(cli.startNow)) window.start();
    return app.exec();
}
