#include "app/studio/pages.h"

#include <QObject>

#include "app/studio/clips_page.h"
#include "app/studio/grid_page.h"
#include "app/studio/participants_page.h"
#include "app/studio/takes_page.h"
#include "app/studio/train_page.h"

namespace pairlab::studio {
namespace {
template <typename T>
Page* make() {
  return new T;
}
}  // namespace

const std::vector<PageEntry>& registeredPages() {
  static const std::vector<PageEntry> kPages = {
      {"participants", QObject::tr("Participants"), make<ParticipantsPage>},
      {"grid", QObject::tr("Grid"), make<GridPage>},
      {"takes", QObject::tr("Takes"), make<TakesPage>},
      {"clips", QObject::tr("Clips"), make<ClipsPage>},
      {"train", QObject::tr("Train"), make<TrainPage>},
      // Later pages (one line each): train, session.
  };
  return kPages;
}

}  // namespace pairlab::studio
