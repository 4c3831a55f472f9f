// Colours shared by the plots, the run list and the screenshot tests (which look for them).
#pragma once

#include <QColor>

namespace rrw::ui {

// A run's colour: a qualitative palette that stays distinct on white and in greyscale print.
QColor runColour(int index);
// The hunting-mode trace and marker colours of the root-locus panels.
QColor huntingColour();
QColor criticalColour();
QColor table2Colour();  // Table 2: the rig experiment
QColor table6Colour();  // Table 6: LINMOD
// Speed in [0, 1] of the locus's range to a colour of the speed scale.
QColor speedColour(double fraction);

}  // namespace rrw::ui
