// A form in a scroll area scrolls under the mouse wheel; its spin boxes and combo boxes must not
// change their values on the way (Hidden 64 became 62 unnoticed). A guarded field takes the wheel
// only when it has the keyboard focus (a click or Tab gives it, the wheel does not); otherwise
// the wheel goes to the scroll area around it, as if the field were not there.
#pragma once

class QWidget;

namespace pairlab::studio {

void takeWheelOnlyWhenFocused(QWidget* field);
// Every spin box and combo box inside `form` (made before the call).
void takeWheelOnlyWhenFocusedIn(QWidget* form);

}  // namespace pairlab::studio
