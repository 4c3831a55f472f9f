#include "parameters/compare_dialog.hpp"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include "model/parameter_diff.hpp"
#include "model/unit_text.hpp"

namespace rrw::ui {

CompareDialog::CompareDialog(const ParameterSet& ours, const ParameterSet& theirs,
                             const QString& theirName, UnitSystem units, QWidget* parent)
    : QDialog(parent) {
  setWindowTitle(tr("Compare with %1").arg(theirName));
  const auto diffs = differences(ours.values, theirs.values);
  count_ = static_cast<int>(diffs.size());

  auto* layout = new QVBoxLayout(this);
  auto* summary = new QLabel(
      diffs.empty() ? tr("'%1' and '%2' have the same values.")
                          .arg(QString::fromStdString(ours.name), theirName)
                    : tr("%n parameter(s) differ between '%1' and '%2'.", nullptr, count_)
                          .arg(QString::fromStdString(ours.name), theirName));
  layout->addWidget(summary);

  auto* table = new QTableWidget(count_, 5);
  table->setObjectName(QStringLiteral("differences"));
  table->setHorizontalHeaderLabels(
      {tr("Parameter"), tr("Symbol"), tr("Current"), theirName, tr("Unit")});
  table->verticalHeader()->hide();
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  for (int r = 0; r < count_; ++r) {
    const ParameterDifference& d = diffs[static_cast<std::size_t>(r)];
    const Dimension dim = d.info->dimension;
    auto* sym = new QLabel(symbolHtml(d.info->symbol));
    table->setItem(r, 0, new QTableWidgetItem(keyTitle(d.info->key)));
    table->setCellWidget(r, 1, sym);
    table->setItem(r, 2, new QTableWidgetItem(formatValue(fromSi(d.ours, dim, units))));
    table->setItem(r, 3, new QTableWidgetItem(formatValue(fromSi(d.theirs, dim, units))));
    table->setItem(r, 4, new QTableWidgetItem(unitText(dim, units)));
  }
  table->resizeColumnsToContents();
  table->horizontalHeader()->setStretchLastSection(true);
  layout->addWidget(table);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  resize(620, 360);
}

}  // namespace rrw::ui
