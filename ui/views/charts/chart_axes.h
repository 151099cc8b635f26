// The axes of ChartWidget; internal to ui/views/charts/.
//  * makeValueAxis / makeCategoryAxis: small fonts, labels never elided (the fixed plot-area
//    margins leave room for every label), no minor grid.
//  * setNiceAxis: ticks at lo + i * step labelled exactly (Qt's own tick labels accumulate
//    rounding and print "-0.0" for zero).
//  * setLogAxis: a logarithmic axis drawn as a category axis over log10(t), labelled at 1-2-5
//    (or 1..9 within a decade) times powers of ten, or at the linear nice ticks when the range
//    is too narrow for three of those. Qt's QLogValueAxis labels powers of ten only, i.e.
//    often nothing.
// Thread: UI thread only.
#pragma once

#include "ui/views/axis_scaler.h"

class QCategoryAxis;
class QValueAxis;

namespace heavelab::ui::charts {

QValueAxis* makeValueAxis(bool grid);
QCategoryAxis* makeCategoryAxis(bool grid);
void setNiceAxis(QCategoryAxis* axis, const NiceRange& r);
void setLogAxis(QCategoryAxis* axis, double t0, double t1);  // 0 < t0 < t1

}  // namespace heavelab::ui::charts
