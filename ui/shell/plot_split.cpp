#include "shell/plot_split.hpp"

#include <QSplitter>
#include <algorithm>

namespace rrw::ui {

QList<int> defaultPlotSplit(int height, bool wheelPanels, int locusMinimum) {
  const int h = std::max(height, 0);
  if (!wheelPanels) {
    const int truck = h * 45 / 100;
    return {truck, 0, h - truck};
  }
  const int truck = std::max(h * 38 / 100, kTruckPanelsMinHeight);
  return {truck, std::max(h - truck - locusMinimum, 0), locusMinimum};
}

void applyDefaultPlotSplit(QSplitter& column) {
  if (column.count() != 3) return;
  // The handles take their share of the height: one between each pair of shown widgets.
  int shown = 0;
  for (int i = 0; i < column.count(); ++i) shown += column.widget(i)->isHidden() ? 0 : 1;
  const int height = column.contentsRect().height() - column.handleWidth() * std::max(shown - 1, 0);
  column.setSizes(defaultPlotSplit(height, !column.widget(1)->isHidden(),
                                   column.widget(2)->minimumSizeHint().height()));
}

}  // namespace rrw::ui
