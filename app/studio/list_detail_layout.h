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

// Lays `page` out as a splitter of two columns and returns the columns to fill; the list gets
// `list_percent` of the width (the user can move the splitter).
ListDetailLayout makeListDetailLayout(QWidget* page, int list_percent = 40);

}  // namespace pairlab::studio
