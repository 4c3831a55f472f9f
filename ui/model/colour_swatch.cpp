#include "model/colour_swatch.hpp"

#include <QPainter>
#include <QPixmap>

namespace rrw::ui {

QIcon colourSwatch(const QColor& c) {
  QPixmap pm(14, 14);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setPen(c.darker(130));
  p.setBrush(c);
  p.drawRoundedRect(QRectF(1, 1, 12, 12), 2, 2);
  return QIcon(pm);
}

}  // namespace rrw::ui
