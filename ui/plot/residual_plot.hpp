// The residual panel: recording minus simulation after the time shift, one channel, in the
// display unit, with its RMS in the corner. Plain-Qt interface.
#pragma once

#include <QColor>
#include <QRect>
#include <QString>
#include <QWidget>
#include <memory>
#include <vector>

namespace rrw::ui {

class ResidualPlot : public QWidget {
  Q_OBJECT

 public:
  explicit ResidualPlot(QWidget* parent = nullptr);
  ~ResidualPlot() override;

  // Draws the residual (times in s, values already in `unit`) and the RMS note.
  void setResidual(const std::vector<double>& t, const std::vector<double>& value,
                   const QString& unit, const QString& note, const QColor& colour);
  // Nothing to show: the axis stays, `message` says why.
  void clear(const QString& message);
  QRect plotArea() const;  // in this widget's coordinates
  int pointCount() const;
  QSize sizeHint() const override { return {320, 150}; }

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace rrw::ui
