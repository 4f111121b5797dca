// What a cell of a table view shows, read through the view's model as a user reads it off the
// screen (its text, tooltip or item data).
#pragma once

#include <QAbstractItemModel>
#include <QAbstractItemView>
#include <QString>

namespace pairlab::studio::testing {

inline QString cell(const QAbstractItemView* view, int row, int column,
                    int role = Qt::DisplayRole) {
  return view->model()->index(row, column).data(role).toString();
}

}  // namespace pairlab::studio::testing
