// The fit results table of the Recordings dock: one row per fitted source and channel
// (recordings and simulated runs alike) with zeta and wn with their standard errors, A, phi, c
// and the RMS residual; the 95% intervals, the window, the status and any warning are in the
// tooltips. It only shows what it is given (the dock owns the fits).
#pragma once

#include <QColor>
#include <QIcon>
#include <QString>
#include <QTableWidget>
#include <vector>

#include "rrw/decay_fit.hpp"
#include "rrw/recording_data.hpp"
#include "rrw/units.hpp"

namespace rrw::ui {

struct FitTableRow {
  QString source;  // the recording's or run's name
  QColor colour;
  bool simulated = false;
  Channel channel = Channel::X;
  DecayFit fit;
  double from = 0, to = 0;  // the window, s
  QString note;  // e.g. which speed the point is plotted at
};

class FitTable : public QTableWidget {
  Q_OBJECT

 public:
  enum Column { kSource, kChannel, kZeta, kWn, kAmplitude, kPhase, kOffset, kRms, kColumnCount };

  explicit FitTable(QWidget* parent = nullptr);
  void setRows(const std::vector<FitTableRow>& rows, UnitSystem units);

 signals:
  void removeRequested(int row);
};

// A recording's swatch is a filled square, a run's an outlined one: as on the speed plots,
// where measured fits are filled diamonds and simulated ones open.
QIcon fitSourceIcon(const QColor& c, bool simulated);

// x in the length unit, yaw and warp in mrad: the time-history panels' units.
double channelDisplayFactor(Channel c, UnitSystem u);
QString channelDisplayUnit(Channel c, UnitSystem u);

}  // namespace rrw::ui
