#include "ui/views/console/score_panel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include "ui/views/console/score_rows.h"

namespace heavelab::ui {

ScorePanel::ScorePanel(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("scorePanel"));
    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(6, 6, 6, 6);
    auto* top = new QHBoxLayout;
    auto* title = new QLabel(tr("SCORE"), this);
    QFont tf = title->font();
    tf.setBold(true);
    tf.setPixelSize(15);
    title->setFont(tf);
    score_ = new QLabel(this);
    score_->setObjectName(QStringLiteral("scoreValue"));
    QFont sf = score_->font();
    sf.setBold(true);
    sf.setPixelSize(40);
    score_->setFont(sf);
    state_ = new QLabel(this);
    top->addWidget(title);
    top->addWidget(score_);
    top->addWidget(state_, 1);
    v->addLayout(top);
    table_ = new QTableWidget(0, 3, this);
    table_->setObjectName(QStringLiteral("scoreTable"));
    table_->setHorizontalHeaderLabels(scoreRowHeader());
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionMode(QAbstractItemView::NoSelection);
    table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    table_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    QFont f = table_->font();
    f.setPixelSize(13);
    table_->setFont(f);
    table_->verticalHeader()->setDefaultSectionSize(20);
    // the five rules and one reaction in view without scrolling
    constexpr int kRowsInView = 6;
    table_->setMinimumHeight(table_->horizontalHeader()->sizeHint().height() + kRowsInView * 20 +
                             2 * table_->frameWidth());
    v->addWidget(table_, 1);
    clear();
}

void ScorePanel::clear() {
    last_ = ScoreSnapshot{};
    score_->setText(QStringLiteral("\u2014"));
    state_->setText(tr("no scoring yet"));
    table_->setRowCount(0);
}

QString ScorePanel::scoreText() const { return score_->text(); }
QString ScorePanel::stateText() const { return state_->text(); }

void ScorePanel::setScore(const ScoreSnapshot& s) {
    last_ = s;
    if (!s.valid) {
        clear();
        return;
    }
    score_->setText(QString::number(s.score, 'f', 1));
    if (s.exerciseOver)
        state_->setText(tr("<b>exercise over</b> at t = %1 s: final score").arg(s.t, 0, 'f', 1));
    else
        // stopped before the exercise's end: the score is not final, the exercise goes on
        state_->setText(s.final ? tr("<b>paused</b> at t = %1 s").arg(s.t, 0, 'f', 1)
                                : tr("live, t = %1 s").arg(s.t, 0, 'f', 1));
    const std::vector<ScoreRowText> rows = scoreRowTexts(s);
    table_->setRowCount(static_cast<int>(rows.size()));
    for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
        auto set = [&](int col, const QString& text, Qt::Alignment a) {
            QTableWidgetItem* it = table_->item(i, col);
            if (it == nullptr) {
                it = new QTableWidgetItem;
                table_->setItem(i, col, it);
            }
            it->setText(text);
            it->setTextAlignment(a | Qt::AlignVCenter);
        };
        const ScoreRowText& r = rows[static_cast<std::size_t>(i)];
        set(0, r.rule, Qt::AlignLeft);
        set(1, r.measured, Qt::AlignRight);
        set(2, r.points, Qt::AlignRight);
    }
}

}  // namespace heavelab::ui
