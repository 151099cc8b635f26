// ScorePanel: the trainee's score 0-100 in large digits and its breakdown (one row per rule:
// what was measured and the points earned of the rule's weight), live while running and marked
// final at the stop time. The numbers are the model's scorer's (scoring.h), fed sample by sample
// in the worker (live) or from the session's record (replay). Thread: UI thread only.
#pragma once

#include <QWidget>

#include "ui/session/console_types.h"

class QLabel;
class QTableWidget;

namespace heavelab::ui {

class ScorePanel : public QWidget {
    Q_OBJECT
public:
    explicit ScorePanel(QWidget* parent = nullptr);
    void setScore(const ScoreSnapshot& s);
    void clear();
    QString scoreText() const;
    QString stateText() const;  // "live, t = ...", "final ...", "exercise over ..."
    QTableWidget* table() const { return table_; }
    const ScoreSnapshot& snapshot() const { return last_; }

private:
    QLabel* score_ = nullptr;
    QLabel* state_ = nullptr;
    QTableWidget* table_ = nullptr;
    ScoreSnapshot last_;
};

}  // namespace heavelab::ui
