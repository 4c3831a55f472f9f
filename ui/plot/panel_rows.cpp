#include "plot/panel_rows.hpp"

#include <qcustomplot.h>

#include <cmath>

namespace rrw::ui {

void keepPanelRowsEqual(QCustomPlot* plot, std::vector<QCPAxisRect*> rects) {
  if (rects.size() < 2) return;
  // QCPAxisRect's default minimum of 50 px would override the stretch factors in short panels.
  for (QCPAxisRect* r : rects) r->setMinimumSize(0, 12);
  QObject::connect(plot, &QCustomPlot::afterLayout, plot, [plot, rects] {
    // Rows share the available height A in proportion to their stretch (1, ..., 1, s); the top
    // rows lose m_t to their margins, the bottom row m_b = m_t + D. Equal plot areas need
    // A/S - m_t = s A/S - m_b with S = n - 1 + s, so s = (A + D (n - 1)) / (A - D).
    const auto n = static_cast<double>(rects.size());
    double a = 0;
    for (const QCPAxisRect* r : rects) a += r->outerRect().height();
    const QCPAxisRect* top = rects.front();
    const QCPAxisRect* bottom = rects.back();
    const double d = (bottom->outerRect().height() - bottom->rect().height()) -
                     (top->outerRect().height() - top->rect().height());
    if (a <= 0 || d <= 0 || a - d <= 0) return;
    const double s = (a + d * (n - 1)) / (a - d);
    QCPLayoutGrid* grid = plot->plotLayout();
    const int row = static_cast<int>(rects.size()) - 1;
    if (std::abs(grid->rowStretchFactors().value(row) - s) < 0.01) return;
    grid->setRowStretchFactor(row, s);
    // Margins are unchanged, only the heights move; this emits no afterLayout of its own.
    grid->update(QCPLayoutElement::upLayout);
  });
}

}  // namespace rrw::ui
