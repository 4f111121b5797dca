// The Train page's hyper-parameter form, generated from the schema (trainer/method_schema.h):
// one row per entry, its widget by the entry's kind, range, label and help (the tooltip), the
// values held by the page's TrainWorkspace. The rows shown follow the chosen method (the shared
// entries and its own), so the studio offers what `pairlab train` takes and nothing else.
#pragma once

#include <QString>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

class QFormLayout;
class QWidget;

namespace pairlab::trainer {
struct HyperField;
class TrainWorkspace;
}  // namespace pairlab::trainer

namespace pairlab::studio {

class HyperForm {
 public:
  // Adds a row to `form` for every entry of the schema; `refused` gets the message of a value
  // the workspace refuses (the widgets' ranges make that rare: a value typed past a bound is
  // never entered).
  HyperForm(QFormLayout* form, trainer::TrainWorkspace& workspace,
            std::function<void(const QString&)> refused);
  // The widget of an entry (QSpinBox, QDoubleSpinBox or QCheckBox), nullptr for no such entry.
  QWidget* widget(const std::string& name) const;
  // The values a run will use into the widgets (the workspace's, with the fields a study's size
  // decides as trainer::for_training_set gives them for the training takes, when known), and
  // the rows its method uses shown. A field the rule changed says so beside its label.
  // `editing`: the widget whose value was just taken, left as the user typed it.
  void show(const QWidget* editing = nullptr);
  // The chosen split's training takes with labels (what a run trains on), counted off the GUI
  // thread; none while not known. Shows the form again.
  void setTrainingTakes(std::optional<int> takes);
  void setEnabled(bool enabled);

 private:
  void take(const trainer::HyperField& field, double value);

  QFormLayout* form_;
  trainer::TrainWorkspace& workspace_;
  std::function<void(const QString&)> refused_;
  std::vector<std::pair<const trainer::HyperField*, QWidget*>> rows_;
  bool showing_ = false;  // values written by show() are the workspace's own
  std::optional<int> training_takes_;
};

}  // namespace pairlab::studio
