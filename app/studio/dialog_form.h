// The form of the study's small dialogs (plan, split, import, export, cleaning): a form with OK
// and Cancel under it, the dialog named for the tests that fill it.
#pragma once

#include <QString>

class QDialog;
class QFormLayout;

namespace pairlab::studio {

// Names and titles `dialog`, gives it OK / Cancel, and returns the form to fill.
QFormLayout* dialogForm(QDialog& dialog, const QString& name, const QString& title);

}  // namespace pairlab::studio
