#include "recordings/fit_table.hpp"

#include <QAction>
#include <QHeaderView>
#include <QPainter>
#include <QPixmap>

#include "model/unit_text.hpp"

namespace rrw::ui {

namespace {
constexpr double kZ95 = 1.959964;  // two-sided 95% quantile of the normal distribution

QString withError(double value, double se, int decimals) {
  return QStringLiteral("%1 ± %2")
      .arg(value, 0, 'f', decimals)
      .arg(std::isfinite(se) ? QString::number(se, 'g', 2) : QStringLiteral("?"));
}
}  // namespace

// A recording's swatch is a filled square, a run's an outlined one: as on the speed plots,
// where measured fits are filled diamonds and simulated ones open.
QIcon fitSourceIcon(const QColor& c, bool simulated) {
  QPixmap pm(14, 14);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(QPen(simulated ? c : c.darker(130), simulated ? 2.0 : 1.0));
  p.setBrush(simulated ? QBrush(Qt::white) : QBrush(c));
  p.drawRoundedRect(QRectF(1.5, 1.5, 11, 11), 2, 2);
  return QIcon(pm);
}

double channelDisplayFactor(Channel c, UnitSystem u) {
  return c == Channel::X ? fromSi(1.0, Dimension::Length, u) : 1000.0;
}

QString channelDisplayUnit(Channel c, UnitSystem u) {
  return c == Channel::X ? unitText(Dimension::Length, u) : QStringLiteral("mrad");
}

FitTable::FitTable(QWidget* parent) : QTableWidget(parent) {
  setObjectName(QStringLiteral("fitTable"));
  setColumnCount(kColumnCount);
  setHorizontalHeaderLabels({tr("Source"), tr("ch"), tr("ζ ± s.e."), tr("ωₙ ± s.e. (rad/s)"),
                             tr("A"), tr("φ (rad)"), tr("c"), tr("RMS")});
  horizontalHeaderItem(kZeta)->setToolTip(tr("Damping ratio ± one standard error"));
  horizontalHeaderItem(kWn)->setToolTip(tr("Natural frequency ± one standard error"));
  horizontalHeaderItem(kAmplitude)->setToolTip(tr("Amplitude A at the window's start"));
  horizontalHeaderItem(kPhase)->setToolTip(tr("Phase φ at the window's start"));
  horizontalHeaderItem(kOffset)->setToolTip(tr("Constant offset c"));
  horizontalHeaderItem(kRms)->setToolTip(tr("RMS of the residual (data minus fitted curve)"));
  verticalHeader()->hide();
  verticalHeader()->setDefaultSectionSize(fontMetrics().height() +
                                          4);  // compact: 4 rows in the dock
  horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  // The source's name elided to a fixed width, so zeta and wn come into the narrow dock's view;
  // the rest scrolls, and every cell's tooltip says it all.
  horizontalHeader()->setSectionResizeMode(kSource, QHeaderView::Interactive);
  horizontalHeader()->resizeSection(kSource, 84);
  horizontalHeader()->setHighlightSections(false);
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setSelectionBehavior(QAbstractItemView::SelectRows);
  setSelectionMode(QAbstractItemView::SingleSelection);
  setWordWrap(false);
  setTextElideMode(Qt::ElideMiddle);
  setContextMenuPolicy(Qt::ActionsContextMenu);
  auto* remove = new QAction(tr("Remove Fit"), this);
  remove->setShortcut(QKeySequence::Delete);
  remove->setShortcutContext(Qt::WidgetShortcut);
  connect(remove, &QAction::triggered, this, [this] {
    if (currentRow() >= 0) emit removeRequested(currentRow());
  });
  addAction(remove);
}

void FitTable::setRows(const std::vector<FitTableRow>& rows, UnitSystem units) {
  const int keep = currentRow();
  setRowCount(static_cast<int>(rows.size()));
  for (int r = 0; r < rowCount(); ++r) {
    const FitTableRow& row = rows[static_cast<std::size_t>(r)];
    const DecayFit& f = row.fit;
    const double k = channelDisplayFactor(row.channel, units);
    const QString unit = channelDisplayUnit(row.channel, units);
    QStringList tip;
    tip << tr("%1 %2 of %3, %4 to %5 s, %L6 samples, %7 after %8 iterations")
               .arg(row.simulated ? tr("run") : tr("recording"))
               .arg(QString::fromUtf8(channelName(row.channel).data()))
               .arg(row.source)
               .arg(row.from, 0, 'f', 3)
               .arg(row.to, 0, 'f', 3)
               .arg(f.samples)
               .arg(QString::fromUtf8(fitStatusName(f.status).data()))
               .arg(f.iterations);
    tip << tr("95%: ζ %1 ± %2, ωₙ %3 ± %4 rad/s")
               .arg(f.value.zeta, 0, 'f', 5)
               .arg(kZ95 * f.standard_error.zeta, 0, 'g', 2)
               .arg(f.value.wn, 0, 'f', 4)
               .arg(kZ95 * f.standard_error.wn, 0, 'g', 2);
    if (!row.note.isEmpty()) tip << row.note;
    if (!f.warning.empty()) tip << QString::fromStdString(f.warning);
    const QString tooltip = tip.join(QLatin1Char('\n'));
    const QStringList cells{row.source,
                            QString::fromUtf8(channelName(row.channel).data()),
                            withError(f.value.zeta, f.standard_error.zeta, 5),
                            withError(f.value.wn, f.standard_error.wn, 4),
                            QStringLiteral("%1 %2").arg(f.value.amplitude * k, 0, 'g', 3).arg(unit),
                            QString::number(f.value.phase, 'f', 3),
                            QStringLiteral("%1 %2").arg(f.value.offset * k, 0, 'g', 3).arg(unit),
                            QStringLiteral("%1 %2").arg(f.rms_residual * k, 0, 'g', 3).arg(unit)};
    for (int c = 0; c < kColumnCount; ++c) {
      auto* it = new QTableWidgetItem(cells[c]);
      it->setToolTip(tooltip);
      if (c >= kZeta) it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      // A fit that found no oscillation says nothing about the hunting mode: in red (the
      // warning is in the tooltip), and kept off the speed plots.
      if (!f.warning.empty()) it->setForeground(QColor(0xb0, 0, 0));
      setItem(r, c, it);
    }
    item(r, kSource)->setIcon(fitSourceIcon(row.colour, row.simulated));
  }
  if (keep >= 0 && keep < rowCount()) selectRow(keep);
}

}  // namespace rrw::ui
