#include "model/unit_text.hpp"

#include <QLocale>

namespace rrw::ui {

namespace {
QString greek(const QString& word) {
  static const std::pair<const char*, const char*> kLetters[] = {
      {"theta", "θ"}, {"lambda", "λ"}, {"mu", "μ"}, {"nu", "ν"}, {"zeta", "ζ"}, {"omega", "ω"}};
  for (const auto& [name, letter] : kLetters)
    if (word == QLatin1String(name)) return QString::fromUtf8(letter);
  return word;
}
}  // namespace

QString symbolHtml(std::string_view symbol) {
  const QString s = QString::fromUtf8(symbol.data(), static_cast<qsizetype>(symbol.size()));
  const qsizetype cut = s.indexOf(QLatin1Char('_'));
  if (cut < 0) return greek(s).toHtmlEscaped();
  return greek(s.left(cut)).toHtmlEscaped() + QStringLiteral("<sub>") +
         greek(s.mid(cut + 1)).toHtmlEscaped() + QStringLiteral("</sub>");
}

QString keyTitle(std::string_view key) {
  QString s = QString::fromUtf8(key.data(), static_cast<qsizetype>(key.size()));
  s.replace(QLatin1Char('_'), QLatin1Char(' '));
  return s;
}

QString unitText(Dimension d, UnitSystem units) {
  const std::string_view label = unitLabel(d, units);
  return QString::fromUtf8(label.data(), static_cast<qsizetype>(label.size()));
}

QString formatValue(double value) { return QString::number(value, 'g', 7); }

bool parseValue(const QString& text, double& out) {
  bool ok = false;
  const QString t = text.trimmed();
  out = QLocale::c().toDouble(t, &ok);
  if (!ok) out = QLocale::system().toDouble(t, &ok);
  return ok;
}

QString parameterTooltip(const ParameterInfo& info) {
  auto q = [](std::string_view v) {
    return QString::fromUtf8(v.data(), static_cast<qsizetype>(v.size())).toHtmlEscaped();
  };
  return QStringLiteral("<b>%1</b> (%2)<br>%3<br><i>Source: %4</i>")
      .arg(q(info.key), symbolHtml(info.symbol), q(info.meaning), q(info.source));
}

}  // namespace rrw::ui
