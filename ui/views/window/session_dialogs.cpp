#include "ui/views/window/session_dialogs.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QTableWidget>
#include <QVBoxLayout>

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

}  // namespace

bool askSessionPeople(QWidget* parent, const QString& exercise, SessionPeople& people) {
    QDialog d(parent);
    d.setObjectName(QStringLiteral("sessionPeopleDialog"));
    d.setWindowTitle(QObject::tr("Who runs %1").arg(exercise));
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
    auto* note = new QLabel(QObject::tr("Saved in the session file and printed on the debrief."), &d);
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
