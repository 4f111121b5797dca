#include "app/studio/pages.h"

#include <QObject>

#include "app/studio/clips_page.h"
#include "app/studio/grid_page.h"
#include "app/studio/live_page.h"
#include "app/studio/participants_page.h"
#include "app/studio/session_page.h"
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
      {"session", QObject::tr("Session"), make<SessionPage>},
      {"train", QObject::tr("Train"), make<TrainPage>},
      {"live", QObject::tr("Live"), make<LivePage>},
  };
  return kPages;
}

}  // namespace pairlab::studio
