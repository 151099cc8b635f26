#include "ui/views/window/session_dialogs.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QTableWidget>
#include <QVBoxLayout>

#include "model/training/scoring.h"

namespace heavelab::ui {
namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

QString who(const SessionPeople& p) {
    const QString t = p.trainee.empty() ? QObject::tr("trainee not recorded") : q(p.trainee);
    return p.instructor.empty() ? t : QObject::tr("%1, instructor %2").arg(t, q(p.instructor));
}

// "—" for a value the session lacks (a rule without a score, an event that did not happen).
QString cell(const std::optional<double>& v, int decimals) {
    return v ? QString::number(*v, 'f', decimals) : QStringLiteral("\u2014");
}

QTableWidget* table(const char* name, const QString& what, const QString& a, const QString& b,
                    const std::vector<CompareRow>& rows, int decimals, QWidget* parent,
                    const std::optional<CompareRow>& first = std::nullopt) {
    auto* t = new QTableWidget(parent);
    t->setObjectName(QLatin1String(name));
    t->setColumnCount(3);
    t->setHorizontalHeaderLabels({what, a, b});
    t->verticalHeader()->hide();
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    std::vector<CompareRow> all;
    if (first) all.push_back(*first);
    all.insert(all.end(), rows.begin(), rows.end());
    t->setRowCount(static_cast<int>(all.size()));
    for (int i = 0; i < t->rowCount(); ++i) {
        const CompareRow& r = all[static_cast<std::size_t>(i)];
        t->setItem(i, 0, new QTableWidgetItem(q(r.name)));
        for (int c = 1; c <= 2; ++c) {
            auto* it = new QTableWidgetItem(cell(c == 1 ? r.a : r.b, decimals));
            it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            t->setItem(i, c, it);
        }
    }
    t->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    t->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    t->horizontalHeader()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    return t;
}

QString kN(double n) { return QString::number(n * 1e-3, 'g', 3); }

QString ruleText(const RuleConfig& r) {
    switch (r.kind) {
        case RuleKind::kWobBand:
            return QObject::tr("bit load within \u00b1%1 kN of the setpoint").arg(kN(r.limit));
        case RuleKind::kLiftOffs:
            return QObject::tr("fewer than %1 lift-offs").arg(r.limit);
        case RuleKind::kOffBottom:
            return QObject::tr("bit off bottom under %1 s").arg(r.limit);
        case RuleKind::kStrokeHits:
            return QObject::tr("fewer than %1 stroke-limit hits").arg(r.limit);
        case RuleKind::kRopePeaks:
            return QObject::tr("fewer than %1 rope-load peaks").arg(r.limit);
    }
    return {};
}

}  // namespace

Briefing exerciseBriefing(const Scenario& s) {
    if (!s.scoring) return {};
    QStringList watch;
    for (const RuleConfig& r : s.scoring->rules)
        if (r.weight > 0) watch << ruleText(r);
    for (const ExpectedReaction& r : s.scoring->reactions) {
        const QString fault = std::holds_alternative<std::string>(r.fault)
                                  ? q(std::get<std::string>(r.fault))
                                  : QObject::tr("event %1").arg(std::get<std::size_t>(r.fault) + 1);
        watch << QObject::tr("react to the %1 within %2 s").arg(fault).arg(r.withinS);
    }
    return {q(s.description), watch.join(QStringLiteral("; "))};
}

bool askSessionPeople(QWidget* parent, const Scenario& exercise, SessionPeople& people) {
    QDialog d(parent);
    d.setObjectName(QStringLiteral("sessionPeopleDialog"));
    const QString title = q(exercise.title.empty() ? exercise.id : exercise.title);
    d.setWindowTitle(QObject::tr("Exercise %1").arg(title));
    auto* form = new QFormLayout;
    auto* trainee = new QLineEdit(q(people.trainee), &d);
    trainee->setPlaceholderText(QObject::tr("name or ID"));
    auto* instructor = new QLineEdit(q(people.instructor), &d);
    form->addRow(QObject::tr("&Trainee:"), trainee);
    form->addRow(QObject::tr("&Instructor:"), instructor);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &d);
    QObject::connect(buttons, &QDialogButtonBox::accepted, &d, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &d, &QDialog::reject);
    auto* l = new QVBoxLayout(&d);
    const Briefing b = exerciseBriefing(exercise);
    auto* brief = new QLabel(
        QObject::tr("<b>Objective:</b> %1<br><b>Watch:</b> %2<br><b>Length:</b> %3 s")
            .arg(b.objective.toHtmlEscaped(), b.watch.toHtmlEscaped())
            .arg(exercise.params[P::t_end], 0, 'f', 0),
        &d);
    brief->setObjectName(QStringLiteral("briefingText"));
    brief->setWordWrap(true);
    brief->setMinimumWidth(420);
    l->addWidget(brief);
    auto* note = new QLabel(QObject::tr("Who runs it (saved in the session file, printed on the debrief):"), &d);
    note->setWordWrap(true);
    l->addWidget(note);
    l->addLayout(form);
    l->addWidget(buttons);
    if (d.exec() != QDialog::Accepted) return false;
    people = {trainee->text().trimmed().toStdString(), instructor->text().trimmed().toStdString()};
    return true;
}

QDialog* showSessionComparison(QWidget* parent, const SessionComparison& c, const QString& nameA,
                               const QString& nameB) {
    auto* d = new QDialog(parent);
    d->setObjectName(QStringLiteral("compareSessionsDialog"));
    d->setAttribute(Qt::WA_DeleteOnClose);
    d->setWindowTitle(QObject::tr("Compare sessions \u2014 %1").arg(q(c.title)));
    auto* l = new QVBoxLayout(d);
    auto* head = new QLabel(QObject::tr("A: %1 (%2)\nB: %3 (%4)")
                                .arg(nameA, who(c.whoA), nameB, who(c.whoB)),
                            d);
    head->setWordWrap(true);
    head->setTextInteractionFlags(Qt::TextSelectableByMouse);
    l->addWidget(head);
    const QString a = QObject::tr("A"), b = QObject::tr("B");
    l->addWidget(new QLabel(QObject::tr("Score breakdown (points)"), d));
    l->addWidget(table("compareScore", QObject::tr("Rule"), a, b, c.rules, 1, d,
                       CompareRow{QObject::tr("Score (of 100)").toStdString(), c.scoreA, c.scoreB}));
    l->addWidget(new QLabel(QObject::tr("Event times [s]"), d));
    l->addWidget(table("compareEvents", QObject::tr("Event"), a, b, c.events, 2, d));
    l->addWidget(new QLabel(QObject::tr("Reaction times [s] (from the fault to the expected action)"), d));
    l->addWidget(table("compareReactions", QObject::tr("Reaction to"), a, b, c.reactions, 2, d));
    auto* close = new QDialogButtonBox(QDialogButtonBox::Close, d);
    QObject::connect(close, &QDialogButtonBox::rejected, d, &QDialog::close);
    l->addWidget(close);
    d->resize(640, 600);
    d->show();
    return d;
}

}  // namespace heavelab::ui
