// The central plot column's default split between the truck's time panels, the wheel panels and
// the root locus. QSplitter::setSizes raises every size below a widget's minimum size hint to
// that minimum (the locus's is 224 px), so proportions such as {45, 0, 55} come out as whatever
// the minima make of them (184/571 px of 759); the split is given in pixels of the column's
// real height instead, and one rule serves the start-up layout and the wheel panels' arrival.
#pragma once

#include <QList>

class QSplitter;

namespace rrw::ui {

// Smallest height of the truck's three panels with the wheel panels up: each keeps whole axis
// labels (~80 px a panel).
inline constexpr int kTruckPanelsMinHeight = 250;

// Sizes in pixels for {truck panels, wheel panels, root locus} in a column `height` px high.
// Without wheel panels the truck and the locus share the height, the locus a little more (its
// three panels hold more detail than three traces); with them the truck keeps 38% (at least
// kTruckPanelsMinHeight), the locus, the linear model's and less telling for a nonlinear run,
// its minimum `locusMinimum`, and the six wheel panels the rest.
QList<int> defaultPlotSplit(int height, bool wheelPanels, int locusMinimum);

// Applies defaultPlotSplit to `column` (truck panels, wheel panels, root locus, laid out at its
// real height), the wheel panels counted when they are not hidden.
void applyDefaultPlotSplit(QSplitter& column);

}  // namespace rrw::ui
