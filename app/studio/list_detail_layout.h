// The shape of the pages that browse takes: a filtered list on the left, the selected take on
// the right, with the viewer's side getting the larger share whatever the table asks for.
#pragma once

class QVBoxLayout;
class QWidget;

namespace pairlab::studio {

struct ListDetailLayout {
  QVBoxLayout* list;    // filters, the table, its count
  QVBoxLayout* detail;  // the viewer and what edits the selected take
};

// Lays `page` out as a splitter of two columns and returns the columns to fill.
ListDetailLayout makeListDetailLayout(QWidget* page);

}  // namespace pairlab::studio
