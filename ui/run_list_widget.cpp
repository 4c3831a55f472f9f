#include "run_list_widget.hpp"

#include <QAction>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QPainter>
#include <QPixmap>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "run_store.hpp"
#include "unit_text.hpp"

namespace rrw::ui {

namespace {
enum Column { kName, kSet, kModel, kSpeed, kStatus };
constexpr int kIdRole = Qt::UserRole + 1;

QIcon swatch(const QColor& c) {
  QPixmap pm(14, 14);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setPen(c.darker(130));
  p.setBrush(c);
  p.drawRoundedRect(QRectF(1, 1, 12, 12), 2, 2);
  return QIcon(pm);
}
}  // namespace

RunListWidget::RunListWidget(RunStore& store, UnitSystem units, QWidget* parent)
    : QWidget(parent), store_(store), units_(units) {
  tree_ = new QTreeWidget;
  tree_->setObjectName(QStringLiteral("runList"));
  tree_->setRootIsDecorated(false);
  tree_->setUniformRowHeights(true);
  tree_->setHeaderLabels({tr("Run"), tr("Parameters"), tr("Model"), tr("Speed"), tr("Status")});
  tree_->header()->setStretchLastSection(false);
  tree_->header()->setMinimumSectionSize(30);
  tree_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  // The name takes what is left; the narrow dock never scrolls sideways.
  tree_->header()->setSectionResizeMode(kName, QHeaderView::Stretch);
  tree_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  tree_->setTextElideMode(Qt::ElideMiddle);
  tree_->setSelectionMode(QAbstractItemView::SingleSelection);
  tree_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  tree_->setContextMenuPolicy(Qt::ActionsContextMenu);

  auto* rename = new QAction(tr("Rename"), tree_);
  rename->setShortcut(Qt::Key_F2);
  rename->setShortcutContext(Qt::WidgetShortcut);
  connect(rename, &QAction::triggered, this, [this] {
    if (auto* it = tree_->currentItem()) tree_->editItem(it, kName);
  });
  auto* exportAct = new QAction(tr("Export CSV + parameters..."), tree_);
  connect(exportAct, &QAction::triggered, this, [this] {
    if (int id = selectedRun()) emit exportRequested(id);
  });
  auto* del = new QAction(tr("Delete"), tree_);
  del->setShortcut(QKeySequence::Delete);
  del->setShortcutContext(Qt::WidgetShortcut);
  connect(del, &QAction::triggered, this, &RunListWidget::deleteSelected);
  tree_->addActions({rename, exportAct, del});

  export_ = new QPushButton(tr("Export..."));
  export_->setToolTip(tr("Write the run's samples (CSV) and its parameter set (JSON)."));
  delete_ = new QPushButton(tr("Delete"));
  connect(export_, &QPushButton::clicked, exportAct, &QAction::trigger);
  connect(delete_, &QPushButton::clicked, this, &RunListWidget::deleteSelected);
  auto* buttons = new QHBoxLayout;
  buttons->addStretch(1);
  buttons->addWidget(export_);
  buttons->addWidget(delete_);
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(4, 4, 4, 4);
  column->addWidget(tree_);
  column->addLayout(buttons);

  connect(tree_, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* it, int col) {
    if (updating_) return;
    const int id = it->data(kName, kIdRole).toInt();
    if (col == kName) {
      store_.setVisible(id, it->checkState(kName) == Qt::Checked);
      store_.setName(id, it->text(kName).trimmed());
    }
  });
  connect(tree_, &QTreeWidget::itemSelectionChanged, this, [this] {
    const int id = selectedRun();
    export_->setEnabled(id != 0);
    delete_->setEnabled(id != 0);
    emit selectedRunChanged(id);
  });
  connect(&store_, &RunStore::runAdded, this, &RunListWidget::addRow);
  connect(&store_, &RunStore::runChanged, this, &RunListWidget::updateRow);
  connect(&store_, &RunStore::runRemoved, this, &RunListWidget::removeRow);
  export_->setEnabled(false);
  delete_->setEnabled(false);
}

void RunListWidget::setUnits(UnitSystem units) {
  units_ = units;
  for (const RunRecord& r : store_.runs()) updateRow(r.id());
}

int RunListWidget::selectedRun() const {
  const auto items = tree_->selectedItems();
  return items.isEmpty() ? 0 : items.front()->data(kName, kIdRole).toInt();
}

void RunListWidget::selectRun(int id) {
  if (auto* it = item(id)) tree_->setCurrentItem(it);
}

void RunListWidget::addRow(int id) {
  auto* it = new QTreeWidgetItem;
  it->setData(kName, kIdRole, id);
  it->setFlags(it->flags() | Qt::ItemIsEditable | Qt::ItemIsUserCheckable);
  tree_->addTopLevelItem(it);
  updateRow(id);
}

void RunListWidget::updateRow(int id) {
  const RunRecord* r = store_.find(id);
  QTreeWidgetItem* it = item(id);
  if (!r || !it) return;
  updating_ = true;
  it->setText(kName, r->request.name);
  it->setIcon(kName, swatch(r->colour));
  it->setCheckState(kName, r->visible ? Qt::Checked : Qt::Unchecked);
  it->setText(kSet, QString::fromStdString(r->request.parameters.name));
  it->setText(kModel, modelShortName(r->request.model));
  it->setToolTip(kModel, modelName(r->request.model));
  it->setText(kSpeed, QStringLiteral("%1 %2")
                          .arg(fromSi(r->request.speed, Dimension::Speed, units_), 0, 'f', 2)
                          .arg(unitText(Dimension::Speed, units_)));
  it->setText(kStatus, statusName(r->status));
  it->setToolTip(kStatus, r->message);
  updating_ = false;
}

void RunListWidget::removeRow(int id) { delete item(id); }

QTreeWidgetItem* RunListWidget::item(int id) const {
  for (int i = 0; i < tree_->topLevelItemCount(); ++i)
    if (tree_->topLevelItem(i)->data(kName, kIdRole).toInt() == id) return tree_->topLevelItem(i);
  return nullptr;
}

void RunListWidget::deleteSelected() {
  if (int id = selectedRun()) store_.remove(id);
}

}  // namespace rrw::ui
