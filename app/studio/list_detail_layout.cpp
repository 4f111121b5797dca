#include "app/studio/list_detail_layout.h"

#include <QSplitter>
#include <QVBoxLayout>
#include <QWidget>

namespace pairlab::studio {

ListDetailLayout makeListDetailLayout(QWidget* page, int list_percent) {
  auto column = [page] {
    auto* widget = new QWidget(page);
    auto* layout = new QVBoxLayout(widget);
    layout->setContentsMargins(0, 0, 0, 0);
    return std::pair{widget, layout};
  };
  auto [left, list] = column();
  auto [right, detail] = column();
  auto* splitter = new QSplitter(Qt::Horizontal, page);
  splitter->addWidget(left);
  splitter->addWidget(right);
  splitter->setStretchFactor(0, list_percent);
  splitter->setStretchFactor(1, 100 - list_percent);
  splitter->setSizes({10 * list_percent, 10 * (100 - list_percent)});
  auto* layout = new QVBoxLayout(page);
  layout->addWidget(splitter);
  return {list, detail};
}

}  // namespace pairlab::studio
