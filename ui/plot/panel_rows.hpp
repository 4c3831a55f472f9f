// Stacked panels sharing one time axis draw that axis only under the bottom panel, so with equal
// row stretch the bottom panel's plot area is shorter than the others by the axis's tick labels
// and title (50 px against 74 in the truck's panels, 19 against 22 in the wheels'). This gives
// the bottom row the stretch factor that makes every plot area the same height, after each layout.
#pragma once

#include <vector>

class QCustomPlot;
class QCPAxisRect;

namespace rrw::ui {

// `rects` are the plot's axis rects in rows 0..n-1 of its top-level layout grid, one column.
void keepPanelRowsEqual(QCustomPlot* plot, std::vector<QCPAxisRect*> rects);

}  // namespace rrw::ui
