// The small square of a recording's or a run's colour that the lists and combo boxes show
// beside its name.
#pragma once

#include <QColor>
#include <QIcon>

namespace rrw::ui {

QIcon colourSwatch(const QColor& c);

}  // namespace rrw::ui
