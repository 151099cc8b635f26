// ReportOptionsDialog: what File -> Report... asks before the report is written: the charts'
// time range (default: the scenario's metric window within what was recorded, the same range
// the KPIs cover) and free notes for the report's Notes block (kept for the next report of
// this window). Thread: UI thread only.
#pragma once

#include <QDialog>

#include "ui/views/report/run_report.h"

class QDoubleSpinBox;
class QPlainTextEdit;

namespace heavelab::ui {

class ReportOptionsDialog : public QDialog {
    Q_OBJECT
  public:
    // recordedEnd: the last recorded time [s]; range: the default chart range (reportChartRange).
    ReportOptionsDialog(QWidget* parent, double recordedEnd, std::pair<double, double> range, const QString& notes);

    ReportOptions options() const;
    QDoubleSpinBox* fromBox() const { return from_; }
    QDoubleSpinBox* toBox() const { return to_; }
    QPlainTextEdit* notesBox() const { return notes_; }

  private:
    QDoubleSpinBox* from_;
    QDoubleSpinBox* to_;
    QPlainTextEdit* notes_;
};

}  // namespace heavelab::ui
