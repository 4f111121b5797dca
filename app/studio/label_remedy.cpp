#include "app/studio/label_remedy.h"

#include <QObject>
#include <QStringList>
#include <set>

namespace pairlab::studio {

QString labelRemedy(const std::vector<annotate::SkippedTake>& skipped,
                    const annotate::LabelPolicy& labels) {
  using annotate::LeftOut;
  std::set<LeftOut> seen;
  for (const auto& s : skipped) seen.insert(s.why);
  const QString annotate = QObject::tr(
      "annotate them on the Clips page (J, C, the hands, A, Enter), or use "
      "Study > Suggest contacts and the labels \"suggested\"");
  QStringList fixes;
  auto add = [&](const QString& fix) {
    if (!fixes.contains(fix)) fixes << fix;
  };
  for (const LeftOut why : seen) {
    switch (why) {
      case LeftOut::NoPersonAnnotation:
      case LeftOut::NoAnnotationByAnnotator:
      case LeftOut::NoSimulatorTruth:
        add(annotate);
        break;
      case LeftOut::NotAdjudicated:
      case LeftOut::SeveralAnnotators:
        add(QObject::tr("adjudicate them on the Clips page (D), or "
                        "choose the labels of one annotator (annotator:NAME)%1")
                .arg(labels.source == annotate::LabelSource::Adjudicated
                         ? QObject::tr(" or adjudicated-or-sole")
                         : QString()));
        break;
      case LeftOut::NotAccepted:
        add(QObject::tr("accept them on the Clips page (A)"));
        break;
      case LeftOut::NoSuggestion:
        add(QObject::tr("store suggestions (Study > Suggest contacts)"));
        break;
      case LeftOut::HandsUnknown:
        add(QObject::tr("give the hands on the Clips page (1 2 3 for A, 7 8 9 for B)"));
        break;
      case LeftOut::TooFewFrames:
      case LeftOut::ContactOutside:
        add(QObject::tr("check the trims and the contact on the Clips page ([ ] C)"));
        break;
      case LeftOut::NotComplete:
      case LeftOut::Generated:
      case LeftOut::Rejected:
        break;
    }
  }
  return fixes.join(QStringLiteral("; "));
}

}  // namespace pairlab::studio
